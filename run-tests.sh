#!/usr/bin/env bash
# Runs every test of the repository on a fresh machine. `.ci/run` calls exactly this.
# Installs what it needs: libclang (Debian) for fmi-sys's bindgen, valgrind, and a
# Python venv with fmpy, numpy, pytest, libcosimpy and fmu-manipulation-toolbox.
set -euo pipefail
cd "$(dirname "$0")"
source scripts/setup.sh

# the house rules: formatted, and clippy-clean with warnings as errors
cargo fmt --all --check
cargo clippy --workspace --all-targets --locked -- -D warnings
# the Rust tests, in the release profile that ./run-paper.sh builds too (one
# build of the dependencies for both); fmu-harness builds the FMUs it loads
cargo test --workspace --release --locked
# the FMUs and the native runner the Python tests and memcheck use
cargo run -p fmu-build --release --locked -- --out dist
# the FMUs under valgrind: lifecycles, co-simulations, states, threads, hostile calls
./scripts/memcheck.sh
.venv/bin/python -m pytest tests/python -q
