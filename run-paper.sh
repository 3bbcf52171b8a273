#!/usr/bin/env bash
# Builds the FMUs and reproduces the paper's scenarios: in fmpy with the three
# FMUs (plots in dist/plots/), and with the native runner (tables on stdout,
# CSV and JSON per run in dist/paper/). The CSVs keep every 10th step (about
# 20 MB in all); `./run-paper.sh --full` keeps all 100 001 rows (180 MB).
set -euo pipefail
cd "$(dirname "$0")"
every=10
if [ "${1:-}" = "--full" ]; then every=1; fi
source scripts/setup.sh

cargo run --release --locked -p fmu-build -- --out dist
./target/release/tank-impedance paper --out dist/paper --csv-every "$every"
.venv/bin/python examples/paper_scenarios.py --out dist/plots
