"""The main job's figures, after the paper's (Yarovenko, Chernikov, Schumylo, Zaritska, "Mathematical
model of transient modes of electric ships' propulsion complexes with thrusters"):

* Fig. 6 - the tracks at K_TR = 0.15 and 0.20 in two panels on a one-ship-length grid, the ship drawn
  to scale, T = 15 (bow thruster on) marked, and the maneuvering indicators drawn: the initial course,
  advance and transfer at 90 deg of heading change, the tactical diameter at 180 deg, and the D_C circle
  (least-squares over 30 <= T <= 40). The paper's run ends at T = 40 (solid); where the heading change
  has not reached 180 deg by then, the run continues (dashed) to measure the tactical diameter.
* Fig. 7 - the mode indicators at K_TR = 0.15 against T, each quantity on its stated base, with the
  permissible limits (protection settings, class limits, the supply's tolerance band) drawn, and the
  thruster start (T 14 ... 18) in an inset.

Used by scripts/electricship/maneuver.py; plain matplotlib (Agg).
"""
from __future__ import annotations

if __name__ == "__main__":
    from electricship import venv_python

    venv_python.library_module(__doc__)

from types import SimpleNamespace

import numpy as np

from electricship import fig_layout, trials

# Outputs the figures read (scripts/electricship/maneuver.py adds them to its runs).
OUTPUTS = [
    "ship.x", "ship.y", "ship.psi", "ship.u", "ship.v", "ship.r", "ship.T",
    "genset[1].M_D_pu", "genset[1].M_G_pu", "genset[1].I_pu", "bus.U_pu", "bus.f",
    "propulsion[1].I_pu", "propulsion[1].M_pu", "propulsion[1].omega_pu", "propulsion[1].I",
    "bowThruster.I_pu", "bowThruster.M_pu", "bowThruster.omega_pu", "bowThruster.I_max_pu", "bowThruster.I",
]
FIG6_KTR = (0.15, 0.20)  # the paper's two panels
FIG7_KTR = 0.15  # the paper's variant
FIG7_INTERVAL = 0.05  # s: Fig. 7's own run, dense enough for the thruster start


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return matplotlib, plt


def start_values(md) -> dict:
    return {v.name: float(v.start) for v in md.modelVariables
            if v.start is not None and v.type in ("Real", "Integer")}


def thruster_rating(sv: dict, k_tr: float) -> tuple[float, float]:
    """The bow thruster as K_TR re-rates it (docs/model.md §11.6): power P = K_TR * (sum of the
    propulsion motors' rated power) and rated speed n_0 = n_0,ref sqrt(P_ref / P) (constant tip speed).
    Returns (P in W, n_0 in rev/s)."""
    p = k_tr * 2.0 * sv["propulsionMotor.P_rated"]
    n0 = sv["bowThruster.n0_ref"] * np.sqrt(sv["bowThruster.P_ref"] / p)
    return p, n0


def _outline(length: float, beam: float):
    """The waterline outline in body axes (x forward, y starboard), m."""
    xs = np.array([0.5, 0.35, 0.1, -0.45, -0.5, -0.5, -0.45, 0.1, 0.35, 0.5]) * length
    ys = np.array([0.0, 0.45, 0.5, 0.5, 0.42, -0.42, -0.5, -0.5, -0.45, 0.0]) * beam
    return xs, ys


def _geometry(res, length: float):
    """Track in ship lengths and the indicators' points, from the T = 15 origin (trials.indicators'
    definitions): returns a dict of arrays and points (NaN where not reached)."""
    T = res["ship.T"]
    x, y, psi = res["ship.x"] / length, res["ship.y"] / length, res["ship.psi"]
    i0 = int(np.searchsorted(T, trials.T_THRUSTER - 1e-9))
    x0, y0, p0 = x[i0], y[i0], psi[i0]
    turn = np.abs(psi - p0)

    def at(angle):
        idx = np.nonzero((turn >= angle) & (np.arange(len(T)) >= i0))[0]
        if len(idx) == 0:
            return np.nan, np.nan, np.nan
        i = idx[0]
        w = (angle - turn[i - 1]) / (turn[i] - turn[i - 1])
        return tuple(float(a[i - 1] + w * (a[i] - a[i - 1])) for a in (x, y, T))

    fit = (T >= trials.T_FIT[0] - 1e-9) & (T <= trials.T_FIT[1] + 1e-9)
    xc, yc, r = trials.fit_circle(x[fit], y[fit])
    return {"T": T, "x": x, "y": y, "psi": psi, "origin": (x0, y0, p0), "p90": at(np.pi / 2),
            "p180": at(np.pi), "circle": (xc, yc, r)}


