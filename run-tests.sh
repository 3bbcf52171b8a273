#!/usr/bin/env bash
# Runs every test of the repository on a fresh machine. `.ci/run` calls exactly this.
set -euo pipefail
cd "$(dirname "$0")"
cargo test --workspace --locked
