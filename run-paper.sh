#!/usr/bin/env bash
# Builds the runner and reproduces the paper's scenarios (tables on stdout,
# CSV and JSON per run in dist/paper/).
set -euo pipefail
cd "$(dirname "$0")"
cargo build --release --locked
./target/release/tank-impedance paper --out dist/paper
