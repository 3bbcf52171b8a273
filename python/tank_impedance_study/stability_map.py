"""A stability map: one figure of the results over two axes. Each cell shows
the worst value of a metric over the other axes (the largest error, the
smallest tank or margin), and a cell in which any run diverged is crossed.
"""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402

# metrics where smaller is worse; for the others larger is
SMALLER_IS_WORSE = {"tank_energy_min", "tank_energy_final", "passivity_margin_min", "true_tank_min"}


def _levels(plan: dict, axis: str) -> list:
    seen = []
    for r in plan["runs"]:
        v = r["axes"][axis]
        if v not in seen:
            seen.append(v)
    if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in seen):
        seen.sort()
    return seen


def draw(rows: list[dict], plan: dict, x: str, y: str | None, metric: str, path: str):
    """Writes the map of `metric` over axes `x` and `y` (y may be None) to `path`."""
    by_run = {r["index"]: r for r in plan["runs"]}
    xs = _levels(plan, x)
    ys = _levels(plan, y) if y else [None]
    worst = min if metric in SMALLER_IS_WORSE else max
    value = np.full((len(ys), len(xs)), np.nan)
    diverged = np.zeros((len(ys), len(xs)), dtype=bool)
    for row in rows:
        axes = by_run[row["run"]]["axes"]
        i, j = ys.index(axes[y]) if y else 0, xs.index(axes[x])
        if row.get("diverged"):
            diverged[i, j] = True
        v = row.get(metric)
        if v is not None and math.isfinite(v):
            value[i, j] = v if np.isnan(value[i, j]) else worst(value[i, j], v)
    fig, ax = plt.subplots(figsize=(1.6 + 0.9 * len(xs), 1.4 + 0.6 * len(ys)), constrained_layout=True)
    finite = value[np.isfinite(value)]
    norm = None
    if finite.size and finite.min() > 0 and finite.max() / finite.min() > 100:
        norm = LogNorm(finite.min(), finite.max())
    image = ax.imshow(value, origin="lower", aspect="auto", cmap="viridis_r" if worst is max else "viridis", norm=norm)
    fig.colorbar(image, ax=ax, label=metric)
    for i in range(len(ys)):
        for j in range(len(xs)):
            if diverged[i, j]:
                ax.plot(j, i, marker="x", color="red", markersize=14, markeredgewidth=2.5)
            elif np.isfinite(value[i, j]):
                ax.text(j, i, f"{value[i, j]:.3g}", ha="center", va="center", fontsize=8, bbox={"facecolor": "white", "alpha": 0.7, "linewidth": 0})
    ax.set_xticks(range(len(xs)), [str(v) for v in xs])
    ax.set_xlabel(x)
    if y:
        ax.set_yticks(range(len(ys)), [str(v) for v in ys])
        ax.set_ylabel(y)
    else:
        ax.set_yticks([])
    ax.set_title(f"{plan['name']}: {'min' if worst is min else 'max'} {metric}\nover the other axes; x: diverged", fontsize=9)
    fig.savefig(path, dpi=120)
    plt.close(fig)
