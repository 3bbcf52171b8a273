#!/usr/bin/env bash
# Prints the paths of the integration-test binaries of the package in FOLDER as
# `cargo test --workspace --release` builds them (building nothing new when
# run-tests.sh has built them), one per line: for memcheck.sh and for
# running a binary beside other steps without taking cargo's lock.
#   scripts/test-binaries.sh FOLDER      (e.g. fmu-harness)
set -euo pipefail
cd "$(dirname "$0")/.."
manifest="$PWD/$1/Cargo.toml"
cargo test --workspace --release --locked --no-run --message-format=json 2>/dev/null |
    python3 -c '
import json, sys
for line in sys.stdin:
    m = json.loads(line)
    if (m.get("reason") == "compiler-artifact" and m.get("executable")
            and m["manifest_path"] == sys.argv[1] and m["target"]["kind"] == ["test"]):
        print(m["executable"])
' "$manifest"
