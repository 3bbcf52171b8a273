import os
import subprocess
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.dirname(__file__))

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
NATIVE = os.path.join(ROOT, "target", "release", "tank-impedance")


@pytest.fixture(scope="session")
def native(tmp_path_factory):
    """Runs the native runner and returns its CSV as an array (empty fields: nan)."""
    out = tmp_path_factory.mktemp("native")

    def run(controller, preset, *extra):
        csv = out / f"{preset}-{controller}-{'-'.join(extra) or 'default'}.csv".replace("/", "_")
        subprocess.run(
            [NATIVE, "simulate", "--controller", controller, "--scenario", preset, "--csv", str(csv), *extra],
            check=True,
            capture_output=True,
        )
        return np.genfromtxt(csv, delimiter=",", skip_header=1)

    return run
