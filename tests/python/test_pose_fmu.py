"""TankImpedancePose on PandaJoints in fmpy (docs/controller.md §19): the
flange follows a circle while its orientation swings, its stiffness rises
and falls under a push, and the posture moves in the null space. The pose
controller reads PandaJoints' q, dq, p, R, J, M, C, g and gives it tau; the
reference is computed here. With the tank the loop stays passive and T above
0.65 T_min; without it (controller = conventional) the margin goes
negative; the torque stays within the Panda's bounds and 1 000 N m/s; FMI
3.0 gives the FMI 2.0 run's bits."""

import math

import numpy as np
import pytest

from tank_impedance_study.master import Fmu, fmu_path

N = 7
READY = [0.0, -math.pi / 4, 0.0, -3 * math.pi / 4, 0.0, math.pi / 2, math.pi / 4]
EFFORT = [87.0] * 4 + [12.0] * 3
T_END, DT = 3.0, 1e-3
PUSH = (0.94, 1.6, 10.0)  # from the stiffness' lowest (5 rad/s schedule), for 1.6 s, 10 N along x


def blend(t, start, d):
    if t <= start:
        return 0.0, 0.0, 0.0
    if t >= start + d:
        return 1.0, 0.0, 0.0
    u = (t - start) / d
    return u**3 * (10 - 15 * u + 6 * u * u), 30 * u * u * (1 - u) ** 2 / d, 60 * u * (1 - 3 * u + 2 * u * u) / d**2


def rotation(axis, angle):
    """Rodrigues: the rotation by `angle` about the unit `axis`."""
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k


def goal(p0, r0, t):
    """A 10 cm circle reached over 1 s from rest, the orientation swinging by
    0.3 rad at 1.5 rad/s about a tilted vertical axis: pose, twist, twist rate."""
    b, b1, b2 = blend(t, 0.0, 1.0)
    w, r = 2.0, 0.1
    s, c = math.sin(w * t), math.cos(w * t)
    g, g1, g2 = np.array([s, 1 - c, 0]), np.array([w * c, w * s, 0]), np.array([-w * w * s, w * w * c, 0])
    p = p0 + r * b * g
    v = r * (g1 * b + g * b1)
    a = r * (g2 * b + 2 * g1 * b1 + g * b2)
    axis = np.array([0.3, 0.0, 1.0]) / math.hypot(0.3, 1.0)
    ws, amp = 1.5, 0.3
    ss, cs = math.sin(ws * t), math.cos(ws * t)
    th = amp * b * ss
    th1 = amp * (b1 * ss + b * ws * cs)
    th2 = amp * (b2 * ss + 2 * b1 * ws * cs - b * ws * ws * ss)
    return p, rotation(axis, th) @ r0, np.concatenate([v, axis * th1]), np.concatenate([a, axis * th2])


def variable_parts(t):
    """Lambda_v, D_v, K_v at t: the inertia swings by 50 % at 0.5 rad/s, the
    stiffness by 500 N/m and 25 N m/rad at 5 rad/s."""
    lam = np.diag([2.0, 2.0, 2.0, 0.05, 0.05, 0.05]) * 0.5 * math.sin(0.5 * t)
    k = np.diag([500.0] * 3 + [25.0] * 3) * math.sin(5.0 * t)
    return lam, np.zeros((6, 6)), k


