"""The arm crate's Panda (`tank-impedance arm`) against Pinocchio, from the
same committed URDF: M, C q', g, the flange's pose, its Jacobian and J' q',
Lambda_p, the pose's 6 x 6 Lambda and the null-space projector to a
relative 1e-9 over 200 random configurations and velocities; M' - 2C
skew-symmetric to 1e-7 (M' by central differences along q'); one
forward-dynamics step against Pinocchio's ABA."""

import json
import os
import subprocess

import numpy as np
import pinocchio as pin
import pytest

from conftest import NATIVE, ROOT

URDF = os.path.join(ROOT, "arm", "urdf", "panda.urdf")
LOWER = np.array([-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973])
UPPER = np.array([2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973])
CONFIGS = 200


@pytest.fixture(scope="module")
def pinocchio_panda():
    full = pin.buildModelFromUrdf(URDF)
    # the fingers held at 0: their links rigidly on the hand
    fingers = [full.getJointId(n) for n in ("panda_finger_joint1", "panda_finger_joint2")]
    model = pin.buildReducedModel(full, fingers, pin.neutral(full))
    model.gravity.linear = np.array([0.0, 0.0, -9.81])
    assert model.nq == 7
    return model, model.createData()


def ask(queries):
    """The arm model's answers, one per query (q, dq, tau)."""
    text = "\n".join(
        json.dumps({"q": list(q), "dq": list(dq), "tau": list(tau)}) for q, dq, tau in queries
    )
    out = subprocess.run([NATIVE, "arm"], input=text, capture_output=True, text=True, check=True)
    return [json.loads(line) for line in out.stdout.splitlines()]


@pytest.fixture(scope="module")
def random_states():
    rng = np.random.default_rng(20261217)
    q = rng.uniform(LOWER, UPPER, size=(CONFIGS, 7))
    dq = rng.uniform(-2.0, 2.0, size=(CONFIGS, 7))
    tau = rng.uniform(-30.0, 30.0, size=(CONFIGS, 7))
    return q, dq, tau


def rel(ours, theirs):
    ours, theirs = np.asarray(ours), np.asarray(theirs)
    return np.abs(ours - theirs).max() / max(np.abs(theirs).max(), 1e-300)


def test_rigid_body_quantities_equal_pinocchio(pinocchio_panda, random_states):
    model, data = pinocchio_panda
    flange = model.getFrameId("panda_link8")
    q, dq, tau = random_states
    answers = ask(zip(q, dq, tau))
    assert len(answers) == CONFIGS
    worst = {}
    for k, a in enumerate(answers):
        m = pin.crba(model, data, q[k])
        m = np.triu(m) + np.triu(m, 1).T
        g = pin.computeGeneralizedGravity(model, data, q[k])
        c_dq = pin.nonLinearEffects(model, data, q[k], dq[k]) - g
        pin.forwardKinematics(model, data, q[k])
        pin.updateFramePlacements(model, data)
        jac = pin.computeFrameJacobian(model, data, q[k], flange, pin.LOCAL_WORLD_ALIGNED)
        lin = jac[:3]
        lambda_p = np.linalg.inv(lin @ np.linalg.inv(m) @ lin.T)
        ddq = pin.aba(model, data, q[k], dq[k], tau[k])
        # the pose: orientation, J' q' (the classical acceleration at q'' = 0),
        # the 6 x 6 operational-space inertia and the null-space projector
        rot = data.oMf[flange].rotation
        pin.forwardKinematics(model, data, q[k], dq[k], np.zeros(7))
        pin.updateFramePlacements(model, data)
        jdot_dq = pin.getFrameClassicalAcceleration(model, data, flange, pin.LOCAL_WORLD_ALIGNED).vector
        lam6 = np.linalg.inv(jac @ np.linalg.inv(m) @ jac.T)
        null = np.eye(7) - jac.T @ (np.linalg.inv(m) @ jac.T @ lam6).T
        quat = np.array(a["quaternion"])
        w, x, y, z = quat
        rot_ours = np.array([
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ])
        for name, ours, theirs in [
            ("M", a["m"], m),
            ("C dq", a["c_dq"], c_dq),
            ("C(q, dq) dq", np.array(a["c"]) @ dq[k], c_dq),
            ("g", a["g"], g),
            ("Jacobian", a["jacobian"], jac),
            ("p", a["p"], data.oMf[flange].translation),
            ("Lambda_p", a["lambda_p"], lambda_p),
            ("flange rotation", rot_ours, rot),
            ("J' q'", a["jacobian_rate_dq"], jdot_dq),
            ("Lambda (6x6)", a["lambda"], lam6),
            ("null-space projector", a["null_space"], null),
            ("ABA", a["ddq"], ddq),
            ("kinetic energy", a["kinetic_energy"], 0.5 * dq[k] @ m @ dq[k]),
            ("potential energy", a["potential_energy"], pin.computePotentialEnergy(model, data, q[k])),
        ]:
            worst[name] = max(worst.get(name, 0.0), rel(ours, theirs))
    print({k: f"{v:.1e}" for k, v in worst.items()})
    for name, err in worst.items():
        assert err < 1e-9, f"{name}: relative error {err:.2e}"


