#!/usr/bin/env bash
# scripts/memcheck.sh [BINARY...]
# Runs fmu-harness's test binaries under valgrind's memcheck against the FMUs
# in dist/ (built just before by run-tests.sh): lifecycles, a diverging
# co-simulation, the paper update through the C ABI, state round trips,
# threads, 20 000 hostile calls, and 1 500 FMI 3.0 hostile calls per FMU. Fails on any invalid access, use of
# uninitialised memory, or definitely lost block (glibc's own dlopen
# bookkeeping is suppressed in scripts/valgrind.supp).
set -euo pipefail
cd "$(dirname "$0")/.."
export FMU_HARNESS_DIST="$PWD/dist" LIFECYCLES=300 WARM_UP=10 HOSTILE_CALLS=20000 FMI3_HOSTILE_CALLS=1500
# the binaries of the workspace's test build, named as arguments or found
# (run-tests.sh has built them and names them: no build with fmu-harness's own
# features, and no cargo lock taken while other steps build)
if [ $# -gt 0 ]; then bins="$*"; else bins=$(scripts/test-binaries.sh fmu-harness); fi
[ -n "$bins" ] || { echo "memcheck: no test binaries found" >&2; exit 1; }
for b in $bins; do
    echo "memcheck: $(basename "$b")"
    valgrind -q --error-exitcode=99 --suppressions=scripts/valgrind.supp \
        --leak-check=full --errors-for-leak-kinds=definite --show-leak-kinds=definite \
        "$b" -q
done
echo "memcheck: no invalid access, no definite leak"
