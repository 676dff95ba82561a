"""The sweep's maps (scripts/sweep --plots): D_C and the electrical limits' use over the first two
axes of the grid, one figure per combination of the others.

A coarse grid (fewer than MIN_CONTOUR values on either axis) is drawn as its cells, each with its
value written in it: a contour through six points would invent the shape between them. A finer grid
is drawn as filled contours with its points marked. The class limit (a use of 1) is drawn as a red
line (contours) or red cell edges (cells) where the grid reaches it, and the panel says so; where
it does not, the panel gives the highest use instead.
"""
from __future__ import annotations

if __name__ == "__main__":
    from electricship import venv_python

    venv_python.library_module(__doc__)

import itertools
import os

import numpy as np

MIN_CONTOUR = 4  # values per axis from which a contour map is drawn instead of cells
AXIS_LABELS = {"plant.K_TR": "K_TR (1)", "alpha": "telegraph alpha (pu of rated converter frequency)",
               "n_online": "sets online"}
SPECS = (("D_C_L", "D_C / L (ship lengths)", None),
         ("U_limit_use", "voltage: max(dip/0.15, rise/0.20) (1)", 1.0),
         ("f_limit_use", "frequency: |Δf|/f_r / 0.10 (1)", 1.0))


def _edges(v: np.ndarray) -> np.ndarray:
    """Cell edges around the grid values (midway between them, half a step beyond the ends)."""
    v = np.asarray(v, float)
    if len(v) == 1:
        return np.array([v[0] - 0.5, v[0] + 0.5])
    mid = (v[1:] + v[:-1]) / 2
    return np.concatenate([[v[0] - (mid[0] - v[0])], mid, [v[-1] + (v[-1] - mid[-1])]])


def _cells(fig, ax, p, label, limit):
    """The grid as cells with their values; cells at or beyond `limit` edged red."""
    xs, ys = p.columns.values.astype(float), p.index.values.astype(float)
    mesh = ax.pcolormesh(_edges(xs), _edges(ys), p.values, shading="flat")
    fig.colorbar(mesh, ax=ax, label=label)
    lo, hi = np.nanmin(p.values), np.nanmax(p.values)
    for (j, y), (i, x) in itertools.product(enumerate(ys), enumerate(xs)):
        v = p.values[j, i]
        light = np.isfinite(v) and (v - lo) > 0.6 * (hi - lo)
        ax.text(x, y, "n/r" if not np.isfinite(v) else f"{v:.2f}", ha="center", va="center", fontsize=9,
                color="black" if light else "white")
        if limit is not None and np.isfinite(v) and v >= limit:
            ex, ey = _edges(xs), _edges(ys)
            ax.add_patch(__import__("matplotlib").patches.Rectangle(
                (ex[i], ey[j]), ex[i + 1] - ex[i], ey[j + 1] - ey[j], fill=False, edgecolor="red", lw=2.0,
                gid="limit"))
    ax.set_xticks(xs)
    ax.set_yticks(ys)


def _contours(fig, ax, p, label, limit):
    """Filled contours, the grid's points marked, and the limit's contour in red."""
    x, y = np.meshgrid(p.columns.values.astype(float), p.index.values.astype(float))
    cs = ax.contourf(x, y, p.values, levels=12)
    fig.colorbar(cs, ax=ax, label=label)
    ax.plot(x.ravel(), y.ravel(), "k.", ms=3, label="grid points")
    if limit is not None and np.nanmax(p.values) >= limit >= np.nanmin(p.values):
        red = ax.contour(x, y, p.values, levels=[limit], colors="red", linewidths=2)
        red.set_gid("limit")


def _title(p, label, limit, crossed: bool) -> str:
    if limit is None:
        return label
    if crossed:
        return label + f"\nred: class limit = {limit:g} reached"
    return label + f"\nclass limit {limit:g} not reached (highest {np.nanmax(p.values):.2f})"


def draw(df, axes: dict):
    """The maps as figures: [(tag, figure)], empty with fewer than two axes of two values."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = list(axes)
    if len(names) < 2 or len(axes[names[0]]) < 2 or len(axes[names[1]]) < 2:
        return []
    xa, ya, rest = names[0], names[1], names[2:]
    coarse = min(len(axes[xa]), len(axes[ya])) < MIN_CONTOUR
    out = []
    for combo in itertools.product(*(axes[n] for n in rest)):
        sub = df
        for n, v in zip(rest, combo):
            sub = sub[sub[n] == v]
        fig, axs = plt.subplots(1, 3, figsize=(15, 4.8))
        for ax, (col, label, limit) in zip(axs, SPECS):
            p = sub.pivot_table(index=ya, columns=xa, values=col, dropna=False)
            (_cells if coarse else _contours)(fig, ax, p, label, limit)
            crossed = limit is not None and bool(np.nanmax(p.values) >= limit)
            ax.set_xlabel(AXIS_LABELS.get(xa, xa))
            ax.set_ylabel(AXIS_LABELS.get(ya, ya))
            ax.set_title(_title(p, label, limit, crossed), fontsize=10)
        tag = "_".join(f"{n}={v}" for n, v in zip(rest, combo)) or "all"
        shown = "cells: each point's value" if coarse else "contours through the grid's points (dots)"
        fig.suptitle(f"paper's maneuver: D_C and electrical margins ({tag}; {shown})")
        fig.tight_layout()
        out.append((tag, fig))
    return out


def contour_maps(df, axes: dict, out: str, prefix: str = "sweep") -> list[str]:
    """Writes the maps as out/<prefix>_<tag>.png (prefix sweep or sweep_<vessel>); returns their paths."""
    import matplotlib.pyplot as plt

    paths = []
    for tag, fig in draw(df, axes):
        path = os.path.join(out, f"{prefix}_{tag}.png")
        fig.savefig(path, dpi=100)
        plt.close(fig)
        paths.append(path)
    return paths
