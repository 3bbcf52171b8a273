"""The Panda's SSP packages in fmpy: every parameter set of
dist/PandaJointExperiment.ssp and dist/PandaCartesianExperiment.ssp run by
the project's fmpy master (the native runner's order: the controller's
inputs from the scenario and the arm, then the arm's from the controller,
then every FMU steps), its JSON summary written beside the native runner's
and compared with it: they are equal bit for bit, or this script says
where not and exits 1.

    python examples/panda_ssp.py --dist dist --out dist/panda-ssp
"""

import argparse
import json
import sys
from pathlib import Path

from tank_impedance_study.master import run
from tank_impedance_study.ssp import Package

# package, its native runs' directory and scenario name
PACKAGES = [
    ("PandaJointExperiment.ssp", "panda", "panda-joints"),
    ("PandaCartesianExperiment.ssp", "panda-cartesian", "panda-cartesian"),
]


def native_name(parameter_set: str) -> tuple[str, str]:
    """`inputs-payload1` -> the native file's `inputs-payload1`, the model's suffix."""
    model, _, payload = parameter_set.partition("-payload")
    return f"exponential-{model}-payload{payload or 0}", "" if model == "inputs" else "-frozen"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dist", default="dist", help="where the packages and the native runs (panda/, panda-cartesian/) are")
    ap.add_argument("--out", default="dist/panda-ssp")
    args = ap.parse_args()
    dist, out = Path(args.dist), Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    differ = []
    print("| package | parameter set | rms error | T min (J) | margin min (J) | model_error_energy (J) | = native |")
    print("|---|---|---|---|---|---|---|")
    for file, native_dir, scenario in PACKAGES:
        package = Package(str(dist / file))
        fmus = package.fmus()
        for name in package.sets:
            base, suffix = native_name(name)
            native = json.loads((dist / native_dir / f"{base}.json").read_text())
            summary = run(package.experiment(name, t_end=native["t_end"]), fmus, "exponential", scenario + suffix, tag=name)
            (out / f"{Path(file).stem}-{name}.json").write_text(json.dumps(summary, indent=2) + "\n")
            same = summary == native
            if not same:
                keys = [k for k in native if summary.get(k) != native[k]]
                differ.append(f"{file} {name}: " + ", ".join(f"{k} {summary.get(k)!r} vs native {native[k]!r}" for k in keys))
            print(
                f"| {Path(file).stem} | {name} | {summary['rms_error']:.6f} | {summary['tank_energy_min']:.4f} "
                f"| {summary['passivity_margin_min']:.2e} | {summary['model_error_energy']:.3e} | {'bit for bit' if same else 'NO'} |"
            )
    for d in differ:
        print(f"panda_ssp: {d}", file=sys.stderr)
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
