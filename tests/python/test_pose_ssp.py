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
from tank_impedance_study.master import dist_dir, run_in_order
from tank_impedance_study.ssp import Package

SSP = os.path.join(dist_dir(), "PandaPoseExperiment.ssp")
RECORD = [("controller", v) for v in ("tau", "xi", "T", "valve", "passivity_margin")]
COLUMNS = [f"tau[{i}]" for i in range(1, 8)] + [f"xi[{i}]" for i in range(1, 7)] + ["T", "valve", "passivity_margin"]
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
            path = out / f"{c}-payload{payload}.csv"
            names = path.read_text().split("\n", 1)[0].split(",")
            data = np.genfromtxt(path, delimiter=",", skip_header=1)
            runs[(c, payload)] = data[:, [names.index(n) for n in COLUMNS]]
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