def _dimension(ax, a, b, text, color, gid):
    """A dimension line between points a and b (east, north) and its label (placed later by
    fig_layout.place: the label and its arrow share the gid). Returns the label."""
    ax.annotate("", xy=b, xytext=a, arrowprops=dict(arrowstyle="<|-|>", color=color, lw=1.0, shrinkA=0, shrinkB=0),
                gid=gid)
    mid = ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2)
    return ax.text(*mid, text, color=color, ha="center", va="center", fontsize=8.5, gid=gid, zorder=6,
                   bbox=dict(facecolor="white", edgecolor="none", alpha=0.85, pad=1.0))


def _trim(g):
    """A continued run is drawn only up to its 180 deg point (half a T beyond)."""
    t180 = g["p180"][2] if np.isfinite(g["p180"][2]) else g["T"][-1]
    keep = g["T"] <= max(trials.T_END, t180 + 0.5) + 1e-9
    for n in ("T", "x", "y", "psi"):
        g[n] = g[n][keep]
    return g


def _fig6_panel(ax, g, k_tr, sv, length, beam):
    """Draws one panel's track, ships, circle and dimension lines; returns (labels, markers): the
    labels as (text, candidate positions) for fig_layout.place once the figure is laid out, in the
    order they are placed, and the marked points (east, north, name) no label may cover."""
    T, x, y, psi = g["T"], g["x"], g["y"], g["psi"]
    paper = T <= trials.T_END + 1e-9
    ax.plot(y[paper], x[paper], color="C0", lw=1.8, label="track of G, T = 0 ... 40 (the paper's run)")
    if np.any(~paper):
        ax.plot(y[~paper], x[~paper], color="C0", lw=1.2, ls="--",
                label="continued (inputs held) to 180° for the tactical diameter")
    xc, yc, r = g["circle"]
    x0, y0, p0 = g["origin"]
    dims, t_labels, markers = [], [], [(y0, x0, "the T = 15 star"), (yc, xc, "the D_C circle's centre")]
    # the ship to scale, every 5 T, but only once it has moved a ship length from the last one drawn
    ox, oy = _outline(length, beam)
    last = None
    for tm in np.arange(0.0, T[-1] + 0.05, 5.0):
        i = int(np.argmin(np.abs(T - tm)))
        if last is not None and np.hypot(x[i] - x[last], y[i] - y[last]) < 1.2:
            continue
        last = i
        c, s = np.cos(psi[i]), np.sin(psi[i])
        north, east = x[i] + (ox * c - oy * s) / length, y[i] + (ox * s + oy * c) / length
        ax.fill(east, north, facecolor="0.85", edgecolor="0.25", lw=0.7, zorder=3, gid="ship")
        # the label outside the turn (away from the D_C circle's centre), turned or moved out
        # where an indicator's label or arrow is in the way
        d0 = np.arctan2(x[i] - xc, y[i] - yc)
        text = ax.text(y[i], x[i], f"T = {tm:.0f}", fontsize=7.5, ha="center", va="center", color="0.25", zorder=4)
        t_labels.append((text, [(y[i] + dist * np.cos(d0 + da), x[i] + dist * np.sin(d0 + da))
                                for dist in (0.7, 0.9, 1.15) for da in (0.0, 0.35, -0.35, 0.7, -0.7)]))
    ax.plot(y0, x0, marker="*", ms=13, color="C3", zorder=5, label="T = 15: bow thruster on (origin of the indicators)")
    # the initial course through the T = 15 point
    ahead = np.array([-1.0, 9.0])
    ax.plot(y0 + ahead * np.sin(p0), x0 + ahead * np.cos(p0), color="0.4", lw=0.8, ls="-.", label="initial course")
    ang = np.linspace(0, 2 * np.pi, 361)
    ax.plot(yc + r * np.sin(ang), xc + r * np.cos(ang), color="C2", lw=1.0, ls=":",
            label=f"D_C circle (least squares, {trials.T_FIT[0]:.0f} <= T <= {trials.T_FIT[1]:.0f})")
    ax.plot(yc, xc, marker="+", color="C2", ms=9)
    # D_C as the circle's vertical diameter, its label beside it (either side, low or high)
    lab = _dimension(ax, (yc, xc - r), (yc, xc + r), f"D_C = {2 * r:.2f} L", "C2", "D_C")
    dims.append((lab, [(yc + sx, xc + f * r, ha) for f in (-0.45, -0.7, 0.45, -0.25)
                       for sx, ha in ((0.12, "left"), (-0.12, "right"))]))
    # advance, transfer (at 90 deg) and tactical diameter (at 180 deg), for a course along X1
    x90, y90, t90 = g["p90"]
    if np.isfinite(x90):
        ax.plot(y90, x90, "o", color="C1", ms=5, zorder=5)
        markers.append((y90, x90, "the 90° point"))
        lab = _dimension(ax, (y0 - 0.6, x0), (y0 - 0.6, x90), f"advance\n{x90 - x0:.2f} L", "C1", "advance")
        mid = (x0 + x90) / 2
        dims.append((lab, [(y0 - 0.75, mid + dx, "right") for dx in (0.0, -0.5, 0.5, -1.0, 1.0)]))
        lab = _dimension(ax, (y0, x90), (y90, x90), f"transfer {y90 - y0:.2f} L\n(90°, T = {t90:.1f})", "C1", "transfer")
        dims.append((lab, [((y0 + y90) / 2 + sx, x90 + dx) for dx in (0.4, -0.4, 0.7, -0.7)
                           for sx in (0.0, -0.4, 0.4)]))
    x18, y18, t18 = g["p180"]
    if np.isfinite(x18):
        ax.plot(y18, x18, "o", color="C4", ms=5, zorder=5)
        markers.append((y18, x18, "the 180° point"))
        lab = _dimension(ax, (y0, x18), (y18, x18), f"tactical\ndiameter {y18 - y0:.2f} L\n(180°, T = {t18:.1f})",
                         "C4", "tactical")
        dims.append((lab, [(y0 + f * (y18 - y0), x18 + dx) for dx in (-0.5, 0.5, -0.8, 0.8, -1.1, 1.1)
                           for f in (0.5, 0.3, 0.7, 0.25, 0.75, 0.2, 0.8)]))
    p_thr, _ = thruster_rating(sv, k_tr)
    ax.set_title(f"K_TR = {k_tr:.2f}: bow thruster {p_thr / 1e3:.0f} kW", fontsize=10)
    return dims + t_labels, markers


