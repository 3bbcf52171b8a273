# Sourced by run-tests.sh and run-paper.sh: installs what a fresh machine lacks.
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
    echo "setup: installing libclang-dev (fmi-sys generates the FMI bindings with bindgen)"
    if [ "$(id -u)" -eq 0 ]; then SUDO=""; else SUDO="sudo"; fi
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq libclang-dev >/dev/null
fi
if ! command -v valgrind >/dev/null 2>&1; then
    echo "setup: installing valgrind (run-tests.sh runs the FMUs under memcheck)"
    if [ "$(id -u)" -eq 0 ]; then SUDO=""; else SUDO="sudo"; fi
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq valgrind >/dev/null
fi
if [ ! -x .venv/bin/python ] || ! .venv/bin/python -c "import fmpy, numpy, pytest, matplotlib, libcosimpy, fmu_manipulation_toolbox" 2>/dev/null; then
    echo "setup: creating .venv with fmpy, numpy, pytest, matplotlib, libcosimpy, fmu-manipulation-toolbox"
    if ! python3 -m venv .venv; then
        # Debian's python3 has no ensurepip without python3-venv
        echo "setup: installing python3-venv"
        if [ "$(id -u)" -eq 0 ]; then SUDO=""; else SUDO="sudo"; fi
        $SUDO apt-get update -qq
        DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq python3-venv >/dev/null
        rm -rf .venv
        python3 -m venv .venv
    fi
    .venv/bin/pip install --disable-pip-version-check --progress-bar off -r tests/python/requirements.txt
fi
