"""Every SSP package, every parameter set, in the masters users run, with no
change to them: fmpy's `simulate_ssp` (a Jacobi loop whose connectors start
at 0) and OSP libcosim (`from_ssp_file`, the set applied as initial values).
Prints one row per master, package and set: steps run, min T, min margin,
rms and max |e|, and how the run ended.

    .venv/bin/python examples/masters.py [--t-end S] [--packages Paper,PandaJoint,...]

(docs/controller.md §16 and the README's importer table quote it;
tests/python/test_every_master.py asserts it.)"""

from __future__ import annotations

import argparse
import math
import os

import numpy as np
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import read_ssv

from .master import dist_dir
from .ssp import Package, libcosim_run

PACKAGES = {
    "Paper": ("PaperExperiment.ssp", 100.0),
    "PandaJoint": ("PandaJointExperiment.ssp", 10.0),
    "PandaCartesian": ("PandaCartesianExperiment.ssp", 10.0),
}


def errors(package: Package, values: dict) -> np.ndarray:
    """The controller's e as a (steps, N) array from {variable: series}."""
    names = sorted((n for n in values if n == "controller.e" or n.startswith("controller.e[")), key=lambda n: (len(n), n))
    return np.stack([np.asarray(values[n], dtype=float) for n in names], axis=1)


def summary(master: str, key: str, name: str, t: np.ndarray, tank: np.ndarray, margin: np.ndarray, e: np.ndarray, steps: int, ended: str) -> dict:
    ok = np.isfinite(tank) & np.isfinite(margin) & np.all(np.isfinite(e), axis=1)
    t, tank, margin, e = t[ok], tank[ok], margin[ok], e[ok]
    return {
        "master": master,
        "package": key,
        "set": name,
        "steps": len(t),
        "of": steps,
        "T_min": float(tank.min()) if len(tank) else math.nan,
        "margin_min": float(margin.min()) if len(margin) else math.nan,
        "rms": float(np.sqrt(np.mean(np.sum(e * e, axis=1)))) if len(e) else math.nan,
        "max": float(np.abs(e).max()) if len(e) else math.nan,
        "ended": ended,
    }


def fmpy_ssp(package: Package, key: str, name: str, t_end: float) -> dict:
    steps = int(round(t_end / package.step))
    ended = "ok"
    try:
        r = simulate_ssp(
            package.path,
            stop_time=t_end,
            step_size=package.step,
            parameter_set=read_ssv(os.path.join(package.dir, "resources", f"{name}.ssv")),
        )
        values = {n: r[n] for n in r.dtype.names}
    except Exception as err:  # fmpy raises on an FMU's error status
        return summary("fmpy simulate_ssp", key, name, np.zeros(0), np.zeros(0), np.zeros(0), np.zeros((0, 1)), steps, f"error: {err}"[:80])
    return summary("fmpy simulate_ssp", key, name, values["time"], values["controller.T"], values["controller.passivity_margin"], errors(package, values), steps, ended)


def libcosim(package: Package, key: str, name: str, t_end: float) -> dict:
    steps = int(round(t_end / package.step))
    n = sum(1 for _, _, b, vb in package.wires if b == "controller" and vb.split("[", 1)[0] == "x")
    e_names = ["e"] if n == 1 else [f"e[{i}]" for i in range(1, n + 1)]
    record = [("controller", "T"), ("controller", "passivity_margin")] + [("controller", v) for v in e_names]
    rows = libcosim_run(package, package.parameters(name), record, t_end, package.step)
    rows = np.asarray(rows, dtype=float).reshape(-1, len(record))
    ended = "ok" if len(rows) == steps else f"stopped after {len(rows)} steps"
    t = np.arange(1, len(rows) + 1) * package.step
    return summary("libcosim", key, name, t, rows[:, 0], rows[:, 1], rows[:, 2:], steps, ended)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--t-end", type=float, help="shorter runs (default: each package's stop time)")
    ap.add_argument("--packages", default=",".join(PACKAGES))
    ap.add_argument("--masters", default="fmpy,libcosim")
    args = ap.parse_args()
    print("| master | package | set | steps | min T (J) | min margin (J) | rms \\|e\\| | max \\|e_i\\| | ended |")
    print("|---|---|---|---|---|---|---|---|---|")
    for key in args.packages.split(","):
        file, stop = PACKAGES[key]
        package = Package(os.path.join(dist_dir(), file))
        t_end = args.t_end or stop
        for name in package.sets:
            for master in args.masters.split(","):
                s = (fmpy_ssp if master == "fmpy" else libcosim)(package, key, name, t_end)
                print(
                    f"| {s['master']} | {key} | {name} | {s['steps']}/{s['of']} | {s['T_min']:.4g} | {s['margin_min']:.3g} "
                    f"| {s['rms']:.4f} | {s['max']:.4f} | {s['ended']} |",
                    flush=True,
                )
