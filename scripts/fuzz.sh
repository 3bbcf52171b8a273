#!/usr/bin/env bash
# Builds fuzz/abi_in_process (both FMI ABIs, the FMI layer and the models
# linked in-process) with AddressSanitizer and libFuzzer's coverage
# instrumentation of the project's own crates (scripts/fuzz-rustc.sh), and
# runs it for $1 seconds (default 60), from libFuzzer's seed $FUZZ_SEED
# (default 1: every run tries the same inputs in the same order, so a finding
# is a finding of the code, not of the day; a longer search sets another). Prints libFuzzer's final stats and how
# many of the instrumented edges of tank_impedance_core, tank_impedance_fmus, fmi_layer and the target
# the run covered. A crash, a sanitizer report or a fatal status fails it.
#
# Needs no cargo-fuzz and no nightly: rustup's stable rustc with
# RUSTC_BOOTSTRAP=1 for -Zsanitizer (its ASan runtime ships with rust-std).
set -euo pipefail
cd "$(dirname "$0")/.."
# `scripts/fuzz.sh --build` only builds (run-tests.sh builds beside other
# steps, and fuzzes with the machine to itself)
build_only=0
if [ "${1:-}" = --build ]; then build_only=1; fi
seconds="${1:-60}"
seed="${FUZZ_SEED:-1}"
target_dir="$PWD/target/fuzz"
export RUSTC_BOOTSTRAP=1
export RUSTC_WRAPPER="$PWD/scripts/fuzz-rustc.sh"
# --target keeps build scripts and proc macros uninstrumented
export RUSTFLAGS="--cfg fuzzing -Zsanitizer=address -Cdebug-assertions -Coverflow-checks -Cforce-frame-pointers"
triple=x86_64-unknown-linux-gnu
(cd fuzz && cargo build --release --target "$triple" --target-dir "$target_dir" --bin abi_in_process)
if [ "$build_only" = 1 ]; then exit 0; fi
binary="$target_dir/$triple/release/abi_in_process"
corpus="$target_dir/corpus/abi_in_process"
mkdir -p "$corpus"
log="$target_dir/abi_in_process.log"
if ! ASAN_OPTIONS="detect_leaks=1" "$binary" "$corpus" -seed="$seed" -max_total_time="$seconds" -timeout=10 \
    -print_final_stats=1 -max_len=4096 -len_control=0 >"$log" 2>&1; then
    tail -60 "$log"
    echo "fuzz: abi_in_process found something (log: $log; the input is in ./crash-* or ./timeout-*)"
    exit 1
fi
total=$(grep -o 'Loaded 1 modules *([0-9]* inline 8-bit counters)' "$log" | grep -o '[0-9]* inline' | grep -o '[0-9]*')
done_line=$(grep -E '^#[0-9]+\s+DONE' "$log" | tail -1)
covered=$(echo "$done_line" | grep -o 'cov: [0-9]*' | grep -o '[0-9]*')
echo "$done_line"
grep -E '^stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb)' "$log"
echo "fuzz: covered $covered of the $total instrumented edges of tank_impedance_core, tank_impedance_fmus, fmi_layer and the target ($((100 * covered / total)) %), no findings"
