# Sourced by run-tests.sh and run-paper.sh: installs what a fresh machine lacks.
# SETUP_CROSS=0 skips the cross toolchains (Wine, qemu, MinGW, aarch64 gcc,
# Debian's Rust, lld, zig): what building only the host's FMUs does not use
# (./run-paper.sh without --all-platforms, ./run-tests.sh --quick).
# SETUP_TESTS=0 skips what only the tests use (valgrind).
SETUP_CROSS="${SETUP_CROSS:-1}"
SETUP_TESTS="${SETUP_TESTS:-1}"

# apt_install "PACKAGE..." WHY: installs Debian packages, with sudo unless root.
apt_install() {
    echo "setup: installing $1 ($2)"
    local sudo=""
    if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
    $sudo apt-get update -qq
    # shellcheck disable=SC2086 # a list of packages
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq $1 >/dev/null
}

# bindgen loads libclang.so or libclang-<version>.so; libclang-cpp.so (which
# some images carry without libclang) does not count.
have_libclang() {
    for f in /usr/lib/llvm-*/lib/libclang.so* /usr/lib/llvm-*/lib/libclang-[0-9]*.so* \
        /usr/lib/x86_64-linux-gnu/libclang.so* /usr/lib/x86_64-linux-gnu/libclang-[0-9]*.so*; do
        [ -e "$f" ] && return 0
    done
    return 1
}
if ! have_libclang; then
    apt_install libclang-dev "fmi-sys generates the FMI bindings with bindgen"
fi
if [ "$SETUP_TESTS" = 1 ] && ! command -v valgrind >/dev/null 2>&1; then
    apt_install valgrind "run-tests.sh runs the FMUs under memcheck"
fi
# fmu-build's cross toolchains (fmu-build/src/platforms.rs): Debian's Rust,
# which builds std for any target, the MinGW and aarch64 cross gcc, and what
# runs the foreign binaries in the tests (Wine, qemu-user)
for need in $([ "$SETUP_CROSS" = 1 ] && echo /usr/bin/rustc:rustc-web /usr/bin/cargo:cargo-web /usr/lib/rustlib/src/rust/library/std:rust-web-src \
    x86_64-w64-mingw32-gcc:gcc-mingw-w64-x86-64 aarch64-linux-gnu-gcc:gcc-aarch64-linux-gnu \
    /usr/aarch64-linux-gnu/include/stdio.h:libc6-dev-arm64-cross qemu-aarch64:qemu-user wine:wine64); do
    what="${need%%:*}" package="${need##*:}"
    if ! [ -e "$what" ] && ! command -v "$what" >/dev/null 2>&1; then
        missing_cross="${missing_cross:-} $package"
    fi
done
if [ "$SETUP_CROSS" = 1 ] && ! ls /usr/lib/llvm-*/bin/ld64.lld >/dev/null 2>&1; then
    missing_cross="${missing_cross:-} lld-16" # links the macOS libraries
fi
if [ "$SETUP_CROSS" = 1 ] && ! ls /usr/lib/llvm-*/bin/llvm-lipo >/dev/null 2>&1; then
    missing_cross="${missing_cross:-} llvm" # llvm-lipo makes the universal macOS library
fi
if [ -n "${missing_cross:-}" ]; then
    apt_install "$missing_cross" "fmu-build cross-builds the FMUs for win64, aarch64-linux and macOS"
fi
if [ ! -x .venv/bin/python ] || ! .venv/bin/python -c "import fmpy, numpy, pytest, xdist, matplotlib, libcosimpy, fmu_manipulation_toolbox, distributed, pyarrow, tqdm, tank_impedance_study" 2>/dev/null \
    || { [ "$SETUP_CROSS" = 1 ] && [ ! -x .venv/bin/cargo-zigbuild ]; } || [ ! -x .venv/bin/tank-impedance-study ]; then
    echo "setup: creating .venv with fmpy, numpy, pytest, pytest-xdist, matplotlib, libcosimpy, fmu-manipulation-toolbox, dask.distributed, pyarrow$([ "$SETUP_CROSS" = 1 ] && echo ", cargo-zigbuild") and tank-impedance-study"
    if ! python3 -m venv .venv; then
        apt_install python3-venv "Debian's python3 has no ensurepip without it"
        rm -rf .venv
        python3 -m venv .venv
    fi
    # shellcheck disable=SC2046 # zig and cargo-zigbuild only for the cross builds
    .venv/bin/pip install --disable-pip-version-check --progress-bar off -r tests/python/requirements.txt \
        $([ "$SETUP_CROSS" = 1 ] && echo -r scripts/build-requirements.txt)
    # the study command (python/), editable: it finds target/release and dist/ from here
    .venv/bin/pip install --disable-pip-version-check --progress-bar off -e python
fi
