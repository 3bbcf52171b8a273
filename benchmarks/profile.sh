#!/bin/bash
# Where the controller step's time goes (docs/performance.md, "Where the N = 1
# step waits"): perf's cpu-clock sampling of examples/bench_state, built with
# line tables, pinned to one processor. cpu-clock is a software event, so it
# works on a virtual machine that exposes no hardware counters. It shows what
# instruction counts cannot: the loads that wait (a store not forwarded, a
# division's latency). A sample lands on the instruction after the one that
# waits.
#
#     benchmarks/profile.sh [STEPS] [bench_state's arguments: N inputs|model KIND returned|in-place]
#     benchmarks/profile.sh 40000000 1 model exponential in-place
set -euo pipefail
cd "$(dirname "$0")/.."
steps=${1:-40000000}
shift || true
args=("$@")
[ ${#args[@]} -gt 0 ] || args=(1 model exponential in-place)
command -v perf >/dev/null || { echo "perf is not installed (linux-perf)" >&2; exit 2; }
target=target/profile
CARGO_PROFILE_RELEASE_DEBUG=line-tables-only \
    cargo build --release --locked --example bench_state --target-dir "$target" -q
data=$(mktemp)
trap 'rm -f "$data"' EXIT
perf record -q -e cpu-clock -F 25000 -o "$data" \
    taskset -c 1 "$target/release/examples/bench_state" "$steps" "${args[@]}" >/dev/null
echo "## By function"
perf report -i "$data" --sort sym --stdio 2>/dev/null | grep -E '^ +[0-9.]+%' | head -8
echo
echo "## By source line (inlined code counted where it was written)"
perf report -i "$data" --sort srcline --stdio 2>/dev/null | grep -E '^ +[0-9.]+%' | head -25
