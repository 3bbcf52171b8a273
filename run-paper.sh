#!/usr/bin/env bash
# Builds the FMUs and reproduces the paper's scenarios: in fmpy with the three
# FMUs (plots in dist/plots/), and with the native runner (tables on stdout,
# CSV and JSON per run in dist/paper/).
set -euo pipefail
cd "$(dirname "$0")"
source scripts/setup.sh

cargo run -q -p fmu-build --release --locked -- --out dist
./target/release/tank-impedance paper --out dist/paper
.venv/bin/python examples/paper_scenarios.py --out dist/plots
