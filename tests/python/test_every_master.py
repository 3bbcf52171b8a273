"""Every SSP package, every parameter set, from t = 0 in the masters users
run, with no change to them (docs/controller.md §16): fmpy's `simulate_ssp`
(a Jacobi loop whose connectors start at 0) and libcosim (Jacobi, the set
applied as initial values). Each run completes, keeps T >= T_min (1 - 1e-5) and the margin
>= -1e-9 J, and tracks within 1.5 times the native runner's rms error."""

import json
import math
import os
import subprocess

import pytest

from conftest import NATIVE
from tank_impedance_study.master import dist_dir
from tank_impedance_study.masters import PACKAGES, fmpy_ssp, libcosim
from tank_impedance_study.ssp import Package

SETS = {
    "Paper": ["free", "random", "step"],
    "PandaJoint": ["frozen", "frozen-payload1", "inputs", "inputs-payload1"],
    "PandaCartesian": ["frozen", "frozen-payload1", "inputs", "inputs-payload1"],
}
CASES = [(k, s) for k, sets in SETS.items() for s in sets]


@pytest.fixture(scope="module")
def packages():
    return {k: Package(os.path.join(dist_dir(), f)) for k, (f, _) in PACKAGES.items()}


def native_rms(key: str, name: str, t_end: float, tmp_path) -> float:
    if key == "Paper":
        args = ["--scenario", name]
    else:
        model, _, payload = name.partition("-payload")
        args = [
            "--scenario", "panda-joints" if key == "PandaJoint" else "panda-cartesian",
            "--robot-model", "inputs" if model == "inputs" else "parameters",
            "--payload", payload or "0", "--model-error-gain", "0.5",
        ]
    out = tmp_path / "native.json"
    subprocess.run([NATIVE, "simulate", "--controller", "exponential", "--t-end", str(t_end), *args, "--json", str(out)], check=True, capture_output=True)
    return json.loads(out.read_text())["rms_error"]


@pytest.mark.parametrize("master", ["fmpy", "libcosim"])
@pytest.mark.parametrize("key,name", CASES)
def test_every_set_runs_passively_in_every_master(packages, key, name, master, tmp_path):
    package = packages[key]
    assert package.sets == SETS[key]
    t_end = PACKAGES[key][1]
    s = (fmpy_ssp if master == "fmpy" else libcosim)(package, key, name, t_end)
    assert s["ended"] == "ok", s
    assert s["steps"] >= s["of"], s
    # T >= 0; and the valve keeps T_min, to 1.1e-6 of it (random at 46.2 s,
    # where even a closed valve cannot keep it: the paper's Lambda_d floor)
    assert s["T_min"] >= 0.1 * (1 - 1e-5), s
    assert s["margin_min"] >= -1e-9, s
    assert s["rms"] <= 1.5 * native_rms(key, name, t_end, tmp_path), s


@pytest.mark.parametrize("delay", [1, 2])
def test_our_master_with_an_actuation_delay_is_the_native_runner_bit_for_bit(packages, delay, tmp_path):
    # the project's fmpy master holds each F_tau `delay` samples late and
    # tells the controller by its parameter, as `simulate --actuation-delay`
    from tank_impedance_study.master import run

    package = packages["PandaJoint"]
    ours = run(package.experiment("inputs", t_end=3.0), package.fmus(), "exponential", "panda-joints", tag=f"d{delay}", actuation_delay=delay)
    out = tmp_path / "native.json"
    subprocess.run(
        [NATIVE, "simulate", "--controller", "exponential", "--scenario", "panda-joints", "--model-error-gain", "0.5",
         "--t-end", "3", "--actuation-delay", str(delay), "--json", str(out)],
        check=True,
        capture_output=True,
    )
    assert ours == json.loads(out.read_text())


def test_our_master_in_jacobi_order_is_detected_and_planned_for(packages):
    # master="jacobi": every output read after a step, then every input set;
    # the controller detects it and plans one sample ahead, as the native
    # runner's --master jacobi does (its recorded outputs are the ones read
    # after the step, so compare the tank, not the bits)
    from tank_impedance_study.master import run

    package = packages["PandaJoint"]
    s = run(package.experiment("inputs", t_end=3.0), package.fmus(), "exponential", "panda-joints", tag="jacobi", master="jacobi")
    assert not s["diverged"], s
    assert s["tank_energy_min"] >= 0.9 and s["passivity_margin_min"] >= -1e-9, s


@pytest.mark.parametrize("key", list(PACKAGES))
def test_every_connection_joins_equal_units(packages, key):
    # OMSimulator refuses a connection whose ends declare different units
    # (before, plant.q[1] in rad -> controller.x[1] in m): the N = 7 models
    # are the Panda's joints, in rad and N m (docs/fmus.md, "Units")
    import xml.etree.ElementTree as ET

    from tank_impedance_study.ssp import NS

    package = packages[key]
    root = ET.parse(os.path.join(package.dir, "SystemStructure.ssd")).getroot()
    unit = {}
    for c in root.find("ssd:System/ssd:Elements", NS):
        for k in c.find("ssd:Connectors", NS):
            real = k.find("ssc:Real", NS)
            unit[(c.get("name"), k.get("name"))] = None if real is None else real.get("unit")
    assert package.wires
    for a, va, b, vb in package.wires:
        assert unit[(a, va)] == unit[(b, vb)], (key, a, va, unit[(a, va)], b, vb, unit[(b, vb)])


def test_the_controller_holds_f_g_until_a_model_arrives_and_tells_a_jacobi_master():
    # TankImpedanceController7 with its model from the inputs, driven as a
    # Jacobi master drives it: first samples all 0 (no model yet), then the
    # inputs of each step set and the step taken without reading the outputs
    from tank_impedance_study.master import Fmu

    messages = []  # (the master's log sink is FMI 2.0's)
    c = Fmu("TankImpedanceController", "hold", n=7, messages=messages, logging_on=True)
    c.initialize({"robot_model_code": 2, "controller": 3})
    eye = [1.0 if i == j else 0.0 for i in range(7) for j in range(7)]
    f_g = [float(i) for i in range(7)]
    c.set(c.vrs("Lambda_m"), [0.0] * 49)
    c.set(c.vrs("F_g"), f_g)
    assert c.get(c.vrs("F_tau")) == f_g  # F_g is held
    t, h = 0.0, 1e-3
    c.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
    t += h
    texts = [m[2] for m in messages]
    assert sum("Lambda_m is all zeros" in x for x in texts) == 1, texts
    # the model arrives; the master sets inputs and steps without a read
    c.set(c.vrs("Lambda_m"), eye)
    for k in range(5):
        c.set(c.vrs("x"), [0.01 * k] * 7)
        c.set(c.vrs("v"), [0.01] * 7)
        c.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
        read = c.get(c.vrs("F_tau"))  # after the step, as a Jacobi master reads
        assert all(math.isfinite(x) for x in read)
    texts = [m[2] for m in messages]
    assert sum("a Jacobi master" in x and "plans each force" in x for x in texts) == 1, texts
    assert c.get(c.vrs("T"))[0] >= 0.0
    c.free()
