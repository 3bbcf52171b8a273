"""The FMUs in fmpy: validation, agreement with the native runner, fmpy's own
simulate_fmu, variable steps, reset, FMU state, several instances."""

import glob
import os

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

from fmpy.fmi1 import FMICallException

from tank_impedance_study.master import CONTROLLERS, FORCES, UPDATES, Fmu, Loop, dist_dir

FMUS = sorted(glob.glob(os.path.join(dist_dir(), "*.fmu")))


def test_all_six_fmus_are_built():
    names = {os.path.basename(f) for f in FMUS}
    for base in ("TankImpedanceController", "ImpedancePlant", "ImpedanceScenario"):
        assert f"{base}.fmu" in names and f"{base}3.fmu" in names


@pytest.mark.parametrize("path", FMUS, ids=os.path.basename)
def test_fmpy_validate_finds_no_problems(path):
    assert validate_fmu(path) == []


def assert_agrees(cosim: np.ndarray, native: np.ndarray, n: int):
    """Same rows, every column equal to 1e-9 relative to the column's scale."""
    assert cosim.shape[0] == native.shape[0], (cosim.shape, native.shape)
    width = native.shape[1]
    for col in range(width):
        a, b = cosim[:, col], native[:, col]
        if np.all(np.isnan(b)):  # no tank: the native CSV leaves T, x_t, sigma empty
            continue
        scale = max(1.0, np.nanmax(np.abs(b)))
        worst = np.max(np.abs(a - b))
        assert worst <= 1e-9 * scale, f"column {col} differs by {worst:.3e} (scale {scale:.3e})"


@pytest.mark.parametrize("preset", ["free", "step", "random"])
@pytest.mark.parametrize("controller", ["conventional", "quadratic", "exponential"])
def test_cosimulation_matches_native_runner(native, preset, controller):
    loop = Loop(controller=controller, preset=preset)
    rows = loop.run(100.0)
    loop.free()
    reference = native(controller, preset)
    assert_agrees(rows[:, : reference.shape[1]], reference, 1)
    if controller == "conventional":
        assert abs(rows[-1, 0] - 47.07) < 0.1  # diverges at the Lambda_d zero crossing
    else:
        assert rows[-1, 0] == pytest.approx(100.0)
        assert rows[:, -1].min() >= -1e-9  # passivity margin


def test_paper_update_through_fmpy_matches_the_native_runner_and_the_results(native):
    """tank_update = 2, the paper's own ODE: from T_0 = 1 J the quadratic tank
    reproduces the native runner and the passivity margin of docs/results.md (-0.720 J);
    from T_0 = 1e-6 J the exponential tank's update overflows at t = 1 ms, and
    the FMU says so with fmi2Error instead of returning a number."""
    params = {"tank_update": UPDATES["paper"], "T_0": 1.0}
    loop = Loop(controller="quadratic", preset="step", controller_params=params, name="paper-quadratic")
    rows = loop.run(100.0)
    loop.free()
    reference = native("quadratic", "step", "--tank-update", "paper", "--t0", "1")
    assert_agrees(rows[:, : reference.shape[1]], reference, 1)
    assert f"{rows[:, -1].min():.3f}" == "-0.720"

    params = {"tank_update": UPDATES["paper"], "T_0": 1e-6}
    loop = Loop(controller="exponential", preset="step", controller_params=params, name="paper-exponential")
    loop.sample()
    loop.step(1e-3)
    with pytest.raises(FMICallException) as refused:
        loop.sample()
    assert refused.value.status == 3  # fmi2Error
    assert loop.time == pytest.approx(1e-3)
    for f in (loop.sc, loop.ctrl, loop.plant):
        f.slave.freeInstance()


def test_three_dof_cosimulation_matches_native_runner(native):
    loop = Loop(controller="exponential", preset="random", n=3)
    rows = loop.run(20.0)
    loop.free()
    reference = native("exponential", "random", "--dof", "3", "--t-end", "20")
    assert_agrees(rows[:, : reference.shape[1]], reference, 3)


