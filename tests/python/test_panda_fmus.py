"""The Panda's joint-space experiment as FMUs in fmpy: TankImpedanceController7
(robot_model = inputs) on PandaJoints, wired as docs/panda.md says, in the
native runner's order. The reference and the schedules are the experiment's
(sim/src/panda.rs), computed here. The tank stays above 0.65 T_min after
10 ms, the loop passive, the arm's books balanced; FMI 3.0 gives the FMI 2.0
run's bits; and the run follows the native runner's to rounding (the sines
here are the C library's, the native runner's musl's)."""

import json
import math
import subprocess

import numpy as np
import pytest

from conftest import NATIVE
from tank_impedance_study.master import Fmu, fmu_path

N = 7
READY = [0.0, -math.pi / 4, 0.0, -3 * math.pi / 4, 0.0, math.pi / 2, math.pi / 4]
T_END, DT = 3.0, 1e-3
CONTROLLER = {
    "Lambda_c": 1.0,
    "D_c": 10.0,
    "K_c": 120.0,
}


def diagonal(v: float) -> list[float]:
    return [v if i == j else 0.0 for i in range(N) for j in range(N)]


def reference(t: float):
    w = [1.0 + 0.15 * i for i in range(N)]
    return (
        [READY[i] + 0.2 * math.sin(w[i] * t) for i in range(N)],
        [0.2 * w[i] * math.cos(w[i] * t) for i in range(N)],
        [-0.2 * w[i] * w[i] * math.sin(w[i] * t) for i in range(N)],
    )


def run(fmi: int, payload: float = 0.0, gain: float = 0.5):
    c = Fmu("TankImpedanceController", f"panda-controller-{fmi}-{payload}", n=N, fmi=fmi)
    arm = Fmu("PandaJoints", f"panda-arm-{fmi}-{payload}", n=N, fmi=fmi, path=fmu_path("PandaJoints", fmi))
    start = {"robot_model_code": 2, "model_error_gain": gain}
    if fmi == 2:
        for base, v in CONTROLLER.items():
            start.update(dict(zip(c.names(base), diagonal(v))))
    else:
        start.update({base: diagonal(v) for base, v in CONTROLLER.items()})
    c.initialize(start)
    arm.initialize({"payload": payload})
    get_arm = arm.vrs("q", "dq", "M", "C", "g")
    set_c = c.vrs("x", "v", "Lambda_m", "mu_m", "F_g", "x_d", "v_d", "a_d", "Lambda_v", "D_v", "K_v", "F_ext")
    f_tau, out = c.vrs("F_tau"), c.vrs("F_tau", "e", "T", "passivity_margin", "model_error_energy")
    tau, tau_ext = arm.vrs("tau"), arm.vrs("tau_ext")
    residual = arm.vrs("energy_residual")
    rows = []
    steps = round(T_END / DT)
    t = 0.0
    for k in range(steps + 1):
        s = arm.get(get_arm)
        x_d, v_d, a_d = reference(t)
        ext = [5.0 if t >= 2.0 else 0.0] * N
        c.set(
            set_c,
            s
            + x_d
            + v_d
            + a_d
            + diagonal(1.0 * math.sin(0.1 * t))
            + diagonal(6.0 * math.sin(t))
            + diagonal(100.0 * math.sin(t))
            + ext,
        )
        rows.append(c.get(out))
        if k == steps:
            break
        arm.set(tau, c.get(f_tau))
        arm.set(tau_ext, ext)
        c.slave.doStep(currentCommunicationPoint=t, communicationStepSize=DT)
        arm.slave.doStep(currentCommunicationPoint=t, communicationStepSize=DT)
        t += DT
    books = arm.get(residual)[0]
    c.free()
    arm.free()
    return np.array(rows), books


@pytest.fixture(scope="module")
def fmi2():
    return run(2)


def test_the_tank_keeps_the_arm_passive_with_its_model_from_the_fmu(fmi2):
    rows, books = fmi2
    t = np.arange(len(rows)) * DT
    e = rows[:, N : 2 * N]
    tank, margin = rows[:, 2 * N], rows[:, 2 * N + 1]
    assert np.isfinite(rows).all()
    assert tank.min() >= 0.0
    assert tank[t >= 0.01].min() >= 0.65 * 0.1
    assert margin.min() >= -1e-9
    assert np.abs(e).max() < 0.5
    assert abs(books) < 1e-6, books


def test_fmi3_gives_the_fmi2_bits(fmi2):
    rows3, books3 = run(3)
    assert rows3.tobytes() == fmi2[0].tobytes()
    assert books3 == fmi2[1]


def test_the_fmus_follow_the_native_runner(fmi2, tmp_path):
    summary = tmp_path / "native.json"
    csv = tmp_path / "native.csv"
    subprocess.run(
        [NATIVE, "simulate", "--controller", "exponential", "--scenario", "panda-joints", "--t-end", str(T_END),
         "--model-error-gain", "0.5", "--csv", str(csv), "--json", str(summary)],
        check=True,
        capture_output=True,
    )
    native = np.genfromtxt(csv, delimiter=",", skip_header=1)
    names = csv.read_text().split("\n", 1)[0].split(",")
    e = native[:, [names.index(f"e[{i + 1}]") for i in range(N)]]
    tank = native[:, names.index("T")]
    rows = fmi2[0]
    assert len(rows) == len(native)
    print(f"largest difference: e {np.abs(rows[:, N:2 * N] - e).max():.1e} rad, T {np.abs(rows[:, 2 * N] - tank).max():.1e} J")
    assert np.abs(rows[:, N : 2 * N] - e).max() < 1e-9
    assert np.abs(rows[:, 2 * N] - tank).max() < 1e-9
    assert json.loads(summary.read_text())["diverged"] is False


def test_an_unknown_payload_keeps_the_tank_non_negative():
    rows, _ = run(2, payload=1.0, gain=0.5)
    assert rows[:, 2 * N].min() >= 0.0


@pytest.mark.parametrize("fmi", [2, 3])
def test_the_arm_s_substep_is_a_parameter_with_the_reference_in_reach(fmi):
    """PandaJoints at its default sub-step (RK4 at 0.5 ms) and at RK4 at
    10 µs, under gravity compensation plus a torque, 0.5 s: the same motion
    to 1e-10 rad (measured 2.9e-13 rad; docs/panda.md, "The arm's
    integrator"); a sub-step beyond 1 ms is refused."""

    def motion(start: dict) -> np.ndarray:
        arm = Fmu("PandaJoints", f"substep-{fmi}-{start}", n=N, fmi=fmi, path=fmu_path("PandaJoints", fmi))
        arm.initialize(start)
        q, g, tau = arm.vrs("q"), arm.vrs("g"), arm.vrs("tau")
        path = []
        t = 0.0
        for _ in range(500):
            # gentle: the wrist's inertia is a hundredth of the shoulder's
            push = [(0.5 if i < 4 else 0.02) * math.sin(3.0 * t + i) for i in range(N)]
            arm.set(tau, [a + b for a, b in zip(arm.get(g), push)])
            arm.slave.doStep(currentCommunicationPoint=t, communicationStepSize=DT)
            t += DT
            path.append(arm.get(q))
        arm.free()
        return np.array(path)

    default, reference = motion({}), motion({"substep": 1e-5})
    moved = np.abs(default[-1] - default[0]).max()
    off = np.abs(default - reference).max()
    print(f"moved {moved:.3f} rad, off RK4 at 10 µs by {off:.1e} rad")
    assert moved > 0.01
    assert off < 1e-10
    with pytest.raises(Exception):
        motion({"substep": 2e-3})
