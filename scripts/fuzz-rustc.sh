#!/bin/sh
# RUSTC_WRAPPER of scripts/fuzz.sh: libFuzzer's coverage instrumentation for
# the project's own crates only (the library, the FMI layer, the fuzz
# target), so that the coverage libFuzzer reports is theirs, not nalgebra's
# or serde's. AddressSanitizer (in RUSTFLAGS) instruments every crate.
rustc="$1"
shift
case " $* " in
*" --crate-name tank_impedance_core "* | *" --crate-name tank_impedance_fmus "* | *" --crate-name fmi_layer "* | *" --crate-name abi_in_process "*)
    exec "$rustc" "$@" -Cpasses=sancov-module -Cllvm-args=-sanitizer-coverage-level=4 \
        -Cllvm-args=-sanitizer-coverage-inline-8bit-counters -Cllvm-args=-sanitizer-coverage-pc-table \
        -Cllvm-args=-sanitizer-coverage-trace-compares
    ;;
esac
exec "$rustc" "$@"
