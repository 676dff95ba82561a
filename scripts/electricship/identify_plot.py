"""The figure of scripts/identify --plot: per record (fitted and held out) its track and its
heading against time, measured and predicted from the start and the fitted coefficients."""
from __future__ import annotations

if __name__ == "__main__":
    from electricship import venv_python

    venv_python.library_module(__doc__)

import numpy as np

STYLE = {"measured": dict(color="k", lw=1.6), "start": dict(color="tab:blue", lw=1.0, ls="--"),
         "fitted": dict(color="tab:red", lw=1.2)}


def plot(path: str, items: list, length: float) -> None:
    """items: (title, time s, {label: track dict with ship.x, ship.y, ship.psi (SI)}) per record."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(items), 2, figsize=(11, 3.3 * len(items)), squeeze=False)
    for (title, t, tracks), (ax_xy, ax_psi) in zip(items, axes):
        for label, tr in tracks.items():
            st = STYLE.get(label, {})
            if tr.get("ship.x") is not None and tr.get("ship.y") is not None:
                ax_xy.plot(np.asarray(tr["ship.y"]) / length, np.asarray(tr["ship.x"]) / length, label=label, **st)
            if tr.get("ship.psi") is not None:
                tt = tr.get("time", t)
                ax_psi.plot(tt, np.degrees(tr["ship.psi"]), label=label, **st)
        ax_xy.set_aspect("equal", adjustable="datalim")
        ax_xy.set_xlabel("y east / L")
        ax_xy.set_ylabel("x north / L")
        ax_xy.set_title(title, fontsize=9)
        ax_psi.set_xlabel("time (s)")
        ax_psi.set_ylabel("heading (deg)")
        ax_psi.grid(True, lw=0.3)
        ax_xy.grid(True, lw=0.3)
        ax_psi.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=70)
    plt.close(fig)
