"""Figure of the dp-ship runs (scripts/electricship/dp_demo.py): track against reference, commanded vs
delivered thrust per thruster, bus frequency and voltage, set loading."""
from __future__ import annotations

if __name__ == "__main__":
    from electricship import venv_python

    venv_python.library_module(__doc__)

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

COLORS = {"ideal": "k", "electric": "tab:blue", "trip": "tab:red", "trip-nopms": "tab:orange", "bow-start": "tab:green"}

#: The DP vessel's limits drawn in the figure, read from the FMU at vessel.preset = 2: the set's
#: rating, the permanent frequency and voltage tolerances of IACS UR E5 (quality.f_band,
#: quality.U_band_low/high) and the under-frequency relay's pick-up (protection.f_under_pu).
LIMIT_NAMES = ("genset.P_rated", "genset.f_rated", "quality.f_band", "quality.U_band_low", "quality.U_band_high",
               "protection.f_under_pu")


def limits(fmu: str) -> dict[str, float]:
    """The values of LIMIT_NAMES of the DP vessel preset (one 0.1 s run of `fmu` in fmpy)."""
    import fmpy

    r = fmpy.simulate_fmu(fmu, start_values={"vessel.preset": 2}, stop_time=0.1, output_interval=0.1,
                          output=list(LIMIT_NAMES))
    return {n: float(r[n][0]) for n in LIMIT_NAMES}


def draw_limits(a, lines: list[tuple[float, str]]) -> None:
    """Horizontal lines at the limits inside the data's own y-range (the axis stays on the data, so
    that a 0.5 Hz swing is not flattened by a 5 % band); the limits outside it are listed in a
    note on the panel instead."""
    lo, hi = a.get_ylim()
    outside = []
    for y, label in lines:
        if lo <= y <= hi:
            a.axhline(y, color="tab:red", lw=0.8, ls="-.")
            a.text(a.get_xlim()[1], y, label, color="tab:red", fontsize=7, ha="right", va="bottom")
        else:
            outside.append(label)
    if outside:
        a.text(0.99, 0.02, "off the axis: " + "; ".join(outside), transform=a.transAxes, fontsize=7,
               color="tab:red", ha="right", va="bottom")


def plot(results: dict, figs: dict, path: str, lim: dict[str, float] | None = None) -> None:
    """The figure of `results` (runs by name) with their figures `figs`, written to `path`; `lim`
    ([`limits`]) draws the DP vessel's limits on the ElectricShip panels."""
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
    if es and lim:
        fr, band = lim["genset.f_rated"], lim["quality.f_band"]
        draw_limits(a, [(fr * (1 - band), f"-{band:.0%} (UR E5 permanent) {fr * (1 - band):.1f} Hz"),
                        (fr * (1 + band), f"+{band:.0%} {fr * (1 + band):.1f} Hz"),
                        (fr * lim["protection.f_under_pu"], f"f< relay pick-up {fr * lim['protection.f_under_pu']:.1f} Hz")])
    a = ax[3, 0]
    for k in es:
        r = results[k]
        a.plot(r["t"], r["ship.bus.U_pu"], color=COLORS[k], lw=1, label=k)
    a.set(xlabel="t (s)", ylabel="bus voltage (pu of U_r)", title="Bus voltage")
    if es:
        a.legend(fontsize=7, loc="lower left")
    if es and lim:
        lo, hi = lim["quality.U_band_low"], lim["quality.U_band_high"]
        draw_limits(a, [(1 - lo, f"-{lo:.0%} (UR E5 permanent) {1 - lo:.2f} pu"), (1 + hi, f"+{hi:.0%} {1 + hi:.2f} pu")])
    a = ax[3, 1]
    for k in es:
        r = results[k]
        a.plot(r["t"], r["ship.genset[1].P"] / 1e3, color=COLORS[k], lw=1, label=f"{k}: set 1")
        a.plot(r["t"], r["ship.genset[2].P"] / 1e3, color=COLORS[k], lw=1, ls=":", label=f"{k}: set 2")
    a.set(xlabel="t (s)", ylabel="P (kW)", title="Generator set loading")
    if es:
        a.legend(fontsize=7, ncol=2, loc="upper left")
    if es and lim:
        a.set_ylim(0.0, max(a.get_ylim()[1], 1.1 * lim["genset.P_rated"] / 1e3))
        draw_limits(a, [(lim["genset.P_rated"] / 1e3, f"set rating {lim['genset.P_rated'] / 1e3:.0f} kW")])
    for a in ax.flat:
        a.grid(alpha=0.3)
        if not a.lines:
            a.text(0.5, 0.5, "(ElectricShip runs only)", ha="center", va="center", transform=a.transAxes)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
