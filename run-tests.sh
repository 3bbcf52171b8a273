#!/usr/bin/env bash
# Runs every test of the repository on a fresh machine. `.ci/run` calls exactly this.
#
#   ./run-tests.sh           everything (what CI runs; CHANGELOG.md has the cold times)
#   ./run-tests.sh --quick   the fast loop: fmt, clippy, the core's, the FMI layer's and the
#                            FMUs' Rust tests, the linux64 FMUs and pytest (no cross builds,
#                            no Wine, qemu, valgrind or fuzzing). docs/testing.md has the parts.
# Installs what it needs (scripts/setup.sh): libclang (Debian) for fmi-sys's
# bindgen, valgrind, the cross toolchains (Debian's rustc-web with
# rust-web-src, MinGW and aarch64 gcc, llvm-lipo), Wine and qemu-user to run
# the foreign binaries, and a Python venv with fmpy, numpy, scipy, pytest,
# libcosimpy, fmu-manipulation-toolbox and cargo-zigbuild (with zig).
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
# prints its elapsed seconds; the table of every step and the total are
# printed at the end, and on a failure, with the step that failed.
step_names=() step_secs=() step_now="" run_start=$SECONDS
step() {
    local name="$1" t0=$SECONDS
    shift
    step_now="$name"
    "$@"
    step_names+=("$name") step_secs+=($((SECONDS - t0))) step_now=""
    echo "run-tests: [$name] $((SECONDS - t0)) s"
}
step_table() {
    local rc=$? i
    echo "run-tests: seconds per step"
    for i in "${!step_names[@]}"; do printf '  %6d  %s\n' "${step_secs[$i]}" "${step_names[$i]}"; done
    [ -n "$step_now" ] && printf '  %6s  %s (FAILED, rc %d)\n' "-" "$step_now" "$rc"
    printf '  %6d  total\n' $((SECONDS - run_start))
}
trap step_table EXIT

step setup source scripts/setup.sh

# the house rules: formatted, and clippy-clean with warnings as errors
step fmt cargo fmt --all --check
step clippy cargo clippy --workspace --all-targets --locked -- -D warnings
if [ "$quick" = 1 ]; then
    step fmus-linux64 cargo run -p fmu-build --release --locked -- --out dist --platforms linux64
    step rust-tests cargo test --release --locked -p tank-impedance-core -p tank-impedance-fmus -p fmi-layer
    # (not the cross-check tree, which holds win64 too, nor fmi-sim, which takes 5 min to build)
    step pytest .venv/bin/python -m pytest tests/python -q -k "not fmi_sim" --ignore=tests/python/test_cross_check.py
    exit 0
fi
# the control core without std, for a microcontroller (no_std proof): Debian's
# rustc builds core for thumbv7em-none-eabihf from rust-web-src
RUSTC=/usr/bin/rustc RUSTC_BOOTSTRAP=1 step no-std /usr/bin/cargo build --locked -p tank-impedance-core \
    --no-default-features --target thumbv7em-none-eabihf -Zbuild-std=core --release \
    --target-dir target/no-std
# and the crate packages as crates.io would take it
step package cargo package --locked --no-verify --allow-dirty -p tank-impedance-core
# the FMUs for every platform (a cross-build of std and the library per
# target: the longest step on a fresh machine), the native runner, and the
# FMI Cross-Check tree the Python tests validate
step fmus-all-platforms cargo run -p fmu-build --release --locked -- --out dist --cross-check dist/cross-check
# the Rust tests, in the release profile that ./run-paper.sh builds too (one
# build of the dependencies for both). fmu-harness loads the FMUs just built
# into dist/ (alone, each of its test binaries builds them again: about 40 s
# apiece)
FMU_HARNESS_DIST="$PWD/dist" step rust-tests cargo test --workspace --release --locked
# every platform's binaries: exports, Mach-O architectures and minimum macOS,
# and the C importer's closed loop under Wine and qemu, bit for bit against linux64
FMU_HARNESS_DIST="$PWD/dist" step platforms cargo test -p fmu-harness --release --locked --test platforms -- --ignored
# the FMUs under valgrind: lifecycles, co-simulations, states, threads, hostile calls
step memcheck ./scripts/memcheck.sh
# both ABIs fuzzed in-process under AddressSanitizer for a fixed 60 s (a smoke
# run: a crash, a sanitizer report or a caught panic fails it)
step fuzz ./scripts/fuzz.sh 60
# a second FMI 3.0 importer for the Python tests (tests/python/test_fmi_sim.py):
# rust-fmi's fmi-sim, built once (about 5 min on 2 cores) into target/fmi-sim
if [ ! -x target/fmi-sim/bin/fmi-sim ]; then
    step fmi-sim-build cargo install fmi-sim --version 0.7.0 --root target/fmi-sim
fi
export FMI_SIM="$PWD/target/fmi-sim/bin/fmi-sim"
.venv/bin/python -m pytest tests/python -q
# what a user runs first: ./run-paper.sh, in its short mode (2 s of each run,
# the plots included), its outputs checked
paper_smoke() {
    ./run-paper.sh --smoke | tee target/paper-smoke.txt
    .venv/bin/python scripts/check_paper_smoke.py dist/smoke target/paper-smoke.txt
}
step paper-smoke paper_smoke
