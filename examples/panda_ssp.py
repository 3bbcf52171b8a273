"""The Panda's SSP packages in fmpy: every parameter set of
dist/PandaJointExperiment.ssp and dist/PandaCartesianExperiment.ssp run by
the project's fmpy master (the native runner's order: the controller's
inputs from the scenario and the arm, then the arm's from the controller,
then every FMU steps), its JSON summary written beside the native runner's
and compared with it: they are equal bit for bit, or this script says
where not and exits 1. Then every set of dist/PandaPoseExperiment.ssp, run
the same way, against the native pose runs' CSVs (dist/panda-pose/, from
`tank-impedance pose`): the controller's tau, xi, T, valve and
passivity_margin at every sample, bit for bit (quadratic and exponential
both against the native tank run).

    python examples/panda_ssp.py --dist dist --out dist/panda-ssp
"""

import argparse
import json
import sys
from pathlib import Path

import numpy as np

from tank_impedance_study.master import POSE_RECORD, native_pose_rows, run, run_in_order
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
    differ += pose(dist, out)
    for d in differ:
        print(f"panda_ssp: {d}", file=sys.stderr)
    return 1 if differ else 0


def pose(dist: Path, out: Path) -> list[str]:
    """Every set of PandaPoseExperiment.ssp against the native pose runs."""
    package = Package(str(dist / "PandaPoseExperiment.ssp"))
    fmus = package.fmus()
    differ = []
    print("\n| package | parameter set | T min (J) | margin min (J) | = native |")
    print("|---|---|---|---|---|")
    for name in package.sets:
        kind, _, payload = name.partition("-payload")
        native = native_pose_rows(dist / "panda-pose" / f"{'conventional' if kind == 'conventional' else 'tank'}-payload{payload or 0}.csv")
        rows = run_in_order(package.experiment(name), fmus, POSE_RECORD, tag=name)
        np.save(out / f"PandaPoseExperiment-{name}.npy", rows)
        same = rows.shape == native.shape and np.array_equal(rows, native)
        if not same:
            if rows.shape != native.shape:
                differ.append(f"PandaPoseExperiment {name}: {rows.shape} rows and columns, native {native.shape}")
            else:
                k = int(np.argwhere(rows != native)[0][0])
                differ.append(f"PandaPoseExperiment {name}: first differs at sample {k}: {rows[k].tolist()} vs native {native[k].tolist()}")
        tank, margin = rows[:, 13], rows[:, 15]
        print(f"| PandaPoseExperiment | {name} | {tank[10:].min() if kind != 'conventional' else float('nan'):.4f} | {margin.min():.3e} | {'bit for bit' if same else 'NO'} |")
    return differ


if __name__ == "__main__":
    sys.exit(main())