def _place_labels(ax, pending, markers, g, r):
    """Places the panel's labels (fig_layout.place) clear of each other, of the dimension arrows
    (but for its own: a dimension label's white box may sit on its arrow), the ships, the marked
    points and the track."""
    fixed = [(a.get_gid(), a.arrow_patch.get_window_extent(r)) for a in ax.texts
             if getattr(a, "arrow_patch", None) is not None]
    fixed += [(None, p.get_window_extent(r)) for p in ax.patches if p.get_gid() == "ship"]
    fixed += [(None, fig_layout.point_box(ax, e, n, r, half=6.0)) for e, n, _ in markers]
    step = max(1, len(g["T"]) // 300)
    fixed += [(None, fig_layout.point_box(ax, e, n, r, half=2.0)) for e, n in zip(g["y"][::step], g["x"][::step])]
    placed = []
    for text, candidates in pending:
        gid = text.get_gid()
        obstacles = [b for owner, b in fixed if not (gid and owner == gid)] + placed
        fig_layout.place(ax, text, candidates, obstacles, r, step=0.2)
        placed.append(obstacles[-1])


def draw_figure6(runs, sv: dict):
    """Fig. 6 as two panels (K_TR 0.15, 0.20; or the K_TR run when neither is); returns (figure,
    the K_TR drawn, the marked points (axes, east, north, name) for the tests)."""
    matplotlib, plt = _plt()
    chosen = [(k, r) for k, r in runs if any(abs(k - f) < 1e-9 for f in FIG6_KTR)] or list(runs)[:2]
    length, beam = sv["ship.L"], sv["ship.B"]
    fig, axs = plt.subplots(1, len(chosen), figsize=(6.5 * len(chosen), 8.2), squeeze=False)
    geos = [_trim(_geometry(res, length)) for _, res in chosen]
    lo_e = min(min(np.min(g["y"]), g["circle"][1] - g["circle"][2]) for g in geos) - 2.0
    hi_e = max(max(np.max(g["y"]), g["circle"][1] + g["circle"][2]) for g in geos) + 1.0
    lo_n = min(np.min(g["x"]) for g in geos) - 0.8
    hi_n = max(max(np.max(g["x"]), g["circle"][0] + g["circle"][2]) for g in geos) + 1.0
    panels = []
    for ax, (k, _), g, letter in zip(axs[0], chosen, geos, "abcdef"):
        panels.append(_fig6_panel(ax, g, k, sv, length, beam))
        ax.set_title(f"({letter}) " + ax.get_title(), fontsize=10)
        ax.set_xlim(lo_e, hi_e)
        ax.set_ylim(lo_n, hi_n)
        ax.set_aspect("equal")
        ax.xaxis.set_major_locator(matplotlib.ticker.MultipleLocator(1.0))
        ax.yaxis.set_major_locator(matplotlib.ticker.MultipleLocator(1.0))
        ax.grid(True, lw=0.4, color="0.8")
        ax.set_xlabel("Y1 / L  (east; grid = one ship length L = %.1f m)" % length)
        ax.set_ylabel("X1 / L  (north = the initial course)")
    handles, labels = axs[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=3, fontsize=8.5, frameon=False)
    fig.suptitle("Fig. 6 - tracks of the paper's maneuver: 0.3 v0 ahead, bow thruster to starboard at T = 15 "
                 f"(T = t v0 / L, L/v0 = {length / sv['ship.v0']:.2f} s)", fontsize=11)
    fig.tight_layout(rect=(0, 0.07, 1, 0.96))
    r = fig_layout.renderer(fig)
    marked = []
    for ax, (pending, markers), g in zip(axs[0], panels, geos):
        _place_labels(ax, pending, markers, g, r)
        marked += [(ax, e, n, name) for e, n, name in markers]
    return fig, [k for k, _ in chosen], marked


def figure6(runs, sv: dict, path: str) -> list[float]:
    """Fig. 6 written to `path`; returns the K_TR drawn."""
    _, plt = _plt()
    fig, drawn, _ = draw_figure6(runs, sv)
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return drawn


def _limit(ax, y, text, color="C3", ls="--"):
    ax.axhline(y, color=color, ls=ls, lw=0.9)
    ax.annotate(text, xy=(1.0, y), xycoords=("axes fraction", "data"), xytext=(3, 0), textcoords="offset points",
                fontsize=7.5, color=color, va="center", ha="left")


def _base_of(si, pu):
    """The base (SI per unit) of an SI output and its per-unit twin, read where the quantity is
    above 5 % of its base (NaN where it never is)."""
    k = np.nonzero(pu > 0.05)[0]
    return float(si[k[0]] / pu[k[0]]) if len(k) else float("nan")


def _bases(sv: dict, res, k_tr: float) -> dict:
    """The per-unit bases in SI, for the labels."""
    p_thr, n0 = thruster_rating(sv, k_tr)
    return {
        "M_D": sv["genset.P_rated"] / sv["genset.omega_rated"],
        "I_G": sv["genset.S_rated"] / (np.sqrt(3.0) * sv["genset.U_rated"]),
        "M_M": sv["propulsionMotor.P_rated"] / sv["propulsionMotor.omega_rated"],
        "w_M": sv["propulsionMotor.omega_rated"] * 30 / np.pi,
        "I_M": _base_of(res["propulsion[1].I"], res["propulsion[1].I_pu"]),
        "I_Th": _base_of(res["bowThruster.I"], res["bowThruster.I_pu"]),
        "P_Th": p_thr, "n_Th": 60 * n0, "M_Th": p_thr / (2 * np.pi * n0),
    }


def _zoom(ax, T, curves, window, bounds, title):
    """An inset at `bounds` (axes fraction) with `curves` ((values, style) pairs) over the window
    T0 ... T1 on their own y-scale, so that a transient flat at the panel's scale can be read."""
    ins = ax.inset_axes(bounds)
    z = (T >= window[0]) & (T <= window[1])
    lo, hi = [], []
    for (vals, kw) in curves:
        ins.plot(T[z], vals[z], **kw)
        lo.append(np.min(vals[z]))
        hi.append(np.max(vals[z]))
    pad = 0.08 * max(max(hi) - min(lo), 1e-9)
    ins.set_ylim(min(lo) - pad, max(hi) + pad)
    ins.set_xlim(*window)
    ins.set_title(title, fontsize=8)
    ins.tick_params(labelsize=7)
    ins.grid(True, lw=0.4)
    return ins


def _room_above(ax, values, share=0.58):
    """Y-limits that keep `values` (data and limit lines) in the lower `share` of the panel, the
    rest left for a zoom inset."""
    lo, hi = float(np.min(values)), float(np.max(values))
    lo -= 0.04 * (hi - lo)
    ax.set_ylim(lo, lo + (hi - lo) / share)
    ax.set_yticks([t for t in ax.get_yticks() if lo <= t <= hi + 1e-9])  # none beside the zoom


def figure7(res, sv: dict, limits: dict, k_tr: float, n_online: int, path: str) -> None:
    """Fig. 7 written to `path` (draw_figure7)."""
    _, plt = _plt()
    fig = draw_figure7(res, sv, limits, k_tr, n_online)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def _fig7_set(ax_a, ax_i, c):
    """(a) the set: its torques (equal in steady state, apart while the set accelerates: a zoom) and,
    below, its current in amperes."""
    T, res, b, sv, limits = c.T, c.res, c.b, c.sv, c.limits
    ax = ax_a
    m_d, m_g = res["genset[1].M_D_pu"], res["genset[1].M_G_pu"]
    ax.plot(T, m_d, color="C0", lw=2.2, label="M_D engine torque")
    ax.plot(T, m_g, color="C1", ls="--", label="M_G generator torque")
    _limit(ax, limits["genset.xi_max"], f"rack limit {limits['genset.xi_max']:.2f} M_r", color="C1")
    ax.set_ylim(0.0, 1.05 * limits["genset.xi_max"] + 0.05)
    _zoom(ax, T, [(m_d, dict(color="C0", lw=1.6)), (m_g, dict(color="C1", ls="--", lw=1.0))], (14.5, 18.5),
          [0.42, 0.4, 0.56, 0.44], "start: M_D - M_G accelerates the set")
    ax.set_title("(a) generator set 1" + (" (both sets share the load equally)" if c.n_online > 1 else "")
                 + ": torques (equal in steady state)", loc="left", fontsize=10)
    ax.set_ylabel(f"per unit of\n{b['M_D'] / 1e3:.1f} kN·m")
    ax.legend(loc="center left", fontsize=8, frameon=False)
    ax.tick_params(labelbottom=False)
    ax = ax_i
    ax.plot(T, res["genset[1].I_pu"] * b["I_G"], color="C2", label="I_G stator current")
    _limit(ax, limits["protection.I1_pu"] * b["I_G"],
           f"I> {limits['protection.I1_pu']:.2f} I_r = {limits['protection.I1_pu'] * b['I_G']:.0f} A")
    ax.set_ylim(0.0, 1.1 * limits["protection.I1_pu"] * b["I_G"])
    ax.set_ylabel(f"A (I_r = {b['I_G']:.0f} A)")
    ax.legend(loc="center left", fontsize=8, frameon=False)
    ax.grid(True, lw=0.4, color="0.85")
    ax.axvline(trials.T_THRUSTER, color="0.5", lw=0.8, ls="-.")


def _fig7_propulsion(ax, c):
    """(b) propulsion motor 1 with its converter's limit and trip."""
    T, res, b, sv, limits = c.T, c.res, c.b, c.sv, c.limits
    ax.plot(T, res["propulsion[1].I_pu"], label="I_M current")
    ax.plot(T, res["propulsion[1].M_pu"], label="M_M torque")
    ax.plot(T, res["propulsion[1].omega_pu"], label="ω_M speed")
    _limit(ax, limits["converter.I_lim"], f"current limit {limits['converter.I_lim']:.2f}", color="C1")
    _limit(ax, limits["protection.conv_I_pu"], f"converter trip {limits['protection.conv_I_pu']:.2f}")
    ax.set_title("(b) propulsion motor 1 (motor 2 identical)", loc="left", fontsize=10)
    ax.set_ylabel(f"per unit: I on {b['I_M']:.0f} A, M on {b['M_M'] / 1e3:.1f} kN·m,\nω on {b['w_M']:.1f} rpm")


def _fig7_thruster(ax, c):
    """(c) the bow thruster motor, its start in an inset."""
    T, res, b, sv, limits = c.T, c.res, c.b, c.sv, c.limits
    ax.plot(T, res["bowThruster.I_pu"], label="I_Th current")
    ax.plot(T, res["bowThruster.M_pu"], label="M_Th torque")
    ax.plot(T, res["bowThruster.omega_pu"], label="ω_Th speed")
    _limit(ax, 1.0, "rated", color="0.4", ls=":")
    i_peak = float(res["bowThruster.I_max_pu"][-1])
    ax.set_title(f"(c) bow thruster motor, {b['P_Th'] / 1e3:.0f} kW (K_TR = {c.k_tr:.2f}); "
                 f"peak current {i_peak:.2f} I_r = {i_peak * b['I_Th']:.0f} A", loc="left", fontsize=10)
    ax.set_ylabel(f"per unit: I on {b['I_Th']:.0f} A, M on {b['M_Th'] / 1e3:.2f} kN·m,\nω on {b['n_Th']:.0f} rpm")
    # over T > 22, where the curves lie below 1.1
    _zoom(ax, T, [(res[n], dict(lw=1.0)) for n in ("bowThruster.I_pu", "bowThruster.M_pu", "bowThruster.omega_pu")],
          (14.0, 18.0), [0.56, 0.42, 0.4, 0.52], "start, T 14 ... 18")


def _fig7_voltage(ax, c):
    """(d) the bus voltage against the class limits and relays, and a zoom on its own scale."""
    T, res, b, sv, limits = c.T, c.res, c.b, c.sv, c.limits
    # (d), (e): the supply against the class limits, and a zoom on its own scale
    u = res["bus.U_pu"]
    ax.plot(T, u, color="C0", label="U bus voltage")
    u_lines = [1 - limits["quality.U_dip_limit"], 1 + limits["quality.U_rise_limit"], limits["protection.U_under_pu"],
               1 - limits["quality.U_band_low"], 1 + limits["quality.U_band_high"]]
    _limit(ax, u_lines[0], f"class dip -{100 * limits['quality.U_dip_limit']:.0f} %")
    _limit(ax, u_lines[1], f"class rise +{100 * limits['quality.U_rise_limit']:.0f} %")
    _limit(ax, u_lines[2], f"U< relay {limits['protection.U_under_pu']:.2f}", color="C1")
    _limit(ax, u_lines[3], f"tolerance -{100 * limits['quality.U_band_low']:.0f} %", "0.4", ":")
    _limit(ax, u_lines[4], f"tolerance +{100 * limits['quality.U_band_high']:.0f} %", "0.4", ":")
    _room_above(ax, np.concatenate([u, u_lines]))
    w = (T >= 14.0) & (T <= 20.0)
    _zoom(ax, T, [(u, dict(color="C0", lw=1.0))], (14.0, 20.0), [0.06, 0.7, 0.9, 0.23],
          f"zoom, T 14 ... 20: {np.min(u[w]):.3f} ... {np.max(u[w]):.3f} U_r "
          f"(dip {100 * (1 - np.min(u[w])):.1f} %, rise {100 * (np.max(u[w]) - 1):.1f} %)")
    ax.set_title("(d) bus voltage", loc="left", fontsize=10)
    ax.set_ylabel(f"per unit of {sv['genset.U_rated']:.0f} V")


def _fig7_frequency(ax, c):
    """(e) the bus frequency against the class limits and relays, and a zoom on its own scale."""
    T, res, b, sv, limits = c.T, c.res, c.b, c.sv, c.limits
    f_r, w = c.f_r, (T >= 14.0) & (T <= 20.0)
    f = res["bus.f"]
    ax.plot(T, f, color="C0", label="f bus frequency")
    f_class, f_under = f_r * (1 - limits["quality.f_dev_limit"]), f_r * limits["protection.f_under_pu"]
    f_lines = [f_class, f_under, f_r * limits["protection.f_over_pu"], f_r * (1 - limits["quality.f_band"]),
               f_r * (1 + limits["quality.f_band"])]
    if abs(f_class - f_under) < 1e-9:
        _limit(ax, f_class, f"class -{100 * limits['quality.f_dev_limit']:.0f} % = f< relay {f_under:.1f} Hz")
    else:
        _limit(ax, f_class, f"class -{100 * limits['quality.f_dev_limit']:.0f} %")
        _limit(ax, f_under, f"f< relay {f_under:.1f} Hz", "C1")
    _limit(ax, f_lines[2], f"f> relay {f_lines[2]:.1f} Hz", "C1")
    _limit(ax, f_lines[3], f"tolerance -{100 * limits['quality.f_band']:.0f} %", "0.4", ":")
    _limit(ax, f_lines[4], f"tolerance +{100 * limits['quality.f_band']:.0f} %", "0.4", ":")
    _room_above(ax, np.concatenate([f, f_lines]))
    _zoom(ax, T, [(f, dict(color="C0", lw=1.0))], (14.0, 20.0), [0.06, 0.7, 0.9, 0.23],
          f"zoom, T 14 ... 20: {np.min(f[w]):.2f} ... {np.max(f[w]):.2f} Hz "
          f"({np.min(f[w]) - f_r:+.2f} / {np.max(f[w]) - f_r:+.2f} Hz)")
    ax.set_title("(e) bus frequency", loc="left", fontsize=10)
    ax.set_ylabel("Hz")


def _fig7_vessel(ax, c):
    """(f) the vessel's speeds and yaw rate."""
    T, res, b, sv, limits = c.T, c.res, c.b, c.sv, c.limits
    v0, length = sv["ship.v0"], sv["ship.L"]
    ax.plot(T, res["ship.u"] / v0, label="v_x surge")
    ax.plot(T, res["ship.v"] / v0, label="v_y sway")
    ax.plot(T, res["ship.r"] * length / v0, label="Ω_Z yaw rate")
    ax.set_title("(f) vessel", loc="left", fontsize=10)
    ax.set_ylabel(f"per unit: v on v0 = {v0:.2f} m/s,\nΩ on v0/L = {v0 / length:.4f} rad/s")


def draw_figure7(res, sv: dict, limits: dict, k_tr: float, n_online: int):
    """Fig. 7: the mode indicators of one run (K_TR = k_tr), with bases and permissible limits;
    returns the figure."""
    _, plt = _plt()
    T = res["ship.T"]
    b = _bases(sv, res, k_tr)
    f_r = limits["genset.f_rated"]
    fig = plt.figure(figsize=(15, 15))
    gs = fig.add_gridspec(3, 2, height_ratios=(1.5, 1.0, 1.0))
    ga = gs[0, 0].subgridspec(2, 1, hspace=0.15, height_ratios=(1.15, 1.0))
    ax_a = fig.add_subplot(ga[0])
    ax_i = fig.add_subplot(ga[1], sharex=ax_a)
    axs = np.array([[ax_a, fig.add_subplot(gs[0, 1], sharex=ax_a)],
                    [fig.add_subplot(gs[1, 0], sharex=ax_a), fig.add_subplot(gs[1, 1], sharex=ax_a)],
                    [fig.add_subplot(gs[2, 0], sharex=ax_a), fig.add_subplot(gs[2, 1], sharex=ax_a)]])
    c = SimpleNamespace(T=T, res=res, b=b, sv=sv, limits=limits, k_tr=k_tr, n_online=n_online, f_r=f_r)
    _fig7_set(ax_a, ax_i, c)
    _fig7_propulsion(axs[1, 0], c)
    _fig7_thruster(axs[2, 0], c)
    _fig7_voltage(axs[0, 1], c)
    _fig7_frequency(axs[1, 1], c)
    _fig7_vessel(axs[2, 1], c)
    length, v0 = sv["ship.L"], sv["ship.v0"]
    for ax in axs.flat:
        ax.grid(True, lw=0.4, color="0.85")
        ax.axvline(trials.T_THRUSTER, color="0.5", lw=0.8, ls="-.")
        if ax is not ax_a:
            ax.legend(loc="lower left", bbox_to_anchor=(0.0, 1.07), ncol=3, fontsize=8, frameon=False,
                      borderaxespad=0.0)
    for ax in axs[2]:
        ax.set_xlabel(f"T = t v0 / L  (L/v0 = {length / v0:.2f} s); thruster on at T = {trials.T_THRUSTER:.0f}")
    fig.suptitle(f"Fig. 7 - mode indicators of the propulsion complex entering the turn, K_TR = {k_tr:.2f}, "
                 f"{n_online} generator set(s) on the bus (sampled every {float(np.median(np.diff(res['time']))):.2f} s; "
                 "limits dashed, tolerance band dotted)", fontsize=11)
    fig.tight_layout(rect=(0, 0, 0.93, 0.97), h_pad=3.0, w_pad=6.0)
    return fig
