#!/usr/bin/env python3
"""How smooth a run's valve and torque are, from its CSV (every row: run with
`--csv-every 1` or `simulate --csv`): the valve's total variation and how
often it reverses direction, and how often the output force changes faster
than a torque-rate limit (libfranka's 1 000 N m/s by default).

    scripts/chatter.py dist/panda/exponential-inputs-payload0.csv [...] [--rate 1000]

One line per file. A reversal is a sign change of the valve's step-to-step
difference, ignoring differences below 1e-9."""

import argparse
import csv
import sys


def measure(path: str, rate_limit: float) -> dict:
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names, data = rows[0], [[float(x) if x else float("nan") for x in r] for r in rows[1:]]
    col = {n: i for i, n in enumerate(names)}
    time = [r[col["time"]] for r in data]
    forces = [i for n, i in col.items() if n.startswith("F_tau")]
    out = {"file": path, "steps": len(data) - 1}
    if "valve" in col:
        valve = [r[col["valve"]] for r in data]
        diffs = [b - a for a, b in zip(valve, valve[1:]) if abs(b - a) > 1e-9]
        out["valve_total_variation"] = sum(abs(d) for d in diffs)
        out["valve_reversals"] = sum(1 for a, b in zip(diffs, diffs[1:]) if (a > 0) != (b > 0))
    worst, over = 0.0, 0
    for a, b in zip(data, data[1:]):
        h = b[col["time"]] - a[col["time"]]
        if h <= 0:
            continue
        step = max(abs(b[i] - a[i]) / h for i in forces)
        worst = max(worst, step)
        over += step > rate_limit
    out["force_rate_max"] = worst
    out["steps_over_rate"] = over
    out["t_end"] = time[-1]
    return out


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("csv", nargs="+")
    p.add_argument("--rate", type=float, default=1000.0, help="the force's rate limit, per second (default 1000)")
    args = p.parse_args()
    for path in args.csv:
        m = measure(path, args.rate)
        valve = (
            f"valve TV {m['valve_total_variation']:.3f}, {m['valve_reversals']} reversals; "
            if "valve_total_variation" in m
            else ""
        )
        print(
            f"{path}: {m['steps']} steps, {valve}force rate max {m['force_rate_max']:.0f}/s, "
            f"{m['steps_over_rate']} steps over {args.rate:g}/s"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
