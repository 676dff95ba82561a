"""Figures and CSV of one standard trial (scripts/electricship/run_trial.py): the track with ship outlines and the
indicators drawn on it, and the time histories (heading and azimuth with the zig-zag's switching
levels; speeds; currents; bus voltage and frequency with the relays' settings)."""
from __future__ import annotations

import math

if __name__ == "__main__":
    from electricship import venv_python

    venv_python.library_module(__doc__)

import numpy as np


def _outline(length: float, beam: float):
    """Waterline outline in body coordinates (x forward, y starboard), metres."""
    xs = np.array([0.5, 0.35, 0.1, -0.45, -0.5, -0.5, -0.45, 0.1, 0.35, 0.5]) * length
    ys = np.array([0.0, 0.45, 0.5, 0.5, 0.42, -0.42, -0.5, -0.5, -0.45, 0.0]) * beam
    return xs, ys


def _start(md, name, default):
    for v in md.modelVariables:
        if v.name == name and v.start is not None:
            return float(v.start)
    return default


def track_figure(trial, res, md, length: float, ind: dict, path: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    # the beam as the initialized FMU has it (a vessel preset changes it from its start value)
    beam = float(res["ship.B"][-1]) if "ship.B" in res.dtype.names else _start(md, "ship.B", 0.25 * length)
    # from 40 s before maneuver.start: the approach is a straight line
    res = res[int(np.searchsorted(res["time"], trial.t_start - 40.0)):]
    x, y, psi, t = res["ship.x"], res["ship.y"], res["ship.psi"], res["time"]
    fig, ax = plt.subplots(figsize=(8, 8))
    ax.plot(y / length, x / length, color="C0",
            label="track of midship (MMG hull)" if trial.info.get("steer") == "rudder" else "track of G")
    ox, oy = _outline(length, beam)
    n_out = 12
    for i in np.linspace(0, len(t) - 1, n_out).astype(int):
        cs, sn = math.cos(psi[i]), math.sin(psi[i])
        north, east = x[i] + ox * cs - oy * sn, y[i] + ox * sn + oy * cs
        ax.fill(east / length, north / length, facecolor="none", edgecolor="0.3", linewidth=0.8)
    i0 = int(np.searchsorted(t, trial.t_start - 1e-9))
    x0, y0, p0 = x[i0] / length, y[i0] / length, psi[i0]
    ax.plot([y0], [x0], "ko", label=f"maneuver.start, t = {trial.t_start:.0f} s")
    # indicators drawn in the initial-course frame: along (cos, sin), across (-sin, cos) in (north, east)
    c, s = math.cos(p0), math.sin(p0)
    side = 1.0 if psi[-1] >= p0 else -1.0

    def pt(a, b):  # along a, across b (L) -> (east, north)
        return y0 + a * s + b * c, x0 + a * c - b * s
    if ind.get("advance_L") is not None and "advance_L" in trial.keys:
        a, tr = ind["advance_L"], ind["transfer_L"] * side
        e1, n1 = pt(a, 0.0)
        e2, n2 = pt(a, tr)
        ax.plot([y0, e1], [x0, n1], "r--", label=f"advance {ind['advance_L']:.2f} L (IMO <= 4.5 L)")
        ax.plot([e1, e2], [n1, n2], "m--", label=f"transfer {ind['transfer_L']:.2f} L")
    if ind.get("tactical_diameter_L") is not None and "tactical_diameter_L" in trial.keys:
        e3, n3 = pt(0.0, ind["tactical_diameter_L"] * side)
        ax.plot([y0, e3], [x0, n3], "g--", label=f"tactical diameter {ind['tactical_diameter_L']:.2f} L (IMO <= 5 L)")
    if ind.get("head_reach_L") is not None and "head_reach_L" in trial.keys:
        e4, n4 = pt(ind["head_reach_L"], 0.0)
        e5, n5 = pt(ind["head_reach_L"], ind["lateral_deviation_L"])
        ax.plot([y0, e4], [x0, n4], "r--", label=f"head reach {ind['head_reach_L']:.2f} L (IMO <= 15 L)")
        ax.plot([e4, e5], [n4, n5], "m--", label=f"lateral deviation {ind['lateral_deviation_L']:.3f} L")
        ax.plot([e5], [n5], "rx", label=f"stopped, t = {trial.t_start + ind['stop_time_s']:.1f} s")
    if ind.get("turning_diameter_L") is not None and "turning_diameter_L" in trial.keys:
        ax.plot([], [], " ", label=f"steady turning diameter {ind['turning_diameter_L']:.2f} L")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, linewidth=0.5)
    ax.set_xlabel("Y1 / L, east (L = %.1f m)" % length)
    ax.set_ylabel("X1 / L, north")
    ax.set_title(f"{trial.title}\ntrack from t = {t[0]:.0f} s (ship outlines at {n_out} equal time steps)")
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def time_figure(trial, res, md, length: float, path: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = res["time"]
    crash = trial.name == "crash-stop" and "propulsion[1].P_brake" in res.dtype.names
    fig, axs = plt.subplots(5 if crash else 4, 1, figsize=(9, 15 if crash else 12), sharex=True)
    ax = axs[0]
    ax.plot(t, np.degrees(res["ship.psi"] - res["ship.psi"][0]), label="heading change (deg)")
    if trial.info.get("steer") == "rudder" and "maneuver.rudder_cmd" in res.dtype.names:
        ax.plot(t, np.degrees(res["maneuver.rudder_cmd"]), "--", label="rudder set-point in force (deg)")
        ax.plot(t, np.degrees(res["rudder.angle"]), ":", label="rudder angle (deg, 2.32 deg/s gear)")
    else:
        ax.plot(t, np.degrees(res["maneuver.azimuth_cmd"]), "--", label="azimuth set-point in force (deg)")
        ax.plot(t, np.degrees(res["propulsion[1].azimuth"]), ":", label="pod 1 azimuth (deg)")
    if trial.name == "zigzag":
        h = trial.info["angle_deg"]
        for lv in (h, -h):
            ax.axhline(lv, color="0.5", linewidth=0.7)
        ax.text(t[0], h, f" switching level +/-{h:g} deg", fontsize=8, va="bottom")
    ax.set_ylabel("deg")
    ax = axs[1]
    ax.plot(t, res["ship.u"], label="surge u (m/s)")
    ax.plot(t, res["ship.v"], label="sway v (m/s, + starboard)")
    ax.plot(t, np.degrees(res["ship.r"]) * 10, label="yaw rate x10 (deg/s)")
    ax.set_ylabel("m/s, deg/s")
    ax = axs[2]
    for n, lab in (("genset[1].I_pu", "generator I_G"), ("propulsion[1].I_pu", "prop. motor 1"),
                   ("propulsion[2].I_pu", "prop. motor 2"), ("bowThruster.I_pu", "bow thruster"),
                   ("sternThruster.I_pu", "stern thruster")):
        if n in res.dtype.names and np.max(np.abs(res[n])) > 0:
            ax.plot(t, res[n], label=lab)
    i1 = _start(md, "protection.I1_pu", None)
    if i1:
        ax.axhline(i1, color="r", linewidth=0.7, linestyle="--", label=f"generator relay I> {i1:g} I_r")
    ax.set_ylabel("current, per unit of rated")
    ax = axs[3]
    f_r = _start(md, "genset.f_rated", 50.0)
    ax.plot(t, res["bus.U_pu"], label="bus voltage (pu of U_r)")
    ax.plot(t, res["bus.f"] / f_r, label=f"bus frequency (pu of {f_r:g} Hz)")
    for n, lab in (("protection.U_under_pu", "U<"), ("protection.U_over_pu", "U>"),
                   ("protection.f_under_pu", "f<"), ("protection.f_over_pu", "f>")):
        v = _start(md, n, None)
        if v:
            ax.axhline(v, color="r", linewidth=0.6, linestyle=":")
            ax.text(t[-1], v, f" {lab} {v:g}", fontsize=7, va="center")
    ax.set_ylabel("per unit (relay settings dotted)")
    if crash:
        ax = axs[4]
        p_r = _start(md, "protection.P_rated", 1.0)
        ax.plot(t, res["genset[1].P"] / 1e3, label="generator set 1 power (kW)")
        ax.plot(t, res["propulsion[1].P_brake"] / 1e3, label="braking resistor 1 (kW)")
        ax.plot(t, res["propulsion[1].P_in"] / 1e3, ":", label="converter 1 input (kW)")
        p_rev = _start(md, "protection.P_rev_pu", None)
        if p_rev:
            ax.axhline(-p_rev * p_r / 1e3, color="r", linewidth=0.7, linestyle="--", label=f"reverse-power relay -{p_rev:g} P_r")
        ax.axhline(0.0, color="k", linewidth=0.5)
        ax.set_ylabel("kW")
    axs[-1].set_xlabel("time t (s)")
    for ax in axs:
        ax.axvline(trial.t_start, color="k", linewidth=0.6)
        ax.grid(True, linewidth=0.5)
        ax.legend(loc="upper right", fontsize=8)
    fig.suptitle(f"{trial.title} - time histories (vertical line: maneuver.start)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot(trial, res, md, length: float, ind: dict, p1: str, p2: str) -> list[str]:
    """Draws the track figure to `p1` and the time histories to `p2` (scripts/run-trial names them by the run)."""
    track_figure(trial, res, md, length, ind, p1)
    time_figure(trial, res, md, length, p2)
    return [p1, p2]
