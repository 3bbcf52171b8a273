"""Checks what `./run-paper.sh --smoke` wrote, as ./run-tests.sh runs it.

    python scripts/check_paper_smoke.py DIR LOG

DIR is the smoke output (dist/smoke), LOG its standard output. Every run the
paper command makes must have its CSV (one row per step, plus the header) and
its JSON summary; each preset's plot must be a PNG (and the Panda
experiments' runs and plots must be there, none diverged, the pose
experiment's tank within its bounds); and the fmpy
co-simulation's table must equal the native runner's, cell for cell (the two
masters are the same loop, bit for bit, so their printed digits agree).
"""

import json
import sys
from pathlib import Path

PRESETS = ["free", "step", "random"]
CONTROLLERS = ["conventional", "quadratic", "exponential"]


def table(lines: list[str], header: str) -> dict:
    """{(scenario, controller): cells} of the markdown table under `header`."""
    start = next(i for i, line in enumerate(lines) if line.startswith(header))
    rows = {}
    for line in lines[start + 2 :]:
        if not line.startswith("|"):
            break
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        rows[(cells[0], cells[1])] = cells
    return rows


def main(out: Path, log: Path) -> list[str]:
    problems = []
    lines = log.read_text().splitlines()
    native = table(lines, "| scenario | controller | diverged at |")
    fmpy = table(lines, "| scenario | controller | end (s) |")
    for p in PRESETS:
        for c in CONTROLLERS:
            base = out / "paper" / f"{p}-{c}"
            summary = json.loads(base.with_suffix(".json").read_text())
            rows = base.with_suffix(".csv").read_text().splitlines()
            steps = round(summary["t_end"] / summary["dt"])
            if len(rows) != steps + 2 and not summary["diverged"]:
                problems.append(f"{base}.csv: {len(rows)} lines for {steps} steps")
            n, f = native.get((p, c)), fmpy.get((p, c))
            if n is None or f is None:
                problems.append(f"{p} {c}: missing from the native or the fmpy table")
            elif n[3:7] != f[3:7]:
                problems.append(f"{p} {c}: native {n[3:7]} but fmpy {f[3:7]}")
            if c != "conventional" and (summary["diverged"] or summary["tank_energy_min"] < 0):
                problems.append(f"{p} {c}: a tank run diverged or overdrew its tank: {summary}")
        png = out / "plots" / f"{p}.png"
        if not png.read_bytes().startswith(b"\x89PNG"):
            problems.append(f"{png}: not a PNG")
    for directory, experiment in [("panda", "joints"), ("panda-cartesian", "cartesian")]:
        for c in CONTROLLERS:
            for model in ["inputs", "frozen"]:
                for payload in [0, 1]:
                    base = out / directory / f"{c}-{model}-payload{payload}"
                    summary = json.loads(base.with_suffix(".json").read_text())
                    rows = base.with_suffix(".csv").read_text().splitlines()
                    steps = round(summary["t_end"] / summary["dt"])
                    if summary["diverged"] or len(rows) != steps + 2:
                        problems.append(f"{base}: diverged, or {len(rows)} lines for {steps} steps")
                    if c != "conventional" and summary["tank_energy_min"] < 0:
                        problems.append(f"{base}: the tank was overdrawn: {summary}")
        for model in ["inputs", "frozen"]:
            png = out / "plots" / f"panda-{experiment}-{model}.png"
            if not png.read_bytes().startswith(b"\x89PNG"):
                problems.append(f"{png}: not a PNG")
    for package in ["PandaJointExperiment", "PandaCartesianExperiment"]:
        for parameter_set in ["inputs", "frozen", "inputs-payload1", "frozen-payload1"]:
            if not (out / "panda-ssp" / f"{package}-{parameter_set}.json").exists():
                problems.append(f"{package}.ssp's {parameter_set} left no summary in fmpy")
    for payload in [0, 1]:
        for c in ["conventional", "tank"]:
            base = out / "panda-pose" / f"{c}-payload{payload}"
            summary = json.loads(base.with_suffix(".json").read_text())
            rows = base.with_suffix(".csv").read_text().splitlines()
            if len(rows) != 10_002:
                problems.append(f"{base}.csv: {len(rows)} lines for 10 000 steps")
            if c == "tank" and (summary["tank_min"] < 0.065 or summary["margin_min"] < -1e-9):
                problems.append(f"{base}: the tank went below 0.65 T_min or the margin below -1e-9 J: {summary}")
        for kind in ["conventional", "quadratic", "exponential"]:
            name = kind if payload == 0 else f"{kind}-payload{payload}"
            if not (out / "panda-ssp" / f"PandaPoseExperiment-{name}.npy").exists():
                problems.append(f"PandaPoseExperiment.ssp's {name} left no rows in fmpy")
        png = out / "plots" / f"panda-pose-payload{payload}.png"
        if not png.read_bytes().startswith(b"\x89PNG"):
            problems.append(f"{png}: not a PNG")
    for tank in ["quadratic", "exponential"]:
        if not (out / "paper" / f"paper-step-{tank}-T0_1e0.json").exists():
            problems.append(f"the paper update's {tank} run left no summary")
    return problems


if __name__ == "__main__":
    found = main(Path(sys.argv[1]), Path(sys.argv[2]))
    for p in found:
        print(f"check_paper_smoke: {p}", file=sys.stderr)
    if found:
        sys.exit(1)
    print(f"check_paper_smoke: {sys.argv[1]}: 9 runs, 24 Panda runs, 8 Panda SSP runs, 4 pose runs and 6 pose SSP runs, their CSVs, summaries and plots; fmpy equals the native runner")
