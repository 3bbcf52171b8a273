#!/usr/bin/env bash
# Runs every test of the repository on a fresh machine. `.ci/run` calls exactly this.
#
#   ./run-tests.sh           everything (what CI runs; docs/testing.md has each step's cold time)
#   ./run-tests.sh --quick   the fast loop: fmt, clippy, every crate's Rust tests but the
#                            two that cross-build (reproducibility, aarch64), the linux64
#                            FMUs and pytest (no cross builds, no Wine, qemu, valgrind or
#                            fuzzing). docs/testing.md has the parts.
# Installs what it needs (scripts/setup.sh): libclang (Debian) for fmi-sys's
# bindgen, valgrind, the cross toolchains (Debian's rustc-web with
# rust-web-src, MinGW and aarch64 gcc, llvm-lipo), Wine and qemu-user to run
# the foreign binaries, and a Python venv with fmpy, numpy, scipy, pytest,
# pytest-xdist, libcosimpy, fmu-manipulation-toolbox and cargo-zigbuild (with
# zig); and rust-fmi's fmi-sim, built once per machine (scripts/fmi-sim.sh).
#
# Every step prints its elapsed seconds as it ends, and the run ends with a
# table of them and the total. Steps marked "beside" in that table ran in the
# background next to the ones that follow (their output is printed when they
# end; target/run-tests/<step>.log keeps it).
set -euo pipefail
cd "$(dirname "$0")"
quick=0
case "${1:-}" in
    "") ;;
    --quick) quick=1 ;;
    *)
        echo "run-tests.sh: unknown option $1 (--quick)" >&2
        exit 2
        ;;
esac
if [ "$quick" = 1 ]; then export SETUP_CROSS=0; fi

# step NAME COMMAND...: runs COMMAND (in this shell, so `source` works) and
# prints its elapsed seconds. beside NAME COMMAND... starts COMMAND in the
# background (its own shell, output to target/run-tests/NAME.log);
# finish NAME waits for it, prints its output and fails if it failed.
logs=target/run-tests
mkdir -p "$logs"
step_names=() step_secs=() step_now="" run_start=$SECONDS
declare -A beside_pid=()
step() {
    local name="$1" t0=$SECONDS
    shift
    step_now="$name"
    "$@"
    step_names+=("$name") step_secs+=($((SECONDS - t0))) step_now=""
    echo "run-tests: [$name] $((SECONDS - t0)) s"
}
beside() {
    local name="$1"
    shift
    rm -f "$logs/$name.secs"
    (
        set +e
        t0=$SECONDS
        (set -e; "$@")
        rc=$?
        echo $((SECONDS - t0)) >"$logs/$name.secs"
        exit $rc
    ) >"$logs/$name.log" 2>&1 &
    beside_pid[$name]=$!
    echo "run-tests: [$name] started beside the next steps (log: $logs/$name.log)"
}
finish() {
    local name="$1" rc=0
    step_now="$name (beside)"
    wait "${beside_pid[$name]}" || rc=$?
    unset "beside_pid[$name]"
    cat "$logs/$name.log"
    if [ "$rc" != 0 ]; then
        echo "run-tests: [$name] failed (rc $rc); its output is above and in $logs/$name.log" >&2
        return "$rc"
    fi
    step_names+=("$name (beside)") step_secs+=("$(cat "$logs/$name.secs")") step_now=""
    echo "run-tests: [$name] $(cat "$logs/$name.secs") s (beside)"
}
# a step's process and everything it started (a failed run stops what ran beside it)
kill_tree() {
    local child
    for child in $(pgrep -P "$1" || true); do kill_tree "$child"; done
    kill "$1" 2>/dev/null || true
}
step_table() {
    local rc=$? i
    for i in "${beside_pid[@]}"; do kill_tree "$i"; done
    echo "run-tests: seconds per step"
    for i in "${!step_names[@]}"; do printf '  %6d  %s\n' "${step_secs[$i]}" "${step_names[$i]}"; done
    [ -n "$step_now" ] && printf '  %6s  %s (FAILED, rc %d)\n' "-" "$step_now" "$rc"
    printf '  %6d  total\n' $((SECONDS - run_start))
}
trap step_table EXIT