def hand_force(x, v, x_d, v_d, a_d, f_ext, lam_d, d_d, k_d, f_g, lam=10.0, mu=0.05):
    """(13)/(29) with the desired impedance (18) solved for e''."""
    e, e_dot = x - x_d, v - v_d
    e_dd = (f_ext - d_d * e_dot - k_d * e) / lam_d
    return lam * (a_d + e_dd) + mu * v + f_g - f_ext


def test_simulate_fmu_on_the_controller_alone():
    # time-varying inputs; a full tank, so the force is the desired impedance's
    t = np.linspace(0.0, 5.0, 501)
    signals = np.array(
        # Lambda_d = 5 + sin t and D_d = 2 as the variable parts on Lambda_c = 10, D_c = 1
        list(zip(t, np.sin(t), np.cos(t), 0.8 + 0 * t, 0.3 + 0 * t, 3 * np.cos(2 * t), -5 + np.sin(t), 1.0 + 0 * t)),
        dtype=[("time", float), ("x", float), ("v", float), ("x_d", float), ("v_d", float), ("F_ext", float), ("Lambda_v", float), ("D_v", float)],
    )
    for controller in (CONTROLLERS["conventional"], CONTROLLERS["exponential"]):
        res = simulate_fmu(
            os.path.join(dist_dir(), "TankImpedanceController.fmu"),
            stop_time=5.0,
            output_interval=0.01,
            input=signals,
            start_values={"controller": controller, "T_max": 1e9, "T_0": 1e9, "K_c": 4.0, "F_g": 2.0},
        )
        # simulate_fmu records the outputs at t_k+1 before it sets the inputs of
        # t_k+1, so a direct-feedthrough output shows the inputs of the row before
        t_in = np.concatenate([[0.0], res["time"][:-1]])
        expected = hand_force(
            np.sin(t_in), np.cos(t_in), 0.8, 0.3, 0.0, 3 * np.cos(2 * t_in), 5 + np.sin(t_in), 2.0, 4.0, 2.0
        )
        # the input table is sampled every 10 ms like the output, so no interpolation error
        if controller == CONTROLLERS["conventional"]:
            np.testing.assert_allclose(res["F_tau"], expected, rtol=1e-9, atol=1e-9)
        else:
            # simulate_fmu never reads the outputs of the inputs it set before
            # it steps, which is how a Jacobi master passes F_tau on: the tank
            # controller then plans for the state one step ahead, predicted
            # with its model (docs/controller.md 16); here the inputs are
            # signals the force does not move, so it is near the force at the
            # sample, not equal to it
            assert np.abs(res["F_tau"] - expected)[2:].max() > 1e-3
            np.testing.assert_allclose(res["F_tau"], expected, rtol=0, atol=0.2)
        np.testing.assert_allclose(res["e"], np.sin(t_in) - 0.8, rtol=1e-9, atol=1e-12)
        if controller == CONTROLLERS["exponential"]:
            assert np.all(res["valve"] == 1.0)
            assert np.all(res["T"] > 0)


