"""dist/PaperExperiment.ssp in two SSP engines, each against a master of ours
that reads the same package and steps the FMUs in that engine's order.

* fmpy's `simulate_ssp`: every connector starts at 0; each step sets every
  component's inputs from the connectors, steps it and reads its outputs
  (scenario, controller, plant), and then copies every connection.
* OSP libcosim (`CosimExecution.from_ssp_file`): outputs are copied to inputs
  during initialization and after every step, all FMUs stepping first. A
  preset other than the SSD's own is applied as initial values, through the
  choices' Integer twins (libcosim drops Enumerations).
"""

import os
import xml.etree.ElementTree as ET

import numpy as np
import pytest
from fmpy.ssp.ssd import read_ssd, read_ssv
from fmpy.ssp.simulation import simulate_ssp

from tank_impedance_study.master import dist_dir, run_like_libcosim
from tank_impedance_study import ssp
from tank_impedance_study.ssp import NS, Package

SSP = os.path.join(dist_dir(), "PaperExperiment.ssp")
PRESETS = ["free", "step", "random"]
DT, T_END = 1e-3, 25.0  # the step preset's force comes at 20 s


@pytest.fixture(scope="module")
def package():
    return Package(SSP)


def test_the_package_validates_and_holds_what_the_experiment_needs(package):
    ssd = read_ssd(SSP)  # fmpy validates it against the SSP 1.0 schema
    assert [e.name for e in ssd.system.elements] == ["scenario", "controller", "plant"]
    assert package.stop == 100.0
    assert len(package.wires) == 11
    units = {c.get("unit") for c in ET.parse(os.path.join(package.dir, "SystemStructure.ssd")).getroot().iter(f"{{{NS['ssc']}}}Real")}
    assert {"m", "m/s", "N", "kg", "J"} <= units
    for preset in PRESETS:
        read_ssv(os.path.join(package.dir, "resources", f"{preset}.ssv"))  # validates too
        params = package.parameters(preset)
        assert params["controller"]["controller_code"] == 3
        assert params["scenario"]["force.kind_code"] == {"free": 1, "step": 2, "random": 3}[preset]


def fmpy_like_ssp(package, preset):
    """fmpy's SSP loop, ours: connectors at 0, each component sets, steps and
    reads in turn, then every connection is copied."""
    f = package.instances(preset, "ssp-like")
    for m in f.values():
        m.slave.enterInitializationMode()
        m.slave.exitInitializationMode()
    value = {(name, c): 0.0 for name, _, cs in package.components for c, _ in cs}
    rows, t = [], 0.0
    while t < T_END:
        for name, _, connectors in package.components:
            m = f[name]
            ins = [c for c, kind in connectors if kind == "input"]
            outs = [c for c, kind in connectors if kind == "output"]
            m.slave.setReal([m.vr[c] for c in ins], [value[(name, c)] for c in ins])
            m.slave.doStep(currentCommunicationPoint=t, communicationStepSize=DT)
            for c, v in zip(outs, m.slave.getReal([m.vr[c] for c in outs])):
                value[(name, c)] = v
        for a, va, b, vb in package.wires:
            value[(b, vb)] = value[(a, va)]
        rows.append([t] + [value[(name, c)] for name, _, cs in package.components for c, _ in cs])
        t += DT
    for m in f.values():
        m.free()
    return np.array(rows)


