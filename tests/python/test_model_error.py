"""Model error, friction and a wall through the FMUs (docs/controller.md §13).

The plant FMU is not the controller's model: 30 % heavier, with Coulomb
friction and a wall whose sensed force (`F_sensed`) the master connects to
the controller's `F_ext`. The loop must equal the native runner with the same
scenario file bit for bit, and the controller must warn once per episode in
which `T` falls below `T_min`.
"""

import json
import subprocess

import numpy as np
from tank_impedance_study.master import CONTROLLERS, PRESETS, Fmu, enumeration_codes, step_count

from conftest import NATIVE

SENSING = enumeration_codes("TankImpedanceController", "ForceSensing")

SCENARIO = """
t_end = {t_end}
dt = {dt}
[trajectory]
amplitude = 10.0
omega = 0.1
[impedance]
Lambda = {{ constant = 10.0, amplitude = 10.0, omega = 0.1 }}
D      = {{ constant = 1.0,  amplitude = 0.6,  omega = 1.0 }}
K      = {{ constant = 12.0, amplitude = 10.0, omega = 1.0 }}
[plant]
Lambda = {lam}
mu = 0.5
F_g = 0.0
F_c = {f_c}
[model]
Lambda = 10.0
mu = 0.05
[force]
kind = "step"
magnitude = 5.0
time = 20.0
[tank]
T_max = 20.0
T_min = 0.1
T_0 = 1.0
"""


def native(tmp_path, text, *extra):
    path = tmp_path / "model_error.toml"
    path.write_text(text)
    csv, js = tmp_path / "native.csv", tmp_path / "native.json"
    subprocess.run(
        [NATIVE, "simulate", "--controller", "exponential", "--scenario-file", str(path),
         "--csv", str(csv), "--json", str(js), *extra],
        check=True,
        capture_output=True,
    )
    return np.genfromtxt(csv, delimiter=",", skip_header=1), json.loads(js.read_text())


def run_fmus(dt, t_end, plant_params, controller_params, logger=None):
    """The master: plant's F_sensed -> controller's F_ext; scenario's F_ext -> plant."""
    sc = Fmu("ImpedanceScenario", "scenario", 1)
    ctrl = Fmu("TankImpedanceController", "controller", 1, logger=logger)
    plant = Fmu("ImpedancePlant", "plant", 1)
    sc.initialize(PRESETS["step"])
    ctrl.initialize({"controller": CONTROLLERS["exponential"], "step_size_hint": dt, **controller_params})
    plant.initialize(plant_params)
    sc_out = sc.vrs("x_d", "v_d", "a_d", "Lambda_v", "D_v", "K_v", "F_ext")
    c_in = ctrl.vrs("x_d", "v_d", "a_d", "Lambda_v", "D_v", "K_v", "x", "v", "F_ext")
    c_out = ctrl.vrs("F_tau", "T", "model_error_energy")
    rows, t = [], 0.0
    steps = step_count(t_end, dt)
    for k in range(steps + 1):
        s = sc.get(sc_out)
        plant.set(plant.vrs("F_ext"), s[-1:])
        x, v, sensed = plant.get(plant.vrs("x", "v", "F_sensed"))
        ctrl.set(c_in, s[:-1] + [x, v, sensed])
        f_tau, tank, error_energy = ctrl.get(c_out)
        plant.set(plant.vrs("F_tau"), [f_tau])
        rows.append([t, x, v, sensed, f_tau, tank, error_energy])
        if k == steps:
            break
        for f in (sc, ctrl, plant):
            f.slave.doStep(currentCommunicationPoint=t, communicationStepSize=dt)
        t += dt
    for f in (sc, ctrl, plant):
        f.free()
    return np.array(rows)


def test_a_wrong_model_friction_and_a_wall_equal_the_native_runner_bit_for_bit(tmp_path):
    dt, t_end = 0.005, 30.0
    text = SCENARIO.format(t_end=t_end, dt=dt, lam=13.0, f_c=1.0) + "[wall]\nx = 5.0\nK = 1000.0\nD = 5.0\n"
    # a robot is in the loop: cancel the measured model error at the
    # recommended rate, in both
    ref, summary = native(tmp_path, text, "--model-error-gain", "0.5")
    rows = run_fmus(
        dt,
        t_end,
        {"Lambda": 13.0, "mu": 0.5, "F_c": 1.0, "wall_x": 5.0, "wall_K": 1000.0, "wall_D": 5.0},
        {"force_sensing": SENSING["continuous"], "model_error_gain": 0.5},
    )
    assert rows.shape[0] == ref.shape[0]
    # native CSV: time,x,v,x_d,v_d,e,F_tau,F_ext,T,x_t,sigma,valve
    for name, ours, theirs in [
        ("x", rows[:, 1], ref[:, 1]),
        ("v", rows[:, 2], ref[:, 2]),
        ("F_ext (sensed)", rows[:, 3], ref[:, 7]),
        ("F_tau", rows[:, 4], ref[:, 6]),
        ("T", rows[:, 5], ref[:, 8]),
    ]:
        assert np.array_equal(ours, theirs), f"{name} differs at row {np.argmax(ours != theirs)}"
    assert rows[:, 3].min() < -50.0, "the robot touched the wall and the sensor saw it"
    assert rows[:, 5].min() >= 0.65 * 0.1, "T stays solvent"
    assert rows[-1, 6] == summary["model_error_energy"]
    assert abs(summary["model_error_energy"]) > 1e-3, "the model error is reported"


def test_the_controller_warns_once_per_episode_below_t_min(tmp_path):
    # a model error the controller does not cancel (model_error_gain = 0):
    # the tank dips below T_min now and then, and each dip is one warning
    dt, t_end = 0.001, 60.0
    text = SCENARIO.format(t_end=t_end, dt=dt, lam=15.0, f_c=0.0)
    _, summary = native(tmp_path, text, "--model-error-gain", "0")
    episodes = summary["tank_low_episodes"]
    assert episodes >= 1
    # the study package's process-wide logger: fmpy's native log proxy has one
    # slot per process, so a logger of this test's own would dangle after it
    from tank_impedance_study import master

    messages = master.SINKS.setdefault("controller", [])
    messages.clear()
    try:
        rows = run_fmus(dt, t_end, {"Lambda": 15.0, "mu": 0.5}, {"model_error_gain": 0.0}, logger=master.CALLBACKS)
    finally:
        master.SINKS.pop("controller", None)
    warnings = [m for m in messages if m[0] == 1 and m[1] == "logStatusWarning" and "the tank is below T_min" in m[2]]
    assert len(warnings) == episodes, (len(warnings), episodes, messages[:3])
    assert rows[:, 5].min() < 0.1 * (1 - 1e-6)
