"""The Panda results table of README.md and docs/panda.md, from the JSON
summaries `./run-paper.sh` writes (dist/panda/, dist/panda-cartesian/).

    python scripts/panda_table.py dist/panda rad
    python scripts/panda_table.py dist/panda-cartesian m
"""

import json
import sys
from pathlib import Path


def table(directory: Path, unit: str) -> str:
    rows = [
        f"| controller | model | payload | rms \\|e\\| ({unit}) | max \\|e_i\\| ({unit}) | T min (J) | T max (J) "
        "| margin min (J) | model_error_energy (J) | diverged |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for c in ["conventional", "quadratic", "exponential"]:
        for model in ["inputs", "frozen"]:
            for payload in [0, 1]:
                s = json.loads((directory / f"{c}-{model}-payload{payload}.json").read_text())

                def opt(v, fmt):
                    return "-" if v is None else format(v, fmt)

                rows.append(
                    f"| {c} | {model} | {'none' if payload == 0 else '1 kg, unknown'} | {s['rms_error']:.4f} "
                    f"| {s['max_abs_error']:.4f} | {opt(s['tank_energy_min'], '.4f')} | {opt(s['tank_energy_max'], '.4f')} "
                    f"| {s['passivity_margin_min']:.2e} | {opt(s['model_error_energy'], '.2e')} | {'yes' if s['diverged'] else 'no'} |"
                )
    return "\n".join(rows)


if __name__ == "__main__":
    print(table(Path(sys.argv[1]), sys.argv[2]))