@pytest.mark.parametrize("preset", PRESETS)
def test_fmpy_simulate_ssp_equals_our_master_and_stays_passive(package, preset, capfd):
    ours = fmpy_like_ssp(package, preset)
    capfd.readouterr()  # what our master's FMUs logged: the same as fmpy's, below
    theirs = simulate_ssp(SSP, stop_time=T_END, step_size=DT, parameter_set=read_ssv(os.path.join(package.dir, "resources", f"{preset}.ssv")))
    # fmpy's default logger prints what the FMUs log (warnings reach it with
    # logging off). Nothing about the tank at the start, whose jump is the
    # reference's. Each component reads its inputs a step old (a Jacobi
    # loop), so the plant holds each force a step late; the controller
    # detects it (an info, once, which fmpy's logger does not print with
    # logging off) and plans for the state at which its force
    # acts (docs/controller.md 16): no preset dips below T_min any more
    # (before, random dipped at 16.9 s by 2.5 %, step at 30.4 s)
    printed = capfd.readouterr()
    lines = (printed.out + printed.err).splitlines()
    warnings = [line for line in lines if "T_min" in line]
    assert warnings == [], warnings
    names = ["time"] + [f"{name}.{c}" for name, _, cs in package.components for c, _ in cs]
    assert list(theirs.dtype.names) == names
    assert ours.shape == (len(theirs), len(names))
    for col, name in enumerate(names):
        scale = max(1.0, np.max(np.abs(ours[:, col])))
        worst = np.max(np.abs(theirs[name] - ours[:, col]))
        assert worst <= 1e-12 * scale, f"{preset}: {name} differs by {worst:.3e}"
    assert theirs["controller.passivity_margin"].min() >= -1e-9
    assert np.abs(theirs["controller.e"]).max() < 5.0
    # fmpy's inputs start at 0, so v_d jumps by 1 m/s at the first step: a
    # jump of the reference, booked as reference energy (5 J), not charged
    # to the tank (docs/controller.md §14)
    tank = theirs["controller.T"]
    assert tank.min() >= 0.1 * (1 - 1e-6), preset
    # the jump's 5 J (e' from 0 to -1 m/s) is the reference's; the outputs
    # fmpy records are read after each step, before new inputs, so they hold
    # a step's worth of stale reference (about 1e-2 J here), never committed
    jump = theirs["controller.reference_energy"]
    assert jump[1] == pytest.approx(5.0, abs=1e-3), preset
    assert np.abs(jump[1:] - 5.0).max() < 0.05, preset


def libcosim_run(preset, record, apply=True):
    pkg = Package(SSP)
    return ssp.libcosim_run(pkg, pkg.parameters(preset) if apply else None, record, T_END, DT)


def fmpy_like_libcosim(package, preset, record):
    return run_like_libcosim(package.instances(preset, "cosim-like"), package.wires, record, int(round(T_END / DT)), DT)


RECORD = [("plant", "x"), ("plant", "v"), ("controller", "F_tau"), ("controller", "e"), ("controller", "T"), ("controller", "passivity_margin"), ("scenario", "F_ext"), ("controller", "reference_energy")]


@pytest.mark.parametrize("preset", ["free", "random"])  # step: the SSD's own, tested in test_importers too
def test_libcosim_runs_the_package_with_every_preset(package, preset):
    cosim = libcosim_run(preset, RECORD)
    ours = fmpy_like_libcosim(package, preset, RECORD)
    assert cosim.shape == ours.shape
    for col, (m, n) in enumerate(RECORD):
        scale = max(1.0, np.max(np.abs(ours[:, col])))
        worst = np.max(np.abs(cosim[:, col] - ours[:, col]))
        assert worst <= 1e-12 * scale, f"{preset}: {m}.{n} differs by {worst:.3e}"
    assert cosim[:, 5].min() >= -1e-9
    assert np.abs(cosim[:, 3]).max() < 5.0
    assert cosim[:, 4].min() >= 0.65 * 0.1
    # the preset reached the scenario FMU through force.kind_code
    f_ext = cosim[:, 6]
    assert (np.all(f_ext == 0.0)) == (preset == "free")
    # libcosim exchanges values at initialization: the reference never jumps,
    # so the controller books every step as it did before it told jumps apart
    assert np.all(cosim[:, 7] == 0.0)


def test_libcosim_runs_the_package_as_it_is(package):
    """No initial values: the SSD's parameter set is the FMUs' start values (step)."""
    cosim = libcosim_run("step", RECORD, apply=False)
    f = package.parameters("step")
    assert f["scenario"]["force.time"] == 20.0
    assert cosim[:, 5].min() >= -1e-9
    assert cosim[int(21.0 / DT), 6] == 5.0  # the step force
    assert np.all(cosim[:, 7] == 0.0)  # no jump of the reference
