#!/usr/bin/env python3
"""Draws the paper's Fig. 3 and Fig. 4 for the example vessel's bow thruster (docs/model.md §11.4).

Yarovenko, Chernikov, Schumylo, Zaritska, "Mathematical model of transient modes of electric
ships' propulsion complexes with thrusters": Fig. 3 is the relative resulting side force
T0 = (T_Th - dT)/T_Th (a) and moment M0 = (T_Th h_h - dT h_c)/(T_Th h_h) (b) of a bow thruster
under way; Fig. 4 the suction point h_c/L against m = v/v_s. The curves are those of the model
itself (`cargo run --bin suction-curves`, which calls thruster::forces, the function the FMU
uses) at full pitch, rated speed, straight course, with the FMU's default momentum jet speed; the
paper's jet speed (10) is drawn dashed for comparison, and the paper's direct fit (20) of the
moment dotted. Writes out/fig3_suction.png and out/fig4_suction_point.png (or --out DIR).

Usage: .venv/bin/python -m electricship.suction_figures [--out DIR] [--m-rec M]
"""
from __future__ import annotations

import argparse
import io
import os
import sys

from electricship import progress  # noqa: E402
from electricship import venv_python  # noqa: E402

if __name__ == "__main__":
    venv_python.help_first(__doc__)
    venv_python.ensure()

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
X_H = 0.45  # the example bow thruster's position, fraction of L forward of G


def curves(jet: str, m_rec: float) -> np.ndarray:
    """The model's curves as a structured array (columns of the suction-curves binary)."""
    cmd = ["cargo", "run", "--bin", "suction-curves", "--", f"--{jet}", "--m-rec", str(m_rec)]
    # the first call compiles the binary (about a minute): cargo's own lines and a progress line
    # every 10 s go to stderr
    out = progress.run(cmd, f"suction_figures: cargo run --bin suction-curves --{jet} (builds it the first time)",
                       cwd=REPO).stdout
    return np.genfromtxt(io.StringIO(out), delimiter=",", names=True)


def speed_axis(ax, v_s: float):
    """A top axis in m = v/v_s for an axis in knots."""
    kn = 1852.0 / 3600.0
    top = ax.secondary_xaxis("top", functions=(lambda v: v * kn / v_s, lambda m: m * v_s / kn))
    top.set_xlabel(f"m = v / v_s  (1; v_s = {v_s:.2f} m/s, momentum jet speed)")


def save(fig, path: str) -> None:
    """Writes a figure as PNG and releases it."""
    import matplotlib.pyplot as plt

    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


SPEEDS_KN = (3.0, 4.0, 5.0)  # the paper's statement: "from 3 to 5 knots"
STATEMENT = {"T0": (0.30, 0.40, "paper: side force 30 ... 40 % at 3 ... 5 kn"),
             "M0": (0.0, 0.50, "paper: moment at most 50 % at 3 ... 5 kn")}


def at_speeds(mom: np.ndarray, col: str) -> list[float]:
    """The model's ratio `col` at the statement's speeds (the nearest points of the curve)."""
    return [float(mom[col][int(np.argmin(np.abs(mom["v_kn"] - v)))]) for v in SPEEDS_KN]


