#!/usr/bin/env bash
# Builds the FMUs and reproduces the paper's scenarios: in fmpy with the three
# FMUs (plots in dist/plots/), and with the native runner (tables on stdout,
# CSV and JSON per run in dist/paper/). The CSVs keep every 10th step (about
# 20 MB in all).
#
#   ./run-paper.sh                  the host's FMUs (linux64), the nine runs of 100 s
#   ./run-paper.sh --full           every one of the 100 001 rows per CSV (180 MB)
#   ./run-paper.sh --all-platforms  the FMUs for every platform (cross toolchains, Wine and
#                                   qemu are installed; much longer on a fresh machine)
#   ./run-paper.sh --smoke          2 s of each run, into dist/smoke/ (what ./run-tests.sh checks)
set -euo pipefail
cd "$(dirname "$0")"
every=10 t_end=100 out=dist platforms=linux64
for arg in "$@"; do
    case "$arg" in
        --full) every=1 ;;
        --smoke) t_end=2 out=dist/smoke every=1 ;;
        --all-platforms) platforms="" ;;
        *)
            echo "run-paper.sh: unknown option $arg (--full, --smoke, --all-platforms)" >&2
            exit 2
            ;;
    esac
done
if [ -n "$platforms" ]; then export SETUP_CROSS=0; fi
export SETUP_TESTS=0
source scripts/setup.sh

cargo run --release --locked -p fmu-build -- --out "$out" ${platforms:+--platforms "$platforms"}
./target/release/tank-impedance paper --out "$out/paper" --csv-every "$every" --t-end "$t_end"
FMU_DIR="$out" .venv/bin/python examples/paper_scenarios.py --out "$out/plots" --t-end "$t_end"
