"""A second importer (OSP libcosim, via libcosimpy) and a second checker
(fmu-manipulation-toolbox's fmutool -check)."""

import glob
import os
import subprocess
import sys

import numpy as np
import pytest

from tank_impedance_study.master import Fmu, dist_dir, run_like_libcosim

FMUS = sorted(glob.glob(os.path.join(dist_dir(), "*.fmu")))
STEPS, DT = 30_000, 1e-3
SCENARIO, CONTROLLER, PLANT = "ImpedanceScenario", "TankImpedanceController", "ImpedancePlant"
# connections: (from model, variable, to model, variable)
WIRES = [(SCENARIO, n, CONTROLLER, n) for n in ["x_d", "v_d", "a_d", "Lambda_v", "D_v", "K_v", "F_ext"]] + [
    (SCENARIO, "F_ext", PLANT, "F_ext"),
    (PLANT, "x", CONTROLLER, "x"),
    (PLANT, "v", CONTROLLER, "v"),
    (CONTROLLER, "F_tau", PLANT, "F_tau"),
]
RECORD = [(PLANT, "x"), (PLANT, "v"), (CONTROLLER, "F_tau"), (CONTROLLER, "e"), (CONTROLLER, "T"), (CONTROLLER, "valve"), (CONTROLLER, "passivity_margin")]


@pytest.mark.parametrize("path", FMUS, ids=os.path.basename)
def test_fmutool_check_reports_nothing(path):
    fmutool = os.path.join(os.path.dirname(sys.executable), "fmutool")
    out = subprocess.run([fmutool, "-input", path, "-check"], capture_output=True, text=True, check=True)
    text = out.stdout + out.stderr
    assert "No semantic error against the FMI-2 standard" in text, text
    assert "ERROR" not in text and "WARNING" not in text.replace("WARNING    ", ""), text


def run_libcosim():
    """The step preset with the exponential tank (the FMUs' start values) in libcosim."""
    from fmpy import read_model_description
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.ERROR)
    ex = CosimExecution.from_step_size(step_size=int(round(DT * 1e9)))
    index, vrs = {}, {}
    for m in (SCENARIO, CONTROLLER, PLANT):
        path = os.path.join(dist_dir(), f"{m}.fmu")
        index[m] = ex.add_local_slave(local_slave=CosimLocalSlave(fmu_path=path, instance_name=m))
        vrs[m] = {v.name: v.valueReference for v in read_model_description(path).modelVariables}
    for a, va, b, vb in WIRES:
        assert ex.connect_real_variables(index[a], vrs[a][va], index[b], vrs[b][vb]) == 0  # C status: 0 is success
    obs = CosimObserver.create_last_value()
    ex.add_observer(observer=obs)
    rows = []
    for _ in range(STEPS):
        ex.step()
        rows.append([obs.last_real_values(index[m], [vrs[m][n]])[0] for m, n in RECORD])
    return np.array(rows)


def run_fmpy_like_libcosim():
    """The same FMUs in fmpy, with libcosim's fixed-step algorithm."""
    f = {m: Fmu(m, f"jacobi-{m}") for m in (SCENARIO, CONTROLLER, PLANT)}
    for m in f.values():
        m.slave.setupExperiment(startTime=0.0)
    return run_like_libcosim(f, WIRES, RECORD, STEPS, DT)


def test_libcosim_gives_the_same_results_as_fmpy():
    cosim = run_libcosim()
    fmpy_rows = run_fmpy_like_libcosim()
    assert cosim.shape == fmpy_rows.shape == (STEPS, len(RECORD))
    for col, (m, n) in enumerate(RECORD):
        scale = max(1.0, np.max(np.abs(fmpy_rows[:, col])))
        worst = np.max(np.abs(cosim[:, col] - fmpy_rows[:, col]))
        assert worst <= 1e-12 * scale, f"{m}.{n}: libcosim and fmpy differ by {worst:.3e}"
    # and the loop did what the step scenario does: bounded, passive
    assert np.max(np.abs(cosim[:, 3])) < 5.0
    assert cosim[:, 6].min() >= -1e-9
