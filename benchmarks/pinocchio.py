"""Our arm's rigid-body algorithms beside Pinocchio's, on the same machine,
the same URDF (arm/urdf/panda.urdf, fingers fixed) and the same state, in
one invocation. Not part of CI; docs/performance.md records its output.

    .venv/bin/python benchmarks/pinocchio.py [--repeat 3] [--rounds 31] [--batch 2000] [--callgrind]

It builds benchmarks/pinocchio/timing.cpp with g++ -O3 against the `pin`
wheel's headers (the algorithms instantiated in that program, so compiled
at -O3 like ours; only the URDF parser is the wheel's library), Debian's
libeigen3-dev and liburdfdom-headers-dev, and our examples/arm_timing.rs
with cargo --release. Both time each algorithm from `q` (the joint
transforms or placements inside the timed call) as the median of `rounds`
batches of `batch` calls. The two programs run alternately `repeat` times
and each figure is the median of its runs. Both print the 1 ms step's end
and M[0, 0], which must agree: the same arm was timed. With --callgrind it
also counts instructions per call under valgrind (a run of K calls less a
run of none), which the machine's noise does not move.
"""

import argparse
import pathlib
import statistics
import subprocess
import sys
import sysconfig

ROOT = pathlib.Path(__file__).resolve().parent.parent
SOURCE = ROOT / "benchmarks" / "pinocchio" / "timing.cpp"
BINARY = ROOT / "target" / "pinocchio-timing" / "timing"
URDF = ROOT / "arm" / "urdf" / "panda.urdf"
OURS = ROOT / "target" / "release" / "examples" / "arm_timing"

# what pinocchio's CMake targets define for their users
# (cmeel.prefix/lib/cmake/pinocchio/pinocchioTargets.cmake), without
# PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION: the algorithms are compiled here
DEFINES = [
    "BOOST_MPL_LIMIT_LIST_SIZE=30",
    "BOOST_MPL_LIMIT_VECTOR_SIZE=30",
    "BOOST_MPL_CFG_NO_PREPROCESSED_HEADERS",
    "BOOST_FUSION_INVOKE_MAX_ARITY=12",
    "PINOCCHIO_WITH_URDFDOM",
    "PINOCCHIO_URDFDOM_HEADERS_MAJOR_VERSION=3",
    "PINOCCHIO_URDFDOM_HEADERS_MINOR_VERSION=0",
    "PINOCCHIO_URDFDOM_HEADERS_PATCH_VERSION=0",
]

ROWS = [
    ("kinematics", "forward kinematics (every body's placement)"),
    ("aba", "ABA, from q"),
    ("crba", "CRBA, from q"),
    ("rnea", "RNEA, from q"),
    ("coriolis", "Coriolis matrix, from q"),
    ("gravity", "gravity torque, from q"),
    ("step_1ms", "1 ms step: 10 RK4 sub-steps (40 ABA)"),
    ("step_1ms_default", "1 ms step: our default, 2 RK4 sub-steps (8 ABA)"),
]


def prefix():
    path = pathlib.Path(sysconfig.get_paths()["purelib"]) / "cmeel.prefix"
    if not (path / "include" / "pinocchio").is_dir():
        sys.exit(f"no Pinocchio headers under {path}: pip install pin")
    if not pathlib.Path("/usr/include/eigen3").is_dir():
        sys.exit("no /usr/include/eigen3: apt-get install libeigen3-dev liburdfdom-headers-dev")
    return path


def build():
    p = prefix()
    if not BINARY.exists() or BINARY.stat().st_mtime < SOURCE.stat().st_mtime:
        BINARY.parent.mkdir(parents=True, exist_ok=True)
        print("building the Pinocchio program (about 90 s)...", file=sys.stderr)
        subprocess.run(
            ["g++", "-O3", "-DNDEBUG", "-std=c++17"]
            + [f"-D{d}" for d in DEFINES]
            + [f"-I{p / 'include'}", "-I/usr/include/eigen3", str(SOURCE), "-o", str(BINARY)]
            + [f"-L{p / 'lib'}", f"-Wl,-rpath,{p / 'lib'}"]
            + ["-lpinocchio_parsers", "-lpinocchio_default", "-lurdfdom_model"]
            + ["-lboost_filesystem", "-lboost_serialization"],
            check=True,
        )
    subprocess.run(
        ["cargo", "build", "--release", "--locked", "--example", "arm_timing"],
        cwd=ROOT,
        check=True,
    )


def run(cmd):
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return {k: float(v) for k, v in (line.split() for line in out.splitlines())}


def instructions(cmd, calls):
    """Instructions per call of `cmd --only NAME CALLS` under callgrind."""

    def collected(k):
        out = subprocess.run(
            ["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null"] + cmd(k),
            check=True,
            capture_output=True,
            text=True,
        ).stderr
        (line,) = [l for l in out.splitlines() if "Collected" in l]
        return int(line.split()[-1])

    return (collected(calls) - collected(0)) / calls


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--rounds", type=int, default=31)
    ap.add_argument("--batch", type=int, default=2000)
    ap.add_argument("--callgrind", action="store_true", help="count instructions per call too")
    a = ap.parse_args()
    build()
    pin_runs, our_runs = [], []
    for _ in range(a.repeat):
        pin_runs.append(run([str(BINARY), str(URDF), str(a.rounds), str(a.batch)]))
        our_runs.append(run([str(OURS), "--rounds", str(a.rounds), "--batch", str(a.batch)]))
    for key in ("check_q1", "check_M00"):
        ours, theirs = our_runs[0][key], pin_runs[0][key]
        if abs(ours - theirs) > 1e-12 * max(1.0, abs(theirs)):
            sys.exit(f"not the same arm: {key} ours {ours!r}, Pinocchio's {theirs!r}")
    print(f"medians of {a.repeat} runs, each the median of {a.rounds} batches of {a.batch} calls")
    print()
    counts = {}
    if a.callgrind:
        for key, _ in ROWS:
            calls = 200 if key.startswith("step") else 5000
            ours = instructions(lambda k: [str(OURS), "--only", key, "--calls", str(k)], calls)
            theirs = None
            if key in pin_runs[0]:
                theirs = instructions(lambda k: [str(BINARY), str(URDF), "--only", key, str(k)], calls)
            counts[key] = (ours, theirs)
    print("| algorithm | ours | Pinocchio | ours / Pinocchio |" + (" ours: instr. | Pinocchio: instr. |" if counts else ""))
    print("|---|---|---|---|" + ("---|---|" if counts else ""))
    for key, what in ROWS:
        ours = statistics.median(r[key] for r in our_runs)
        unit, scale = ("µs", 1e-3) if ours >= 5_000 else ("ns", 1.0)
        extra = ""
        if counts:
            i_ours, i_theirs = counts[key]
            extra = f" {i_ours:,.0f} | " + ("-" if i_theirs is None else f"{i_theirs:,.0f}") + " |"
        if key not in pin_runs[0]:
            print(f"| {what} | {ours * scale:.1f} {unit} | - | - |{extra}")
            continue
        theirs = statistics.median(r[key] for r in pin_runs)
        print(
            f"| {what} | {ours * scale:.1f} {unit} | {theirs * scale:.1f} {unit} "
            f"| {ours / theirs:.2f} |{extra}"
        )


if __name__ == "__main__":
    main()
