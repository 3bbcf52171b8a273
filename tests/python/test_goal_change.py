"""A new goal at runtime through the FMUs (docs/controller.md §14).

As a user of a robot would try it: the controller and the plant FMUs at
their defaults, `x_d` held at 0 and changed to a new goal at t = 1 s. The
table of docs/results.md is what fmpy measures; the controller tells the
jump once, as an info, and warns of nothing. And the scenario FMU's goal change, while the
gains vary, equals the native runner bit for bit.
"""

import os
import re
import subprocess

import numpy as np
import pytest
from tank_impedance_study.master import CONTROLLERS, Fmu, Loop

from conftest import NATIVE, ROOT


def published_goal_table() -> dict:
    """{goal: (min T, final T, final x, reference_energy)} as printed."""
    text = open(os.path.join(ROOT, "docs", "results.md"), encoding="utf-8").read()
    rows = {}
    header = text.index("| new goal A | min T after the jump (J) |")
    for line in text[header:].splitlines()[2:]:
        if not line.startswith("|"):
            break
        cells = [c.strip() for c in line.strip("|").split("|")]
        goal = float(cells[0].removesuffix(" m"))
        rows[goal] = (cells[1], cells[2], cells[3].removesuffix(" (moving)"), cells[4])
    return rows


def run_goal_change(goal: float, controller: str, logger) -> dict:
    # logging on: the controller's info on the jump is of category logEvents
    c = Fmu("TankImpedanceController", f"goal-controller-{goal}-{controller}", logger=logger, logging_on=True)
    p = Fmu("ImpedancePlant", f"goal-plant-{goal}-{controller}")
    c.initialize({"controller": CONTROLLERS[controller]})
    p.initialize()
    vr = c.vr
    t, dt = 0.0, 1e-3
    lowest, x = np.inf, 0.0
    for k in range(5001):
        x, v = p.slave.getReal([p.vr["x"], p.vr["v"]])
        c.slave.setReal([vr["x"], vr["v"], vr["x_d"]], [x, v, goal if t >= 1.0 else 0.0])
        f_tau, tank, reference = c.slave.getReal([vr["F_tau"], vr["T"], vr["reference_energy"]])
        if t >= 1.0:
            lowest = min(lowest, tank)
        p.slave.setReal([p.vr["F_tau"]], [f_tau])
        if k == 5000:
            break
        for f in (c, p):
            f.slave.doStep(currentCommunicationPoint=t, communicationStepSize=dt)
        t += dt
    c.free()
    p.free()
    return {"min T": lowest, "final T": tank, "final x": x, "reference": reference}


def test_a_new_goal_in_fmpy_is_the_published_table():
    from tank_impedance_study import master

    for goal, printed in published_goal_table().items():
        name = f"goal-controller-{goal}-exponential"
        messages = master.SINKS.setdefault(name, [])
        messages.clear()
        try:
            got = run_goal_change(goal, "exponential", master.CALLBACKS)
        finally:
            master.SINKS.pop(name, None)
        for (key, digits), text in zip(
            [("min T", 2), ("final T", 2), ("final x", 3), ("reference", 2)], printed
        ):
            assert f"{got[key]:.{digits}f}" == text, (goal, key, got[key], text)
        jumps = [m for m in messages if m[0] == 0 and m[1] == "logEvents" and "the reference jumped" in m[2]]
        warnings = [m for m in messages if m[0] == 1]
        assert len(jumps) == 1, messages
        assert warnings == [], warnings
        assert re.search(rf"x_d and v_d are {goal:g} m and 0 m/s from where the step assumed them", jumps[0][2]), jumps[0][2]


@pytest.mark.parametrize("controller", ["quadratic", "exponential", "conventional"])
def test_a_new_goal_while_the_gains_vary_equals_the_native_runner(tmp_path, controller):
    """The step preset with the scenario FMU's goal change (5 m at 30 s)."""
    printed = subprocess.run([NATIVE, "scenario", "--print", "step"], check=True, capture_output=True, text=True)
    text = printed.stdout.replace("[trajectory]\n", "[trajectory]\ngoal_offset = 5.0\ngoal_time = 30.0\n", 1)
    path = tmp_path / "goal.toml"
    path.write_text(text)
    csv = tmp_path / "goal.csv"
    subprocess.run(
        [NATIVE, "simulate", "--controller", controller, "--scenario-file", str(path), "--csv", str(csv)],
        check=True,
        capture_output=True,
    )
    reference = np.genfromtxt(csv, delimiter=",", skip_header=1)
    loop = Loop(
        controller=controller,
        preset="step",
        scenario_params={"trajectory.goal_offset": 5.0, "trajectory.goal_time": 30.0},
        name=f"goal-{controller}",
    )
    rows = loop.run(100.0)
    loop.free()
    assert rows.shape[0] == reference.shape[0]
    for col in range(reference.shape[1]):
        if not np.all(np.isnan(reference[:, col])):  # no tank: the CSV leaves T, x_t, sigma empty
            np.testing.assert_array_equal(rows[:, col], reference[:, col], err_msg=f"column {col}")
    x_d = rows[:, 3]
    t = rows[:, 0]
    # the reference jumped by the goal offset at 30 s
    k = np.argmax(t >= 30.0)
    assert x_d[k] - x_d[k - 1] == pytest.approx(5.0, abs=0.01)
    if controller != "conventional":
        assert rows[:, 8].min() >= 0.075  # T, never below 0.75 T_min
        assert rows[:, -1].min() >= -1e-9  # the passivity margin, booked piecewise
