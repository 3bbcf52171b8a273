"""Plots of the Panda's pose experiment, from `tank-impedance pose`'s CSVs
(`./run-paper.sh` writes them to dist/panda-pose/): for no payload and an
unknown 1 kg one, the tank and the conventional controller's

* position and rotation error, the goal's height and the table's force;
* translational stiffness used, the tank energy and the valve;
* passivity margin (the conventional controller's goes negative);
* joint torques, within the Panda's bounds and 1 000 N m/s.

    python examples/panda_pose_plots.py --csv dist/panda-pose --out dist/plots
"""

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

CONTROLLERS = {"conventional": "-", "tank": "--"}


def load(path: Path) -> dict:
    names = path.read_text().split("\n", 1)[0].split(",")
    data = np.genfromtxt(path, delimiter=",", skip_header=1)
    return {n: data[:, k] for k, n in enumerate(names)}


def plot(csv: Path, out: Path, payload: int):
    runs = {c: load(csv / f"{c}-payload{payload}.csv") for c in CONTROLLERS}
    fig, axes = plt.subplots(5, 1, figsize=(10, 13), sharex=True)
    for c, ls in CONTROLLERS.items():
        d = runs[c]
        t = d["time"]
        ep = np.sqrt(sum(d[f"xi[{i}]"] ** 2 for i in (1, 2, 3)))
        er = np.sqrt(sum(d[f"xi[{i}]"] ** 2 for i in (4, 5, 6)))
        axes[0].plot(t, ep * 100, ls, label=f"{c}: |p - p_d| (cm)")
        axes[0].plot(t, er * 100, ls, label=f"{c}: |2 eps| x 100", alpha=0.7)
        axes[1].plot(t, d["F_table"], ls, label=f"{c}: table force (N)")
        axes[3].plot(t, d["passivity_margin"], ls, label=f"{c}: passivity margin (J)")
        for j in range(1, 8):
            axes[4].plot(t, d[f"tau[{j}]"], ls, lw=0.8, label=f"{c}: tau" if j == 1 else None)
    d = runs["tank"]
    axes[1].plot(d["time"], (d["goal_z"] - d["goal_z"][0]) * 1000, ":", label="goal height - start (mm)")
    axes[2].plot(d["time"], d["K_trans"] / 1000, label="K_d translation (kN/m)")
    axes[2].plot(d["time"], d["T"], label="tank T (J)")
    axes[2].plot(d["time"], d["valve"], label="valve")
    axes[2].axhline(0.1, color="grey", lw=0.5, label="T_min")
    axes[4].set_ylabel("N m")
    for a in axes:
        a.legend(loc="upper right", fontsize=7)
        a.grid(alpha=0.3)
    axes[-1].set_xlabel("t (s)")
    load_name = "no payload" if payload == 0 else f"an unknown {payload} kg payload"
    fig.suptitle(f"Panda, pose impedance with the tank and without, {load_name}")
    fig.tight_layout()
    png = out / f"panda-pose-payload{payload}.png"
    fig.savefig(png, dpi=100)
    plt.close(fig)
    print(f"wrote {png}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--csv", type=Path, default=Path("dist/panda-pose"))
    ap.add_argument("--out", type=Path, default=Path("dist/plots"))
    a = ap.parse_args()
    a.out.mkdir(parents=True, exist_ok=True)
    for payload in (0, 1):
        plot(a.csv, a.out, payload)


if __name__ == "__main__":
    main()
