#!/bin/bash
# Bytes copied per communication step in the FMU path (docs/performance.md):
# examples/fmi_copies.rs through the C ABI, under an LD_PRELOAD shim that
# counts memcpy and memmove. A run of N cycles less a run of none, over N.
# Copies the compiler writes inline (small structs) are not counted.
#
#     benchmarks/copies.sh [cycles] [FMU ...]
set -euo pipefail
cd "$(dirname "$0")/.."
cycles=${1:-10000}
shift || true
fmus=("$@")
[ ${#fmus[@]} -gt 0 ] || fmus=(TankImpedanceController TankImpedanceController3 TankImpedanceController7 TankImpedancePose PandaJoints)
shim=target/count_memcpy.so
gcc -O2 -shared -fPIC benchmarks/copies/count_memcpy.c -o "$shim" -ldl
cargo build --release --locked --example fmi_copies -q
count() {
    LD_PRELOAD="$PWD/$shim" target/release/examples/fmi_copies "$1" "$2" 2>&1 >/dev/null |
        awk '/memcpy\+memmove/ { print $2, $4 }'
}
echo "| FMU | copies per step | bytes per step |"
echo "|---|---|---|"
for fmu in "${fmus[@]}"; do
    read -r c0 b0 < <(count "$fmu" 0)
    read -r c1 b1 < <(count "$fmu" "$cycles")
    awk -v f="$fmu" -v c0="$c0" -v b0="$b0" -v c1="$c1" -v b1="$b1" -v n="$cycles" \
        'BEGIN { printf "| %s | %.1f | %.0f |\n", f, (c1 - c0) / n, (b1 - b0) / n }'
done
