#!/usr/bin/env bash
# rust-fmi's fmi-sim 0.7.0, the second FMI 3.0 importer of the Python tests
# (tests/python/test_fmi_sim.py), built once per machine like the packages
# scripts/setup.sh installs: into $TANK_IMPEDANCE_TOOLS (default
# ~/.cache/tank-impedance)/fmi-sim-0.7.0, never into a clone's target/, so a
# fresh clone does not spend 5 minutes of 2 cores building it again.
#   scripts/fmi-sim.sh                  builds it if this machine lacks it; prints its path
#   scripts/fmi-sim.sh --path-if-built  prints its path, or fails if it is not built
set -euo pipefail
version=0.7.0
root="${TANK_IMPEDANCE_TOOLS:-${XDG_CACHE_HOME:-$HOME/.cache}/tank-impedance}/fmi-sim-$version"
binary="$root/bin/fmi-sim"
if [ -x "$binary" ]; then
    echo "$binary"
    exit 0
fi
if [ "${1:-}" = --path-if-built ]; then
    exit 1
fi
echo "fmi-sim: building fmi-sim $version into $root (once per machine)" >&2
# into a scratch root first: an interrupted build leaves no half-installed tool
scratch="$root.partial-$$"
rm -rf "$scratch"
cargo install fmi-sim --version "$version" --locked --root "$scratch" >&2
mkdir -p "$(dirname "$root")"
rm -rf "$root"
mv "$scratch" "$root"
echo "$binary"
