"""dist/PandaJointExperiment.ssp and dist/PandaCartesianExperiment.ssp:
valid SSP 1.0 (fmpy checks them against the schema), four parameter sets
each; every set, run by the project's fmpy master in the native runner's
order, gives `tank-impedance simulate`'s summary bit for bit and meets the
issue's criteria; and libcosim runs them with a set applied as initial
values (docs/panda.md has what fmpy's own SSP loop and libcosim cannot)."""

import json
import os
import subprocess

import numpy as np
import pytest
from fmpy.ssp.ssd import read_ssd, read_ssv

from conftest import NATIVE
from tank_impedance_study.master import dist_dir, run
from tank_impedance_study.ssp import Package, libcosim_run

T_MIN = 0.1
# package, the native preset, a run long enough to hold its events (the 5 N m
# step at 2 s; the table from 3.25 s and the new goal at 7 s)
PACKAGES = {
    "joints": ("PandaJointExperiment.ssp", "panda-joints", 3.0),
    "cartesian": ("PandaCartesianExperiment.ssp", "panda-cartesian", 8.0),
}
SETS = ["inputs", "frozen", "inputs-payload1", "frozen-payload1"]


@pytest.fixture(scope="module")
def packages():
    return {k: Package(os.path.join(dist_dir(), f)) for k, (f, _, _) in PACKAGES.items()}


def native(preset: str, parameter_set: str, t_end: float, tmp_path) -> dict:
    model, _, payload = parameter_set.partition("-payload")
    out = tmp_path / f"{preset}-{parameter_set}.json"
    subprocess.run(
        [NATIVE, "simulate", "--controller", "exponential", "--scenario", preset,
         "--robot-model", "inputs" if model == "inputs" else "parameters", "--payload", payload or "0",
         "--model-error-gain", "0.5", "--t-end", str(t_end), "--json", str(out)],
        check=True,
        capture_output=True,
    )
    return json.loads(out.read_text())


def test_the_packages_validate_and_hold_four_parameter_sets(packages):
    for key, (file, _, _) in PACKAGES.items():
        package = packages[key]
        ssd = read_ssd(package.path)  # schema-checked
        assert [e.name for e in ssd.system.elements] == ["scenario", "controller", "plant"]
        assert package.sets == sorted(SETS)
        assert package.stop == 10.0 and package.step == 1e-3
        for name in SETS:
            read_ssv(os.path.join(package.dir, "resources", f"{name}.ssv"))  # schema-checked
            p = package.parameters(name)
            assert p["controller"]["robot_model_code"] == (2 if name.startswith("inputs") else 1)
            assert p["controller"]["model_error_gain"] == 0.5
            assert p["plant"]["payload"] == (1.0 if name.endswith("payload1") else 0.0)


@pytest.mark.parametrize("key", PACKAGES)
@pytest.mark.parametrize("parameter_set", SETS)
def test_every_set_in_fmpy_is_the_native_run_bit_for_bit(packages, key, parameter_set, tmp_path):
    file, preset, t_end = PACKAGES[key]
    package = packages[key]
    suffix = "" if parameter_set.startswith("inputs") else "-frozen"
    ours = run(package.experiment(parameter_set, t_end=t_end), package.fmus(), "exponential", preset + suffix, tag=parameter_set)
    theirs = native(preset, parameter_set, t_end, tmp_path)
    assert ours == theirs
    # the criteria (the native runner's tests check T after 10 ms)
    assert not ours["diverged"]
    assert ours["tank_energy_min"] >= 0.0
    if parameter_set == "inputs":
        assert ours["tank_energy_min"] >= 0.65 * T_MIN
        assert ours["passivity_margin_min"] >= -1e-9


RECORD = [("controller", "T"), ("controller", "passivity_margin"), ("plant", "energy_residual")]


def test_libcosim_runs_the_task_space_package_passively(packages):
    package = packages["cartesian"]
    rows = libcosim_run(package, package.parameters("inputs"), RECORD, 8.0, 1e-3)
    assert len(rows) == 8000, "every step"
    tank, margin, books = rows.T
    assert tank[10:].min() >= 0.65 * T_MIN
    assert margin.min() >= -1e-9
    assert np.abs(books).max() < 1e-6


def test_libcosim_runs_the_joint_space_package_without_the_observer(packages):
    """libcosim's Jacobi loop (every FMU steps, then values move) holds each
    torque a step late; with model_error_gain 0.5 the joint experiment then
    diverges after the 5 N m step (docs/panda.md). Without the observer it
    stays passive."""
    package = packages["joints"]
    values = package.parameters("inputs")
    values["controller"]["model_error_gain"] = 0.0
    rows = libcosim_run(package, values, RECORD, 3.0, 1e-3)
    assert len(rows) == 3000, "every step"
    tank, margin, books = rows.T
    assert tank[10:].min() >= 0.65 * T_MIN
    assert margin.min() >= -1e-9
    assert np.abs(books).max() < 1e-6
