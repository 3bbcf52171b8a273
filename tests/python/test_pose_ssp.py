"""dist/PandaPoseExperiment.ssp: the pose experiment (docs/results.md) as a
package of PoseScenario, TankImpedancePose and PandaJoints. Run by our
master in the native runner's order (the scenario's input from the arm,
the controller's, then the arm's), its controller gives the native run's
torques, errors, tank, valve and margin at every sample, bit for bit."""

import os
import subprocess

import numpy as np
import pytest
from fmpy.ssp.ssd import read_ssd

from conftest import NATIVE
from tank_impedance_study.master import POSE_COLUMNS as COLUMNS, POSE_RECORD as RECORD, dist_dir, native_pose_rows, run_in_order
from tank_impedance_study.ssp import Package, libcosim_run

SSP = os.path.join(dist_dir(), "PandaPoseExperiment.ssp")
EFFORT = np.array([87.0] * 4 + [12.0] * 3)


@pytest.fixture(scope="module")
def package():
    return Package(SSP)


@pytest.fixture(scope="module")
def native(tmp_path_factory):
    """{(controller, payload): the native run's COLUMNS at every sample}."""
    out = tmp_path_factory.mktemp("pose")
    subprocess.run([NATIVE, "pose", "--out", str(out)], check=True, capture_output=True)
    runs = {}
    for c in ("conventional", "tank"):
        for payload in (0, 1):
            runs[(c, payload)] = native_pose_rows(out / f"{c}-payload{payload}.csv")
    return runs


def test_the_package_holds_the_three_controllers_with_and_without_a_payload(package):
    ssd = read_ssd(SSP)  # fmpy validates it against the SSP 1.0 schema
    assert [e.name for e in ssd.system.elements] == ["scenario", "controller", "plant"]
    assert package.sets == sorted(f"{c}{s}" for c in ("conventional", "quadratic", "exponential") for s in ("", "-payload1"))
    assert (package.stop, package.step) == (10.0, 1e-3)


@pytest.mark.parametrize("name", ["exponential", "conventional-payload1"])
def test_the_package_gives_the_native_run_bit_for_bit(package, native, name):
    kind, _, payload = name.partition("-payload")
    rows = run_in_order(package.experiment(name), package.fmus(), RECORD, tag=name)
    expected = native[("conventional" if kind == "conventional" else "tank", int(payload or 0))]
    assert rows.shape == expected.shape == (10_001, len(COLUMNS))
    differ = np.argwhere(rows != expected)
    assert len(differ) == 0, f"first differs at sample {differ[0][0]}, column {COLUMNS[differ[0][1]]}"
    tau, tank, margin = rows[:, :7], rows[:, 13], rows[:, 15]
    assert (np.abs(tau) <= EFFORT).all()
    assert np.abs(np.diff(tau, axis=0)).max() <= 1000.0 * 1e-3 * (1 + 1e-9)
    if kind == "conventional":
        assert margin.min() < -0.1
    else:
        assert tank[10:].min() >= 0.65 * 0.1
        assert margin.min() >= -1e-9


def test_fmpy_s_own_ssp_loop_keeps_the_tank_and_the_torque_rate():
    """fmpy's SSP loop starts every connector at 0 and passes each output on
    a step late (a Jacobi master). The controller then holds gravity until
    the arm arrives, and books and rate-limits the torque the arm holds,
    the one read before its latest inputs (controller.md §19)."""
    from fmpy.ssp.simulation import simulate_ssp

    r = simulate_ssp(SSP, stop_time=10.0, step_size=1e-3)
    t, tank, margin = r["time"], r["controller.T"], r["controller.passivity_margin"]
    tau = np.array([r[f"controller.tau[{i}]"] for i in range(1, 8)]).T
    p = np.array([r[f"plant.p[{i}]"] for i in range(1, 4)]).T
    p_d = np.array([r[f"scenario.p_d[{i}]"] for i in range(1, 4)]).T
    rate = np.abs(np.diff(tau, axis=0)).max() / 1e-3
    print(f"fmpy's SSP loop: T min {tank[t >= 0.01].min():.4f} J, margin min {margin.min():.2e} J, "
          f"torque rate max {rate:.3f} N m/s, |p - p_d| max {np.linalg.norm(p - p_d, axis=1).max():.4f} m")
    assert tank[t >= 0.01].min() >= 0.65 * 0.1
    assert margin.min() >= -1e-9
    assert (np.abs(tau) <= EFFORT).all()
    assert rate <= 1000.0 * (1 + 1e-9)
    assert np.linalg.norm(p - p_d, axis=1).max() < 0.15


@pytest.mark.parametrize("name", ["exponential", "conventional-payload1"])
def test_libcosim_runs_the_package_with_the_same_guarantees(package, name):
    """OSP libcosim, a Jacobi master too, with the set's values as initial
    values (it applies no SSD parameter binding)."""
    record = [("controller", "T"), ("controller", "passivity_margin")]
    record += [("controller", f"tau[{i}]") for i in range(1, 8)]
    record += [("plant", f"p[{i}]") for i in range(1, 4)] + [("scenario", f"p_d[{i}]") for i in range(1, 4)]
    rows = libcosim_run(package, package.parameters(name), record, 10.0, 1e-3)
    assert rows.shape == (10_000, len(record))
    tank, margin, tau = rows[:, 0], rows[:, 1], rows[:, 2:9]
    error = np.linalg.norm(rows[:, 9:12] - rows[:, 12:15], axis=1)
    rate = np.abs(np.diff(tau, axis=0)).max() / 1e-3
    print(f"libcosim {name}: T min {tank[10:].min():.4f} J, margin min {margin.min():.3e} J, torque rate max {rate:.3f} N m/s, "
          f"|p - p_d| max {error.max():.4f} m")
    assert (np.abs(tau) <= EFFORT).all()
    assert rate <= 1000.0 * (1 + 1e-9)
    assert error.max() < 0.15
    if name.startswith("conventional"):
        assert margin.min() < -0.1
    else:
        assert tank[10:].min() >= 0.65 * 0.1
        assert margin.min() >= -1e-9