def draw_fig3(mom: np.ndarray, p10: np.ndarray):
    """Fig. 3: the model's side force (a) and moment (b) ratios against the speed, the paper's
    statement drawn as the region it names (3 ... 5 kn and 30 ... 40 %, or at most 50 %), the
    model's values at 3, 4 and 5 kn marked and said, against it; returns the figure."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Rectangle

    fig, axes = plt.subplots(2, 1, figsize=(8, 9.5), sharex=True)
    v_s = float(mom["v_s"][0])
    for ax, col, label in ((axes[0], "T0", "a: side force  T0 = (T_Th - dT) / T_Th  (1)"),
                           (axes[1], "M0", "b: moment  M0 = (T_Th h_h - dT h_c) / (T_Th h_h)  (1)")):
        lo, hi, said = STATEMENT[col]
        ax.add_patch(Rectangle((SPEEDS_KN[0], lo), SPEEDS_KN[-1] - SPEEDS_KN[0], hi - lo, facecolor="g", alpha=0.18,
                               edgecolor="g", lw=1.0, label=said))
        ax.plot(mom["v_kn"], mom[col], "b-", lw=2, label="model: (19), (21) with (18), momentum v_s; recovery m > 1")
        ax.plot(p10["v_kn"], p10[col], "b--", lw=1, label=f"same, the paper's jet speed (10), v_s = {p10['v_s'][0]:.2f} m/s")
        vals = at_speeds(mom, col)
        ax.plot(SPEEDS_KN, vals, "o", color="C3", ms=6, zorder=5,
                label="model at 3 / 4 / 5 kn: " + " / ".join(f"{v:.2f}" for v in vals))
        ax.set_ylabel(label)
        ax.set_ylim(0.0, 1.1)
        ax.axhline(1.0, color="k", lw=0.5)
        ax.grid(True, alpha=0.4)
        speed_axis(ax, v_s)
    fit = mom["m"] <= 1.0
    least = float(mom["M0_p20"][fit].min())
    axes[1].plot(mom["v_kn"][fit], mom["M0_p20"][fit], "k:", lw=1.5, label=f"paper's direct fit (20), m <= 1 (least {least:.2f})")
    m0 = at_speeds(mom, "M0")
    inside = [v for v in at_speeds(mom, "T0") if 0.30 <= v <= 0.40]
    axes[0].set_title(f"{len(inside)} of the 3 speeds inside the paper's 30 ... 40 %", fontsize=9)
    axes[1].set_title(f"the paper's equations give {min(m0):.2f} ... {max(m0):.2f} (its fit (20) at least {least:.2f}): "
                      "above its 'at most 50 %'", fontsize=9)
    axes[1].set_xlabel("ship speed v through the water (kn)  — bow thruster at h_h = 0.45 L, full pitch, straight course")
    for ax in axes:
        ax.legend(fontsize=7, loc="lower right")
    fig.suptitle("Fig. 3 (after Yarovenko et al.): bow thruster under way, ratios to the values at rest")
    fig.tight_layout()
    return fig


def fig3(mom: np.ndarray, p10: np.ndarray, path: str) -> None:
    import matplotlib.pyplot as plt

    fig = draw_fig3(mom, p10)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def fig4(mom: np.ndarray, m_rec: float, path: str) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 5))
    m = mom["m"]
    ax.plot(m, mom["h_c"], "b-", lw=2, label="model: (21) h_c = 0.461 - 0.408 m on m <= 1, held above")
    mm = np.linspace(0.0, 1.0, 101)
    ax.plot(mm, 0.461 - 0.408 * mm, "k:", lw=1.5, label="paper's fit (21)")
    ax.axhline(X_H, color="r", lw=0.8, ls="--", label="thruster h_h = 0.45 L (h_c is clipped to it)")
    ax.axhline(0.0, color="k", lw=0.5)
    ax.axvline(1.0, color="0.5", lw=0.8, ls=":", label="end of the fits' range, m = 1")
    ax.axvline(m_rec, color="g", lw=0.8, ls=":", label=f"suction vanished, m_rec = {m_rec:g}")
    ax.set_xlabel("m = v / v_s  (1)")
    ax.set_ylabel("h_c / L  (1, forward of G toward the thruster)")
    ax.set_xlim(0.0, max(1.6, m_rec + 0.1))
    ax.set_ylim(-0.05, 0.5)
    ax.grid(True, alpha=0.4)
    ax.legend(fontsize=8)
    ax.set_title("Fig. 4 (after Yarovenko et al.): position of the suction force dT_Th")
    save(fig, path)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog=".venv/bin/python -m electricship.suction_figures", description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=os.path.join(REPO, "out"), help="output directory (default out/)")
    ap.add_argument("--m-rec", type=float, default=1.5, help="speed ratio at which the suction vanishes")
    args = ap.parse_args(argv)
    mom, p10 = curves("momentum", args.m_rec), curves("p10", args.m_rec)
    os.makedirs(args.out, exist_ok=True)
    f3, f4 = os.path.join(args.out, "fig3_suction.png"), os.path.join(args.out, "fig4_suction_point.png")
    fig3(mom, p10, f3)
    fig4(mom, args.m_rec, f4)
    kn = mom["v_kn"]
    for v in (3.0, 4.0, 5.0):
        i = int(np.argmin(np.abs(kn - v)))
        print(f"{v:.0f} kn: m = {mom['m'][i]:.3f}, side force {mom['T0'][i]:.3f} T_Th, moment {mom['M0'][i]:.3f} T_Th h_h")
    i = int(np.argmin(mom["M0"]))
    print(f"least moment {mom['M0'][i]:.3f} at {kn[i]:.2f} kn (m = {mom['m'][i]:.3f}); "
          f"least of the paper's fit (20): {mom['M0_p20'][mom['m'] <= 1].min():.3f}")
    print(f"wrote {f3}\nwrote {f4}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
