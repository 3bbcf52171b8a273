#!/bin/bash
# Whole-process times of several commands, run in turn (A B C A B C ...) on
# one processor, ROUNDS times each: the minimum and the median cpu time per
# iteration. For a machine whose speed comes and goes in bursts (criterion's
# medians then differ by half between two runs of one bench): the minimum is
# the run the bursts spared, and the turns keep the commands' conditions alike.
# docs/performance.md quotes it for the controller step, e.g.
#
#     benchmarks/interleaved.sh 15 10000000 -- \
#         'old/bench_state 10000000 1 model exponential' \
#         'target/release/examples/bench_state 10000000 1 model exponential in-place'
#
# ITERATIONS divides each run's cpu time (user + system; a 10 ms clock, so
# give runs of a second); each command is one word-split string.
set -euo pipefail
[ $# -ge 4 ] && [ "$3" = "--" ] || {
    echo "usage: $0 ROUNDS ITERATIONS -- 'COMMAND ...' 'COMMAND ...' ..." >&2
    exit 2
}
rounds=$1 iterations=$2
shift 3
times=$(mktemp)
trap 'rm -f "$times"' EXIT
for _ in $(seq "$rounds"); do
    for i in $(seq $#); do
        cmd=${!i}
        # shellcheck disable=SC2086 # the command is meant to be split
        cpu=$({ /usr/bin/time -f "%U %S" taskset -c 1 $cmd >/dev/null; } 2>&1 | tail -1)
        echo "$i $cpu" >>"$times"
    done
done
python3 - "$times" "$iterations" "$@" <<'PY'
import statistics, sys
path, n, commands = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
runs = {}
for line in open(path):
    i, user, system = line.split()
    runs.setdefault(int(i), []).append(float(user) + float(system))
print("| command | min per iteration | median | runs |")
print("|---|---|---|---|")
for i, cmd in enumerate(commands, 1):
    t = runs[i]
    print(f"| `{cmd}` | {min(t) / n * 1e9:.1f} ns | {statistics.median(t) / n * 1e9:.1f} ns | {len(t)} |")
PY
