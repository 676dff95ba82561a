"""Figure of the dp-ship runs (scripts/dp_demo.py): track against reference, commanded vs
delivered thrust per thruster, bus frequency and voltage, set loading."""
from __future__ import annotations

if __name__ == "__main__":
    import venv_python

    venv_python.library_module(__doc__)

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

COLORS = {"ideal": "k", "electric": "tab:blue", "trip": "tab:red", "trip-nopms": "tab:orange", "bow-start": "tab:green"}


def plot(results: dict, figs: dict, path: str) -> None:
    es = [k for k in results if k != "ideal"]
    fig, ax = plt.subplots(4, 2, figsize=(14, 15))
    a = ax[0, 0]
    for k, r in results.items():
        a.plot(r["t"], r["osom.q[1]"], color=COLORS[k], lw=1, label=f"{k}: north")
    r0 = next(iter(results.values()))
    a.plot(r0["t"], r0["ref.x_ref"], "k--", lw=1, label="reference")
    a.set(xlabel="t (s)", ylabel="north (m)", title="North position vs reference")
    a.legend(fontsize=7, loc="upper left")
    a = ax[0, 1]
    for k, r in results.items():
        e = np.hypot(r["osom.q[1]"] - r["ref.x_ref"], r["osom.q[2]"] - r["ref.y_ref"])
        f = figs[k]["tracking"]
        a.plot(r["t"], e, color=COLORS[k], lw=1, label=f"{k}: RMS {f['rms_m']:.2f} m, max {f['max_m']:.2f} m")
    a.set(xlabel="t (s)", ylabel="position error (m)", title="Position error |(N, E) - reference|")
    a.legend(fontsize=7, loc="upper left")
    for j, (c, dl, name) in enumerate([("ta.F1c", "ship.propulsion[1].thrust", "pod 1 (port)"),
                                       ("ta.F2c", "ship.propulsion[2].thrust", "pod 2 (starboard)"),
                                       ("ta.F3c", "ship.bowThruster.side_force", "bow tunnel thruster")]):
        a = ax[1 + j // 2, j % 2]
        top = 1.3 * max(float(np.max(np.abs(r[dl if k != "ideal" else c]))) for k, r in results.items())
        for k, r in results.items():
            a.plot(r["t"], r[c] / 1e3, color=COLORS[k], lw=0.8, ls="--", label=f"{k}: commanded")
            if k != "ideal":
                a.plot(r["t"], r[dl] / 1e3, color=COLORS[k], lw=1.2, label=f"{k}: delivered")
        a.set(xlabel="t (s)", ylabel="thrust (kN)", title=f"Thrust, {name}")
        a.set_ylim(-top / 1e3, top / 1e3)  # a run's commands beyond the axis: after a blackout
        a.legend(fontsize=7, ncol=2, loc="lower left")
    a = ax[2, 1]
    for k in es:
        r = results[k]
        f = np.where(r["ship.pms.blackout"] > 0.5, np.nan, r["ship.bus.f"])  # a dead bus has no frequency
        a.plot(r["t"], f, color=COLORS[k], lw=1, label=f"{k}: f")
    a.set(xlabel="t (s)", ylabel="bus frequency (Hz)", title="Bus frequency")
    if es:
        a.legend(fontsize=7, loc="lower left")
    a = ax[3, 0]
    for k in es:
        r = results[k]
        a.plot(r["t"], r["ship.bus.U_pu"], color=COLORS[k], lw=1, label=k)
    a.set(xlabel="t (s)", ylabel="bus voltage (pu)", title="Bus voltage")
    if es:
        a.legend(fontsize=7, loc="lower left")
    a = ax[3, 1]
    for k in es:
        r = results[k]
        a.plot(r["t"], r["ship.genset[1].P"] / 1e3, color=COLORS[k], lw=1, label=f"{k}: set 1")
        a.plot(r["t"], r["ship.genset[2].P"] / 1e3, color=COLORS[k], lw=1, ls=":", label=f"{k}: set 2")
    a.set(xlabel="t (s)", ylabel="P (kW)", title="Generator set loading")
    if es:
        a.legend(fontsize=7, ncol=2, loc="upper left")
    for a in ax.flat:
        a.grid(alpha=0.3)
        if not a.lines:
            a.text(0.5, 0.5, "(ElectricShip runs only)", ha="center", va="center", transform=a.transAxes)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
