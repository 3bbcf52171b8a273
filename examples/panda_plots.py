"""Plots of the Panda experiments, from the native runner's CSVs
(`./run-paper.sh` writes them to dist/panda/ and dist/panda-cartesian/):

* joint space: the joint errors, the tank energy and the valve of each
  controller, with the model from the inputs and frozen at the start pose;
* task space: the flange's error, its height against the reference and the
  table, the sensed contact force and the tank energy.

    python examples/panda_plots.py --csv dist --out dist/plots
"""

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

CONTROLLERS = ["conventional", "quadratic", "exponential"]
MODELS = {"inputs": "the model from the inputs every step", "frozen": "model frozen at the start pose"}


def load(path: Path) -> dict:
    names = path.read_text().split("\n", 1)[0].split(",")
    data = np.genfromtxt(path, delimiter=",", skip_header=1)
    return {n: data[:, k] for k, n in enumerate(names)}


def style(c: str) -> str:
    return "--" if c == "exponential" else "-"


def save(fig, axes, title: str, png: Path):
    for a in axes:
        a.legend(loc="upper right")
        a.grid(alpha=0.3)
    axes[-1].set_xlabel("t (s)")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(png, dpi=100)
    plt.close(fig)
    print(f"wrote {png}")


def joints(csv: Path, out: Path, model: str):
    fig, axes = plt.subplots(3, 1, figsize=(9, 9), sharex=True)
    for c in CONTROLLERS:
        d = load(csv / f"{c}-{model}-payload0.csv")
        t = d["time"]
        axes[0].plot(t, np.sqrt(sum(d[f"e[{i}]"] ** 2 for i in range(1, 8))), label=c)
        if c != "conventional":
            axes[1].plot(t, d["T"], label=c, linestyle=style(c))
            axes[2].plot(t, d["valve"], label=c, linestyle=style(c))
    axes[0].set_ylabel("|e| (rad)")
    axes[1].set_ylabel("T (J)")
    axes[2].set_ylabel("valve")
    title = f"Panda, joint space: sinusoids about the ready pose, 5 N m step at 2 s ({MODELS[model]})"
    save(fig, axes, title, out / f"panda-joints-{model}.png")


def cartesian(csv: Path, out: Path, model: str, table_depth: float):
    fig, axes = plt.subplots(4, 1, figsize=(9, 11), sharex=True)
    for c in CONTROLLERS:
        d = load(csv / f"{c}-{model}-payload0.csv")
        t = d["time"]
        axes[0].plot(t, np.sqrt(sum(d[f"e[{i}]"] ** 2 for i in range(1, 4))), label=c)
        axes[1].plot(t, d["x[3]"], label=f"z, {c}", linestyle=style(c))
        axes[2].plot(t, d["F_ext[3]"], label=c, linestyle=style(c))
        if c != "conventional":
            axes[3].plot(t, d["T"], label=c, linestyle=style(c))
    axes[1].plot(t, d["x_d[3]"], "k:", label="z_d")
    axes[1].axhline(d["x[3]"][0] - table_depth, color="0.5", label="table")
    axes[0].set_ylabel("|e| (m)")
    axes[1].set_ylabel("flange height (m)")
    axes[2].set_ylabel("contact force (N)")
    axes[3].set_ylabel("T (J)")
    title = f"Panda, task space: circle, press on a table, new goal at 7 s ({MODELS[model]})"
    save(fig, axes, title, out / f"panda-cartesian-{model}.png")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--csv", default="dist", help="the directory holding panda/ and panda-cartesian/")
    ap.add_argument("--out", default="dist/plots")
    ap.add_argument("--table-depth", type=float, default=0.05,
                    help="how far below the flange's start the table is, m (the experiment's table_depth)")
    args = ap.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    for model in MODELS:
        joints(Path(args.csv) / "panda", out, model)
        cartesian(Path(args.csv) / "panda-cartesian", out, model, args.table_depth)


if __name__ == "__main__":
    main()
