"""A second FMI 3.0 importer: rust-fmi's fmi-sim (0.7.0, installed by
run-tests.sh into target/fmi-sim; $FMI_SIM names the binary). It runs each
FMI 3.0 FMU on its own for 1 s at 1 ms and must give fmpy's FMU3 results bit
for bit."""

import os
import subprocess

import numpy as np
import pytest
from fmpy import simulate_fmu

from tank_impedance_study.master import fmu_path

FMI_SIM = os.environ.get("FMI_SIM")
pytestmark = pytest.mark.skipif(
    not FMI_SIM, reason="FMI_SIM is not set (run-tests.sh installs fmi-sim and sets it)"
)


def fmi_sim(ident, tmp_path):
    out = tmp_path / f"{ident}.csv"
    run = subprocess.run(
        [FMI_SIM, "--model", fmu_path(ident, 3), "-o", str(out), "co-simulation", "-f", "1", "--output-interval", "0.001"],
        capture_output=True,
        text=True,
        env={**os.environ, "RUST_BACKTRACE": "0", "RUST_LOG": "error"},
    )
    return run, out


@pytest.mark.parametrize("ident", ["ImpedanceScenario", "TankImpedanceController", "ImpedancePlant"])
def test_fmi_sim_gives_fmpys_results_bit_for_bit(ident, tmp_path):
    run, out = fmi_sim(ident, tmp_path)
    assert run.returncode == 0, run.stderr
    theirs = np.genfromtxt(out, delimiter=",", names=True)
    ours = simulate_fmu(fmu_path(ident, 3), stop_time=1.0, output_interval=1e-3)
    assert len(theirs) == len(ours) == 1001
    for name in theirs.dtype.names:
        assert np.array_equal(theirs[name], ours[name]), name


@pytest.mark.parametrize("ident", ["ImpedanceScenario3", "TankImpedanceController3", "ImpedancePlant3", "NullModel"])
def test_fmi_sim_reads_arrays_with_nvalues_1_and_the_fmu_refuses(ident, tmp_path):
    """fmi-sim 0.7.0 records an array output with nValues = 1; FMI 3.0 asks
    for the number of values the references hold, and the FMU says so. When a
    newer fmi-sim reads arrays, this fails: then compare them as above."""
    run, _ = fmi_sim(ident, tmp_path)
    assert run.returncode != 0
    assert "nValues = 1, but the 1 value references hold" in run.stderr, run.stderr
