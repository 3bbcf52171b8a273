"""The Panda results table of docs/panda.md, from the JSON summaries
`./run-paper.sh` writes (dist/panda/, dist/panda-cartesian/), for the
parameter sets `tank-impedance sets` declares.

    python scripts/panda_table.py dist/panda rad
    python scripts/panda_table.py dist/panda-cartesian m
"""

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def sets() -> list[tuple[str, int]]:
    """(model, payload) of every parameter set, in the packages' order."""
    out = subprocess.run([str(ROOT / "target/release/tank-impedance"), "sets"], check=True, capture_output=True, text=True).stdout
    return [(model, int(float(payload))) for _, _, payload, model in (line.split() for line in out.splitlines())]


def table(directory: Path, unit: str) -> str:
    rows = [
        f"| controller | model | payload | rms \\|e\\| ({unit}) | max \\|e_i\\| ({unit}) | T min (J) | T max (J) "
        "| margin min (J) | model_error_energy (J) | diverged |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]

    def opt(v, fmt):
        return "-" if v is None else format(v, fmt)

    # the tables' order: the model from the inputs first, then frozen; no payload first
    order = sorted(sets(), key=lambda mp: (mp[0] != "inputs", mp[1]))
    for c in ["conventional", "quadratic", "exponential"]:
        for model, payload in order:
            s = json.loads((directory / f"{c}-{model}-payload{payload}.json").read_text())
            rows.append(
                f"| {c} | {model} | {'none' if payload == 0 else '1 kg, unknown'} | {s['rms_error']:.4f} "
                f"| {s['max_abs_error']:.4f} | {opt(s['tank_energy_min'], '.4f')} | {opt(s['tank_energy_max'], '.4f')} "
                f"| {s['passivity_margin_min']:.2e} | {opt(s['model_error_energy'], '.2e')} | {'yes' if s['diverged'] else 'no'} |"
            )
    return "\n".join(rows)


if __name__ == "__main__":
    print(table(Path(sys.argv[1]), sys.argv[2]))