@pytest.mark.parametrize("controller", CONTROLLERS.values())
def test_setting_only_the_constant_gains_gives_that_impedance_in_fmpy(controller):
    """An fmpy user sets K_c = 20 and a position, nothing else: the variable
    parts stay at their start values (0) and the force is the constant
    impedance's, e'' = -K_c e / Lambda_c, F_tau = Lambda e'' = -2 N."""
    res = simulate_fmu(
        os.path.join(dist_dir(), "TankImpedanceController.fmu"),
        stop_time=1.0,
        output_interval=1e-3,
        start_values={"controller": controller, "K_c": 20.0, "x": 0.1},
    )
    np.testing.assert_allclose(res["F_tau"], -2.0, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(res["e"], 0.1, rtol=0, atol=0)
    if controller != CONTROLLERS["conventional"]:
        assert np.all(res["valve"] == 1.0)


@pytest.mark.parametrize("controller", CONTROLLERS.values())
def test_grounded_inputs_give_the_constant_impedance(controller):
    """A Simulink-style tool grounds every unconnected input to 0: with only
    the robot's state connected (x = 0.1 m, v = 0.2 m/s) the force is the
    constant impedance's, by hand: e'' = (-D_c v - K_c x) / Lambda_c =
    (-0.2 - 2.0) / 10, F_tau = Lambda e'' + mu v = -2.2 + 0.01 = -2.19 N."""
    c = Fmu("TankImpedanceController", f"grounded-{controller}")
    c.slave.setupExperiment(startTime=0.0)
    c.slave.enterInitializationMode()
    c.slave.setInteger([c.vr["controller"]], [controller])
    c.slave.setReal([c.vr["K_c"]], [20.0])
    inputs = [v for v in c.md.modelVariables if v.causality == "input"]
    c.slave.setReal([v.valueReference for v in inputs], [0.0] * len(inputs))
    c.slave.exitInitializationMode()
    for k in range(100):
        c.slave.setReal([v.valueReference for v in inputs], [0.0] * len(inputs))
        c.slave.setReal([c.vr["x"], c.vr["v"]], [0.1, 0.2])
        assert c.slave.getReal([c.vr["F_tau"]])[0] == pytest.approx(-2.19, rel=1e-12)
        c.slave.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
    c.free()


def test_force_depends_directly_on_the_inputs():
    c = Fmu("TankImpedanceController", "direct")
    c.initialize({"controller": CONTROLLERS["conventional"]})
    vr = c.vr
    # Lambda_d = 5, D_d = 2, K_d = 4 as variable parts on Lambda_c = 10, D_c = 1, K_c = 12
    c.slave.setReal([vr["x"], vr["v"], vr["x_d"], vr["v_d"], vr["a_d"], vr["F_ext"], vr["Lambda_v"], vr["D_v"], vr["K_v"], vr["F_g"]],
                    [1.0, 0.5, 0.8, 0.3, 0.1, 3.0, -5.0, 1.0, -8.0, 2.0])
    assert c.slave.getReal([vr["F_tau"]])[0] == pytest.approx(3.625, rel=1e-14)  # no doStep needed
    c.slave.setReal([vr["F_ext"]], [0.0])
    assert c.slave.getReal([vr["F_tau"]])[0] == pytest.approx(hand_force(1.0, 0.5, 0.8, 0.3, 0.1, 0.0, 5.0, 2.0, 4.0, 2.0), rel=1e-14)
    c.free()


def test_variable_communication_steps_stay_passive_and_exact():
    rng = np.random.default_rng(7)
    loop = Loop(controller="exponential", preset="random", name="variable")
    margins, t = [], 0.0
    while t < 30.0:
        row = loop.sample()
        margins.append(row[-1])
        h = float(rng.choice([0.5e-3, 1e-3, 3e-3, 10e-3, 20e-3]))
        loop.step(h)
        t = loop.time
    loop.free()
    assert min(margins) >= -1e-9
    # the plant is exact for any step: one step of 2h equals two of h
    a, b = Fmu("ImpedancePlant", "a"), Fmu("ImpedancePlant", "b")
    for p in (a, b):
        p.initialize({"v0": 1.0, "mu": 0.8})
        p.slave.setReal(p.vrs("F_tau", "F_ext"), [3.0, -1.0])
    a.slave.doStep(0.0, 0.2)
    b.slave.doStep(0.0, 0.1)
    b.slave.doStep(0.1, 0.1)
    np.testing.assert_allclose(a.slave.getReal(a.vrs("x", "v")), b.slave.getReal(b.vrs("x", "v")), rtol=1e-14)
    a.free()
    b.free()


def run_steps(loop, k, h=1e-3):
    rows = []
    for _ in range(k):
        rows.append(loop.sample())
        loop.step(h)
    return np.array(rows)


def test_reset_starts_over_identically():
    loop = Loop(controller="exponential", preset="step", name="reset")
    first = run_steps(loop, 2000)
    for f, params in ((loop.sc, {"force.kind": FORCES["step"]}), (loop.ctrl, {"controller": CONTROLLERS["exponential"], "step_size_hint": 1e-3}), (loop.plant, {})):
        f.slave.reset()
        f.initialize(params)
    loop.time = 0.0
    second = run_steps(loop, 2000)
    loop.free()
    assert np.array_equal(first, second)


def test_serialized_state_continues_bit_identically():
    loop = Loop(controller="quadratic", preset="random", name="state")
    run_steps(loop, 3000)
    fmus = (loop.sc, loop.ctrl, loop.plant)
    blobs = [f.slave.serializeFMUstate(f.slave.getFMUstate()) for f in fmus]
    t_saved = loop.time
    after = run_steps(loop, 3000)
    # restore the same instances and continue again
    for f, blob in zip(fmus, blobs):
        f.slave.setFMUstate(f.slave.deSerializeFMUstate(blob))
    loop.time = t_saved
    again = run_steps(loop, 3000)
    assert np.array_equal(after, again)
    # and into fresh instances of the same FMUs
    fresh = Loop(controller="quadratic", preset="random", name="fresh")
    for f, blob in zip((fresh.sc, fresh.ctrl, fresh.plant), blobs):
        f.slave.setFMUstate(f.slave.deSerializeFMUstate(blob))
    fresh.time = t_saved
    third = run_steps(fresh, 3000)
    assert np.array_equal(after, third)
    loop.free()
    fresh.free()


def test_two_instances_side_by_side_are_independent():
    alone = {}
    for c in ("conventional", "exponential"):
        loop = Loop(controller=c, preset="step", name=f"alone-{c}")
        alone[c] = run_steps(loop, 3000)
        loop.free()
    a = Loop(controller="conventional", preset="step", name="side-a")
    b = Loop(controller="exponential", preset="step", name="side-b")
    rows_a, rows_b = [], []
    for _ in range(3000):
        rows_a.append(a.sample())
        rows_b.append(b.sample())
        a.step(1e-3)
        b.step(1e-3)
    a.free()
    b.free()
    assert np.array_equal(np.array(rows_a), alone["conventional"])
    assert np.array_equal(np.array(rows_b), alone["exponential"])


@pytest.mark.parametrize("path", FMUS, ids=os.path.basename)
def test_documentation_lists_every_enumeration_code(path):
    """fmpy's start_values take enumeration codes, so the FMU's documentation
    lists each code next to its item, as the XML declares them."""
    import zipfile

    from fmpy import read_model_description

    md = read_model_description(path)
    html = zipfile.ZipFile(path).read("documentation/index.html").decode()
    types = {t.name: t for t in md.typeDefinitions}
    for v in md.modelVariables:
        if v.type == "Enumeration":
            assert f"<code>{v.name}</code>" in html
            for item in types[v.declaredType.name].items:
                assert f"<li><code>{item.value}</code> = <code>{item.name}</code>" in html, (v.name, item.name)


@pytest.mark.parametrize("path", FMUS, ids=os.path.basename)
def test_every_fmu_carries_an_icon_and_vendor_metadata(path):
    """model.png at the root (FMI 2.0 lets tools show it on the block), and the
    author, version, copyright, license and generation time a vendor expects."""
    import struct
    import zipfile

    from fmpy import read_model_description

    png = zipfile.ZipFile(path).read("model.png")
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    width, height = struct.unpack(">II", png[16:24])
    assert (width, height) == (128, 128)
    md = read_model_description(path)
    assert md.author and md.version and md.copyright and md.license
    assert md.generationDateAndTime and md.generationDateAndTime.endswith("Z")
