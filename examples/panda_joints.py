"""Plots of the Panda's joint-space experiment, from the native runner's CSVs
(`./run-paper.sh` writes them to dist/panda/): the joint errors, the tank
energy and the valve of each controller, with the model from the inputs and
frozen at the start pose.

    python examples/panda_joints.py --csv dist/panda --out dist/plots
"""

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

CONTROLLERS = ["conventional", "quadratic", "exponential"]


def load(path: Path) -> dict:
    names = path.read_text().split("\n", 1)[0].split(",")
    data = np.genfromtxt(path, delimiter=",", skip_header=1)
    return {n: data[:, k] for k, n in enumerate(names)}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--csv", default="dist/panda")
    ap.add_argument("--out", default="dist/plots")
    args = ap.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    for model in ["inputs", "frozen"]:
        fig, axes = plt.subplots(3, 1, figsize=(9, 9), sharex=True)
        for c in CONTROLLERS:
            d = load(Path(args.csv) / f"{c}-{model}-payload0.csv")
            t = d["time"]
            err = np.sqrt(sum(d[f"e[{i}]"] ** 2 for i in range(1, 8)))
            axes[0].plot(t, err, label=c)
            if c != "conventional":
                axes[1].plot(t, d["T"], label=c, linestyle="--" if c == "exponential" else "-")
                axes[2].plot(t, d["valve"], label=c, linestyle="--" if c == "exponential" else "-")
        axes[0].set_ylabel("|e| (rad)")
        axes[1].set_ylabel("T (J)")
        axes[2].set_ylabel("valve")
        axes[2].set_xlabel("t (s)")
        for a in axes:
            a.legend(loc="upper right")
            a.grid(alpha=0.3)
        what = "M(q), C(q, q') every step" if model == "inputs" else "model frozen at the start pose"
        fig.suptitle(f"Panda, joint space: sinusoids about the ready pose, 5 N m step at 2 s ({what})")
        fig.tight_layout()
        png = out / f"panda-joints-{model}.png"
        fig.savefig(png, dpi=100)
        plt.close(fig)
        print(f"wrote {png}")


if __name__ == "__main__":
    main()