def test_m_dot_minus_2c_is_skew_symmetric(random_states):
    q, dq, _ = random_states
    eps = 1e-6
    zeros = np.zeros(7)
    queries = []
    for k in range(CONFIGS):
        queries += [(q[k], dq[k], zeros), (q[k] + eps * dq[k], zeros, zeros), (q[k] - eps * dq[k], zeros, zeros)]
    answers = ask(queries)
    worst = 0.0
    for k in range(CONFIGS):
        at, plus, minus = answers[3 * k : 3 * k + 3]
        m_dot = (np.array(plus["m"]) - np.array(minus["m"])) / (2 * eps)
        n = m_dot - 2 * np.array(at["c"])
        worst = max(worst, np.abs(n + n.T).max())
    print(f"largest |N + N^T|, N = M' - 2C: {worst:.1e}")
    assert worst < 1e-7


def test_one_forward_dynamics_step_equals_pinocchio(pinocchio_panda):
    """A semi-implicit Euler step of 1 ms from the ready pose under gravity
    compensation plus a torque, with both libraries' ABA."""
    model, data = pinocchio_panda
    q = np.array([0.0, -np.pi / 4, 0.0, -3 * np.pi / 4, 0.0, np.pi / 2, np.pi / 4])
    dq = np.array([0.2, -0.1, 0.3, 0.1, -0.2, 0.4, 0.5])
    tau = pin.computeGeneralizedGravity(model, data, q) + np.array([1.0, -2.0, 0.5, 1.5, -0.3, 0.2, 0.1])
    (ours,) = ask([(q, dq, tau)])
    h = 1e-3
    theirs = pin.aba(model, data, q, dq, tau)
    dq_ours, dq_theirs = dq + h * np.array(ours["ddq"]), dq + h * theirs
    assert rel(dq_ours, dq_theirs) < 1e-12
    q_ours = pin.integrate(model, q, h * dq_ours)
    q_theirs = pin.integrate(model, q, h * dq_theirs)
    assert np.abs(q_ours - q_theirs).max() < 1e-14


@pytest.mark.parametrize("fmi", [2, 3])
def test_the_joint_fmu_gives_the_flange_pose_and_jacobian_pinocchio_does(pinocchio_panda, fmi):
    """PandaJoints' outputs R (the flange's rotation) and J (6 x 7), what a
    pose controller reads of a torque-controlled arm, along a short run from a
    configuration away from the ready pose: Pinocchio's at the FMU's own q."""
    from tank_impedance_study.master import Fmu, fmu_path

    model, data = pinocchio_panda
    flange = model.getFrameId("panda_link8")
    arm = Fmu("PandaJoints", f"pose-outputs-{fmi}", n=7, fmi=fmi, path=fmu_path("PandaJoints", fmi))
    q0 = [0.3, -0.6, 0.2, -2.0, 0.4, 1.4, -0.5]
    if fmi == 2:
        arm.initialize({f"q0[{i + 1}]": v for i, v in enumerate(q0)})
    else:
        arm.initialize({"q0": q0})
    q_vr, p_vr, r_vr, j_vr = arm.vrs("q"), arm.vrs("p"), arm.vrs("R"), arm.vrs("J")
    assert (len(r_vr), len(j_vr)) == ((9, 42) if fmi == 2 else (1, 1))
    worst = {"p": 0.0, "R": 0.0, "J": 0.0}
    for k in range(50):
        q = np.array(arm.get(q_vr))
        pin.forwardKinematics(model, data, q)
        pin.updateFramePlacements(model, data)
        jac = pin.computeFrameJacobian(model, data, q, flange, pin.LOCAL_WORLD_ALIGNED)
        for name, vr, theirs in [
            ("p", p_vr, data.oMf[flange].translation),
            ("R", r_vr, data.oMf[flange].rotation),
            ("J", j_vr, jac),
        ]:
            ours = np.array(arm.get(vr)).reshape(np.shape(theirs))
            worst[name] = max(worst[name], rel(ours, theirs))
        # no torque: the arm falls, through 50 configurations
        arm.slave.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
    arm.free()
    print(fmi, {k: f"{v:.1e}" for k, v in worst.items()})
    for name, err in worst.items():
        assert err < 1e-9, f"{name}: relative error {err:.2e}"
