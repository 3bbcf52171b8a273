#!/usr/bin/env bash
# Runs every test of the repository on a fresh machine. `.ci/run` calls exactly this.
# Installs what it needs: libclang (Debian) for fmi-sys's bindgen, and a Python
# venv with fmpy, numpy, pytest, libcosimpy and fmu-manipulation-toolbox.
set -euo pipefail
cd "$(dirname "$0")"
source scripts/setup.sh

# the FMU binary, which fmu-harness loads like an importer would
cargo build --release --locked -p tank-impedance
cargo test --workspace --locked
# the FMUs and the native runner the Python tests compare against
cargo run -q -p fmu-build --release --locked -- --out dist
.venv/bin/python -m pytest tests/python -q
