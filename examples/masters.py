"""Every SSP package, every set, in fmpy's `simulate_ssp` and libcosim: one
row per run (tank_impedance_study.masters).

    .venv/bin/python examples/masters.py [--t-end S] [--packages Paper,PandaJoint,PandaCartesian] [--masters fmpy,libcosim]
"""

import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "python"))
from tank_impedance_study.masters import main  # noqa: E402

main()
