"""The paper's nine section-5 runs in fmpy, with plots like its figures.

Couples ImpedanceScenario + TankImpedanceController + ImpedancePlant in a
scripted master (tank_impedance_study.master.Loop) for the presets free, step and random
and the controllers conventional, quadratic and exponential; writes one PNG per
preset (tracking, error, tank energy) and prints a summary.

    python examples/paper_scenarios.py --out dist/plots
"""

import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from tank_impedance_study.master import Loop  # noqa: E402

CONTROLLERS = ["conventional", "quadratic", "exponential"]
STYLE = {"conventional": ("tab:green", "-"), "quadratic": ("tab:blue", "-"), "exponential": ("tab:red", "--")}
TITLES = {"free": "free motion (Figs. 3-9)", "step": "5 N step at t = 20 s (Figs. 10-12)", "random": "random force, 5 N RMS (Figs. 13-15)"}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="dist/plots")
    ap.add_argument("--t-end", type=float, default=100.0)
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    print("| scenario | controller | end (s) | rms error (m) | max error (m) | T min (J) | T max (J) |")
    print("|---|---|---|---|---|---|---|")
    for preset in ["free", "step", "random"]:
        runs = {}
        for c in CONTROLLERS:
            loop = Loop(controller=c, preset=preset)
            runs[c] = loop.run(args.t_end)
            loop.free()
        fig, ax = plt.subplots(3, 1, figsize=(9, 9), sharex=True)
        r0 = runs["exponential"]
        ax[0].plot(r0[:, 0], r0[:, 3], color="k", ls=":", lw=1.5, label="desired $x_d$")
        for c, r in runs.items():
            color, ls = STYLE[c]
            t, x, e, tank = r[:, 0], r[:, 1], r[:, 5], r[:, 8]
            label = c if c != "conventional" else f"conventional (diverges at {t[-1]:.2f} s)" if t[-1] < args.t_end - 1e-9 else c
            ax[0].plot(t, x, color=color, ls=ls, lw=1, label=label)
            ax[1].plot(t, e, color=color, ls=ls, lw=1, label=c)
            if c != "conventional":
                ax[2].plot(t, tank, color=color, ls=ls, lw=1, label=f"{c} tank")
            rms, mx = float(np.sqrt(np.mean(e**2))), float(np.max(np.abs(e)))
            tmin = "-" if c == "conventional" else f"{tank.min():.4f}"
            tmax = "-" if c == "conventional" else f"{tank.max():.4f}"
            print(f"| {preset} | {c} | {t[-1]:.3f} | {rms:.4f} | {mx:.4f} | {tmin} | {tmax} |")
        ax[0].set_ylim(-15, 15)
        ax[0].set_ylabel("position (m)")
        ax[0].legend(loc="upper right", fontsize=8)
        ax[1].set_ylim(-5, 5)
        ax[1].set_ylabel("tracking error e (m)")
        ax[1].legend(loc="upper right", fontsize=8)
        ax[2].set_ylabel("tank energy T (J)")
        ax[2].set_xlabel("time (s)")
        ax[2].legend(loc="upper right", fontsize=8)
        for a in ax:
            a.axvline(15 * np.pi, color="0.6", lw=0.8, ls="--")
            a.grid(alpha=0.3)
        ax[0].set_title(f"{TITLES[preset]}: fmpy co-simulation, dt = 1 ms (dashed grey: Lambda_d = 0)")
        fig.tight_layout()
        path = os.path.join(args.out, f"{preset}.png")
        fig.savefig(path, dpi=110)
        plt.close(fig)
        print(f"wrote {path}", file=sys.stderr)


if __name__ == "__main__":
    main()