# the control core without std, for a microcontroller (no_std proof): Debian's
# rustc builds core for thumbv7em-none-eabihf from rust-web-src
no_std_build() {
    RUSTC=/usr/bin/rustc RUSTC_BOOTSTRAP=1 /usr/bin/cargo build --locked -p tank-impedance-core \
        --no-default-features --target thumbv7em-none-eabihf -Zbuild-std=core --release \
        --target-dir target/no-std
}
# what a user runs first: ./run-paper.sh, in its short mode (2 s of each run,
# the plots included), its outputs checked
paper_smoke() {
    ./run-paper.sh --smoke | tee target/paper-smoke.txt
    .venv/bin/python scripts/check_paper_smoke.py dist/smoke target/paper-smoke.txt
}
# fmu-harness's integration binary as `cargo test --workspace` built it: run
# directly, it holds no cargo lock while the reproducibility test builds
harness() {
    FMU_HARNESS_DIST="$PWD/dist" "$harness_bin" "$@"
}

step setup source scripts/setup.sh
if [ "$quick" = 0 ]; then beside no-std no_std_build; fi
# the house rules: formatted, and clippy-clean with warnings as errors. In the
# release profile: its build scripts and proc macros are the ones every
# build below uses, compiled once
step fmt cargo fmt --all --check
step clippy cargo clippy --release --workspace --all-targets --locked -- -D warnings
if [ "$quick" = 0 ]; then
    finish no-std
    # and the crate packages as crates.io would take it
    step package cargo package --locked --no-verify --allow-dirty -p tank-impedance-core
fi
# one compile of every dependency serves fmu-build, the command and the tests
step features scripts/check-features.sh
if [ "$quick" = 1 ]; then
    step fmus-linux64 cargo run -p fmu-build --release --locked -- --out dist --platforms linux64
else
    # the FMUs for every platform (a cross-build of std and the library per
    # target: the longest step on a fresh machine), the native runner, and the
    # FMI Cross-Check tree the Python tests validate
    step fmus-all-platforms cargo run -p fmu-build --release --locked -- --out dist --cross-check dist/cross-check
    # a second FMI 3.0 importer for the Python tests: rust-fmi's fmi-sim, built
    # once per machine (about 5 min on 2 cores, beside the steps below)
    beside fmi-sim scripts/fmi-sim.sh
fi
# the Rust tests of every crate, in the release profile that ./run-paper.sh
# builds too; fmu-harness loads the FMUs just built into dist/. fmu-build's
# reproducibility test, which links every platform's library again and
# packages four times, runs below, beside the single-threaded steps
step rust-tests-build cargo test --workspace --release --locked --no-run
# (--quick: nor fmu-build's aarch64 option test, which needs the cross toolchains)
cross_only=()
if [ "$quick" = 1 ]; then cross_only=(--skip options::aarch64_in_linux64); fi
step rust-tests env FMU_HARNESS_DIST="$PWD/dist" cargo test --workspace --release --locked -- \
    --skip reproducible:: "${cross_only[@]}"
if [ "$quick" = 1 ]; then
    # (not the cross-check tree, which holds win64 too; fmi-sim where this machine has it)
    FMI_SIM=$(scripts/fmi-sim.sh --path-if-built) && export FMI_SIM
    step pytest .venv/bin/python -m pytest tests/python -q -n 2 --ignore=tests/python/test_cross_check.py
    exit 0
fi
harness_bins=$(scripts/test-binaries.sh fmu-harness)
harness_bin=$(grep '/integration-' <<<"$harness_bins")
fmu_build_bin=$(scripts/test-binaries.sh fmu-build)
beside reproducible "$fmu_build_bin" reproducible::
# every platform's binaries: exports, Mach-O architectures and minimum macOS,
# and the C importer's closed loop under Wine and qemu, bit for bit against linux64
step platforms harness --ignored platforms::
# the FMUs under valgrind: lifecycles, co-simulations, states, threads,
# hostile calls (one core: beside the fuzzer's build)
# shellcheck disable=SC2086 # one binary a line
beside memcheck ./scripts/memcheck.sh $harness_bins
step fuzz-build ./scripts/fuzz.sh --build
finish memcheck
finish reproducible
finish fmi-sim
# both ABIs fuzzed in-process under AddressSanitizer for 60 s from a fixed
# seed, with the machine to itself (its limit of 10 s per input is a time): a
# smoke run, which a crash, a sanitizer report or a caught panic fails
step fuzz ./scripts/fuzz.sh 60
FMI_SIM=$(scripts/fmi-sim.sh --path-if-built)
export FMI_SIM
step pytest .venv/bin/python -m pytest tests/python -q -n 2
step paper-smoke paper_smoke
