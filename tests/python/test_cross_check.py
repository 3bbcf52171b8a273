"""The FMI Cross-Check submission that `fmu-build --cross-check dist/cross-check`
writes: fmpy's own validator finds no problem in it, and simulating each FMU
from its `_in.csv` with its `_ref.opt` reproduces `_ref.csv`, within the
cross-check's tolerance and, since the reference is this FMU's own, exactly."""

import glob
import os

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.cross_check import validate_result
from fmpy.cross_check.validate_vendor_repo import read_csv, validate_repo
from fmpy.util import read_ref_opt_file

from tank_impedance_study.master import dist_dir

ROOT = os.path.join(dist_dir(), "cross-check")
MODELS = ["ImpedanceScenario", "TankImpedanceController", "ImpedancePlant"]
PLATFORMS = ["linux64", "win64"]


def model_dirs():
    dirs = sorted(glob.glob(os.path.join(ROOT, "fmus", "2.0", "cs", "*", "tank-impedance", "*", "*")))
    assert dirs, f"no cross-check tree in {ROOT}: build it with fmu-build --cross-check"
    return dirs


def test_the_tree_has_every_model_on_every_platform_with_its_files():
    found = {(d.split(os.sep)[-4], os.path.basename(d)) for d in model_dirs()}
    assert found == {(p, m) for p in PLATFORMS for m in MODELS}
    for d in model_dirs():
        m = os.path.basename(d)
        names = set(os.listdir(d))
        want = {f"{m}.fmu", f"{m}_ref.csv", f"{m}_ref.opt", f"{m}_cc.log", "ReadMe.txt"}
        if m != "ImpedanceScenario":
            want.add(f"{m}_in.csv")
        assert names == want, d


def test_fmpy_validate_vendor_repo_reports_no_problems():
    fmu_count, result_count, problems = validate_repo(ROOT)
    assert problems == []
    assert fmu_count == len(MODELS) * len(PLATFORMS)


@pytest.mark.parametrize("model", MODELS)
def test_simulating_with_the_input_file_reproduces_the_reference(model):
    d = os.path.join(ROOT, "fmus", "2.0", "cs", "linux64", "tank-impedance")
    (d,) = glob.glob(os.path.join(d, "*", model))
    opt = read_ref_opt_file(os.path.join(d, f"{model}_ref.opt"))
    reference = read_csv(os.path.join(d, f"{model}_ref.csv"))
    in_csv = os.path.join(d, f"{model}_in.csv")
    inputs = read_csv(in_csv) if os.path.isfile(in_csv) else None
    result = simulate_fmu(
        os.path.join(d, f"{model}.fmu"),
        start_time=opt["StartTime"],
        stop_time=opt["StopTime"],
        output_interval=opt["StepSize"],
        input=inputs,
        output=list(reference.dtype.names[1:]),
    )
    assert validate_result(result, reference, opt["StartTime"], opt["StopTime"]) is None
    # the reference is this FMU's own run: every sample, every output, exactly
    assert len(result) == len(reference)
    np.testing.assert_array_equal(result["time"], reference["time"])
    for name in reference.dtype.names[1:]:
        np.testing.assert_array_equal(result[name], reference[name], err_msg=name)
