"""The Panda seen from its flange in fmpy: TankImpedanceController3 with
robot_model = inputs on PandaCartesian (p -> x, dp -> v, Lambda_p ->
Lambda_m, mu_p -> mu_m, F_g_p -> F_g, F_tau -> F). The flange tracks a
circle under a time-varying impedance: the tank stays above 0.65 T_min after
10 ms, the loop passive, the arm's books balanced, and FMI 3.0 gives the FMI
2.0 run's bits; an unknown 1 kg payload keeps the tank non-negative; a
model frozen at the start costs the tank far more."""

import math

import numpy as np
import pytest

from tank_impedance_study.master import Fmu, fmu_path

N = 3
T_END, DT = 3.0, 1e-3
RADIUS, OMEGA = 0.15, 3.0


def diagonal(v: float) -> list[float]:
    return [v if i == j else 0.0 for i in range(N) for j in range(N)]


def run(fmi: int, source: int = 2, payload: float = 0.0):
    c = Fmu("TankImpedanceController", f"cart-controller-{fmi}-{source}-{payload}", n=N, fmi=fmi)
    arm = Fmu("PandaCartesian", f"cart-arm-{fmi}-{source}-{payload}", n=N, fmi=fmi, path=fmu_path("PandaCartesian", fmi))
    arm.initialize({"payload": payload})
    p0 = arm.get(arm.vrs("p"))
    lambda0 = arm.get(arm.vrs("Lambda_p"))
    gains = {"Lambda_c": diagonal(2.0), "D_c": diagonal(4.0), "K_c": diagonal(300.0), "Lambda": lambda0, "mu": diagonal(0.0)}
    start = {"robot_model_code": source, "model_error_gain": 0.5}
    for base, values in gains.items():
        if fmi == 2:
            start.update(dict(zip(c.names(base), values)))
        else:
            start[base] = values
    c.initialize(start)
    get_arm = arm.vrs("p", "dp", "Lambda_p", "mu_p", "F_g_p")
    set_c = c.vrs("x", "v", "Lambda_m", "mu_m", "F_g", "x_d", "v_d", "a_d", "Lambda_v", "D_v", "K_v")
    f_tau, out = c.vrs("F_tau"), c.vrs("F_tau", "e", "T", "passivity_margin", "model_error_energy")
    force = arm.vrs("F")
    rows = []
    steps = round(T_END / DT)
    t = 0.0
    for k in range(steps + 1):
        s = arm.get(get_arm)
        # a circle in the y-z plane about the start
        sn, cs = math.sin(OMEGA * t), math.cos(OMEGA * t)
        x_d = [p0[0], p0[1] + RADIUS * sn, p0[2] + RADIUS * (1 - cs)]
        v_d = [0.0, RADIUS * OMEGA * cs, RADIUS * OMEGA * sn]
        a_d = [0.0, -RADIUS * OMEGA**2 * sn, RADIUS * OMEGA**2 * cs]
        c.set(
            set_c,
            s
            + x_d
            + v_d
            + a_d
            + diagonal(2.0 * math.sin(0.1 * t))
            + diagonal(2.4 * math.sin(t))
            + diagonal(250.0 * math.sin(t)),
        )
        rows.append(c.get(out))
        if k == steps:
            break
        arm.set(force, c.get(f_tau))
        c.slave.doStep(currentCommunicationPoint=t, communicationStepSize=DT)
        arm.slave.doStep(currentCommunicationPoint=t, communicationStepSize=DT)
        t += DT
    books = arm.get(arm.vrs("energy_residual"))[0]
    c.free()
    arm.free()
    return np.array(rows), books


@pytest.fixture(scope="module")
def fmi2():
    return run(2)


def test_the_flange_tracks_a_circle_passively(fmi2):
    rows, books = fmi2
    t = np.arange(len(rows)) * DT
    e = rows[:, N : 2 * N]
    tank, margin, model_error = rows[:, 2 * N], rows[:, 2 * N + 1], rows[:, 2 * N + 2]
    print(
        f"max |e| {np.abs(e).max():.2e} m, T {tank.min():.4f}..{tank.max():.4f} J, "
        f"margin min {margin.min():.1e} J, model error {model_error[-1]:.2e} J, books {books:.1e} J"
    )
    assert np.isfinite(rows).all()
    assert tank[t >= 0.01].min() >= 0.65 * 0.1
    assert margin.min() >= -1e-9
    # the reference starts at 0.45 m/s with the flange at rest
    assert np.abs(e).max() < 0.05
    assert abs(books) < 1e-6


def test_fmi3_gives_the_fmi2_bits(fmi2):
    rows3, books3 = run(3)
    assert rows3.tobytes() == fmi2[0].tobytes()
    assert books3 == fmi2[1]


def test_an_unknown_payload_keeps_the_tank_non_negative():
    loaded, books = run(2, payload=1.0)
    assert loaded[:, 2 * N].min() >= 0.0
    assert loaded[:, 2 * N + 1].min() >= -1e-9
    assert abs(books) < 1e-6


def test_a_model_frozen_at_the_start_costs_the_tank_more(fmi2):
    """robot_model = parameters with the start's Lambda_p and mu = 0 (F_g_p
    still connected): measured 3.5e-3 J of model error in 3 s against
    3.3e-6 J with the model from the inputs."""
    frozen, _ = run(2, source=1)
    exact = abs(fmi2[0][-1, 2 * N + 2])
    print(f"model error: inputs {exact:.2e} J, frozen {abs(frozen[-1, 2 * N + 2]):.2e} J")
    assert abs(frozen[-1, 2 * N + 2]) > 100 * exact
    assert frozen[:, 2 * N].min() >= 0.0
