# Sourced by run-tests.sh and run-paper.sh: installs what a fresh machine lacks.

# apt_install PACKAGE WHY: installs a Debian package, with sudo unless root.
apt_install() {
    echo "setup: installing $1 ($2)"
    local sudo=""
    if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "$1" >/dev/null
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
if ! command -v valgrind >/dev/null 2>&1; then
    apt_install valgrind "run-tests.sh runs the FMUs under memcheck"
fi
if [ ! -x .venv/bin/python ] || ! .venv/bin/python -c "import fmpy, numpy, pytest, matplotlib, libcosimpy, fmu_manipulation_toolbox" 2>/dev/null; then
    echo "setup: creating .venv with fmpy, numpy, pytest, matplotlib, libcosimpy, fmu-manipulation-toolbox"
    if ! python3 -m venv .venv; then
        apt_install python3-venv "Debian's python3 has no ensurepip without it"
        rm -rf .venv
        python3 -m venv .venv
    fi
    .venv/bin/pip install --disable-pip-version-check --progress-bar off -r tests/python/requirements.txt
fi