def run(fmi: int, controller_code: int = 3, payload: float = 0.0, gain: float = 0.0):
    tag = f"{fmi}-{controller_code}-{payload}-{gain}"
    c = Fmu("TankImpedancePose", f"pose-{tag}", n=N, fmi=fmi, path=fmu_path("TankImpedancePose", fmi))
    arm = Fmu("PandaJoints", f"pose-arm-{tag}", n=N, fmi=fmi, path=fmu_path("PandaJoints", fmi))
    c.initialize({"controller_code": controller_code, "model_error_gain": gain})
    arm.initialize({"payload": payload})
    from_arm = arm.vrs("q", "dq", "p", "R", "J", "M", "C", "g")
    to_c = c.vrs("q", "dq", "p", "R", "J", "M", "C", "g")
    ref = c.vrs("F_ext", "p_d", "R_d", "v_d", "a_d", "Lambda_v", "D_v", "K_v", "q_ns")
    out = c.vrs("tau", "T", "passivity_margin", "clamped", "xi")
    c_tau = c.vrs("tau")
    tau, tau_ext, jac = arm.vrs("tau"), arm.vrs("tau_ext"), arm.vrs("J")
    state = arm.get(from_arm)
    p0 = np.array(state[14:17])
    r0 = np.array(state[17:26]).reshape(3, 3)
    rows, t = [], 0.0
    steps = round(T_END / DT)
    for k in range(steps + 1):
        state = arm.get(from_arm)
        c.set(to_c, state)
        p_d, r_d, v_d, a_d = goal(p0, r0, t)
        lam, d, kk = variable_parts(t)
        pushing = PUSH[0] <= t < PUSH[0] + PUSH[1]
        wrench = [PUSH[2] if pushing else 0.0] + [0.0] * 5
        posture = list(READY)
        posture[0] += 0.3 * blend(t, 1.5, 1.0)[0]
        c.set(ref, wrench + list(p_d) + list(r_d.ravel()) + list(v_d) + list(a_d)
              + list(lam.ravel()) + list(d.ravel()) + list(kk.ravel()) + posture)
        rows.append(c.get(out))
        if k == steps:
            break
        j = np.array(arm.get(jac)).reshape(6, N)
        arm.set(tau, c.get(c_tau))
        arm.set(tau_ext, list(j.T @ np.array(wrench)))
        c.slave.doStep(currentCommunicationPoint=t, communicationStepSize=DT)
        arm.slave.doStep(currentCommunicationPoint=t, communicationStepSize=DT)
        t += DT
    c.free()
    arm.free()
    return np.array(rows)


@pytest.fixture(scope="module")
def tank_run():
    return run(2)


def test_the_tank_keeps_the_pose_loop_passive_within_the_arm_s_limits(tank_run):
    rows = tank_run
    times = np.arange(len(rows)) * DT
    tau, tank, margin = rows[:, :N], rows[:, N], rows[:, N + 1]
    print(f"T min {tank[times >= 0.01].min():.4f} J, margin min {margin.min():.2e} J, "
          f"clamped {int(rows[:, N + 2].sum())} steps, torque rate max {np.abs(np.diff(tau, axis=0)).max() / DT:.0f} N m/s")
    assert tank[times >= 0.01].min() >= 0.65 * 0.1
    assert margin.min() >= -1e-9
    assert (np.abs(tau) <= np.array(EFFORT)).all()
    assert np.abs(np.diff(tau, axis=0)).max() <= 1000.0 * DT * (1 + 1e-9)


@pytest.mark.parametrize("payload, gain", [(1.0, 0.0), (0.0, 0.5), (1.0, 0.5)])
def test_with_an_unknown_payload_and_the_model_error_observer(payload, gain):
    """The same guarantees with an unknown 1 kg at the flange, and with the
    model-error observer on (gain 0.5), which takes the payload's sag of
    the orientation back."""
    rows = run(2, payload=payload, gain=gain)
    times = np.arange(len(rows)) * DT
    tau, tank, margin = rows[:, :N], rows[:, N], rows[:, N + 1]
    rotation = np.linalg.norm(rows[:, N + 6 : N + 9], axis=1)
    print(f"payload {payload} kg, gain {gain}: T min {tank[times >= 0.01].min():.4f} J, margin min {margin.min():.2e} J, "
          f"|2 eps| max {rotation.max():.4f}")
    assert tank[times >= 0.01].min() >= 0.65 * 0.1
    assert margin.min() >= -1e-9
    assert (np.abs(tau) <= np.array(EFFORT)).all()
    assert np.abs(np.diff(tau, axis=0)).max() <= 1000.0 * DT * (1 + 1e-9)
    assert np.linalg.norm(rows[:, N + 3 : N + 6], axis=1).max() < 0.15
    if payload and gain:
        assert rotation.max() < 0.02


def test_without_the_tank_the_stiffening_spring_generates_energy():
    rows = run(2, controller_code=1)
    margin = rows[:, N + 1]
    print(f"conventional: margin min {margin.min():.3e} J")
    assert margin.min() < -0.01


def test_fmi3_gives_the_fmi2_bits(tank_run):
    assert np.array_equal(run(3), tank_run)
