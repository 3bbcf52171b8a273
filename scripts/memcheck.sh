#!/usr/bin/env bash
# Runs fmu-harness's test binaries under valgrind's memcheck against the FMUs
# in dist/ (built just before by run-tests.sh): lifecycles, a diverging
# co-simulation, the paper update through the C ABI, state round trips,
# threads, 20 000 hostile calls, and 1 500 FMI 3.0 hostile calls per FMU. Fails on any invalid access, use of
# uninitialised memory, or definitely lost block (glibc's own dlopen
# bookkeeping is suppressed in scripts/valgrind.supp).
set -euo pipefail
cd "$(dirname "$0")/.."
export FMU_HARNESS_DIST="$PWD/dist" LIFECYCLES=300 WARM_UP=10 HOSTILE_CALLS=20000 FMI3_HOSTILE_CALLS=1500
bins=$(cargo test -p fmu-harness --release --locked --tests --no-run 2>&1 | grep -o '(.*/deps/[a-z0-9_]*-[0-9a-f]*)' | tr -d '()' | grep -v '/fmu_harness-' | sort -u)
[ -n "$bins" ] || { echo "memcheck: no test binaries found" >&2; exit 1; }
for b in $bins; do
    echo "memcheck: $(basename "$b")"
    valgrind -q --error-exitcode=99 --suppressions=scripts/valgrind.supp \
        --leak-check=full --errors-for-leak-kinds=definite --show-leak-kinds=definite \
        "$b" -q
done
echo "memcheck: no invalid access, no definite leak"
