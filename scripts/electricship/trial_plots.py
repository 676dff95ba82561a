"""Figures of one standard trial (scripts/electricship/run_trial.py): the track with ship outlines and the
indicators drawn on it (a zig-zag's in its initial course's frame, stretched across, with its
overshoots marked), and the time histories (heading and azimuth with the zig-zag's switching
levels and overshoots, or a crash stop's shaft speeds; speeds; the generator's current against its
I> relay and the motors' against their converters' trip; bus voltage and frequency with the
relays' settings; a crash stop's powers with the reverse-power relay). Every limit line lies
inside its panel's range; the legends stand beside the panels, off the data."""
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


def _save(fig, path):
    """Writes the figure to `path` and releases it; with path None returns it (the tests read it)."""
    if path is None:
        return fig
    import matplotlib.pyplot as plt

    fig.savefig(path, dpi=110)
    plt.close(fig)
    return None


def _legend_outside(ax, **kw):
    """The legend to the right of the axes, where it covers no data."""
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0, fontsize=8, **kw)


def _course_frame(res, t_start: float, length: float):
    """The track from the sample at t_start in its initial-course frame, in ship lengths: (index of
    t_start, along, across (+ starboard), heading change (rad))."""
    x, y, psi, t = (np.asarray(res[n], float) for n in ("ship.x", "ship.y", "ship.psi", "time"))
    i0 = int(np.searchsorted(t, t_start - 1e-9))
    c, s = math.cos(psi[i0]), math.sin(psi[i0])
    along = ((x - x[i0]) * c + (y - y[i0]) * s) / length
    across = (-(x - x[i0]) * s + (y - y[i0]) * c) / length
    return i0, along, across, psi - psi[i0]


def _first(cond, start: int = 0):
    idx = np.nonzero(cond[start:])[0]
    return start + int(idx[0]) if len(idx) else None


def zigzag_extremes(res, trial) -> list[int]:
    """The samples of the zig-zag's first and second overshoot (the heading change's extremes
    after the first crossing of the switching level and after the crossing of the opposite one,
    as standard_trials.zigzag_from_track measures them); fewer where not reached."""
    i0, _, _, d = _course_frame(res, trial.t_start, 1.0)
    h = math.radians(trial.info["angle_deg"])
    d = trial.info.get("sign", 1.0) * d
    out = []
    i1 = _first(d >= h, i0)
    if i1 is None:
        return out
    i2 = _first(d <= -h, i1)
    end1 = i2 if i2 is not None else len(d)
    out.append(i1 + int(np.argmax(d[i1:end1])))
    if i2 is not None:
        i3 = _first(d >= h, i2)
        out.append(i2 + int(np.argmin(d[i2:i3 if i3 is not None else len(d)])))
    return out


def _outlines(ax, res, length: float, beam: float, n_out: int):
    x, y, psi = res["ship.x"], res["ship.y"], res["ship.psi"]
    ox, oy = _outline(length, beam)
    for i in np.linspace(0, len(x) - 1, n_out).astype(int):
        cs, sn = math.cos(psi[i]), math.sin(psi[i])
        north, east = x[i] + ox * cs - oy * sn, y[i] + ox * sn + oy * cs
        ax.fill(east / length, north / length, facecolor="none", edgecolor="0.3", linewidth=0.8)


def zigzag_track(trial, res, length: float, ind: dict, path: str) -> None:
    """The zig-zag's track in its initial-course frame, along the course to the right and across
    it on a stretched scale (a strip 30 L long and 1 L wide), the two overshoots marked."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    i0, along, across, d = _course_frame(res, trial.t_start, length)
    first = int(np.searchsorted(res["time"], trial.t_start - 40.0))
    fig, ax = plt.subplots(figsize=(13, 4.8))
    ax.plot(along[first:], across[first:], color="C0",
            label="track of midship (MMG hull)" if trial.info.get("steer") == "rudder" else "track of G")
    ax.plot([0.0], [0.0], "ko", label=f"maneuver.start, t = {trial.t_start:.0f} s")
    for k, (i, key) in enumerate(zip(zigzag_extremes(res, trial), ("overshoot1_deg", "overshoot2_deg"))):
        value = ind.get(key)
        if value is None:
            continue
        ax.plot([along[i]], [across[i]], "v" if k == 0 else "^", color="C3", ms=8,
                label=f"{'first' if k == 0 else 'second'} overshoot {value:.2f} deg "
                      f"(heading change {abs(math.degrees(d[i])):.2f} deg at t = {res['time'][i]:.0f} s)")
    span = max(float(np.ptp(across[first:])), 1e-3)
    ax.set_ylim(float(np.min(across[first:])) - 0.15 * span, float(np.max(across[first:])) + 0.15 * span)
    ax.grid(True, linewidth=0.5)
    ax.set_xlabel(f"along the initial course, L (L = {length:.1f} m)")
    ax.set_ylabel("across, L (+ starboard;\nstretched about 10 x)")
    ax.set_title(f"{trial.title}\ntrack from t = {res['time'][first]:.0f} s in the initial course's frame")
    _legend_outside(ax)
    fig.tight_layout()
    # the across scale's stretch against the along scale, as laid out (pixels per L)
    box = ax.get_window_extent()
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    ax.set_ylabel(f"across, L (+ starboard;\nstretched {box.height / (y1 - y0) / (box.width / (x1 - x0)):.0f} x)")
    return _save(fig, path)


def track_figure(trial, res, md, length: float, ind: dict, path: str) -> None:
    if trial.name == "zigzag":
        return zigzag_track(trial, res, length, ind, path)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    # the beam as the initialized FMU has it (a vessel preset changes it from its start value)
    beam = float(res["ship.B"][-1]) if "ship.B" in res.dtype.names else _start(md, "ship.B", 0.25 * length)
    i0, along, across, dpsi = _course_frame(res, trial.t_start, length)
    # from 40 s before maneuver.start: the approach is a straight line
    first = int(np.searchsorted(res["time"], trial.t_start - 40.0))
    part = res[first:]
    x, y, t = part["ship.x"], part["ship.y"], part["time"]
    fig, ax = plt.subplots(figsize=(10.5, 8))
    ax.plot(y / length, x / length, color="C0",
            label="track of midship (MMG hull)" if trial.info.get("steer") == "rudder" else "track of G")
    n_out = 12
    _outlines(ax, part, length, beam, n_out)
    x0, y0, p0 = res["ship.x"][i0] / length, res["ship.y"][i0] / length, res["ship.psi"][i0]
    ax.plot([y0], [x0], "ko", label=f"maneuver.start, t = {trial.t_start:.0f} s")
    # indicators drawn in the initial-course frame: along (cos, sin), across (-sin, cos) in (north, east)
    c, s = math.cos(p0), math.sin(p0)
    side = 1.0 if dpsi[-1] >= 0 else -1.0

    def pt(a, b):  # along a, across b (L) -> (east, north)
        return y0 + a * s + b * c, x0 + a * c - b * s

    def at_turn(angle):  # along the course where the heading has changed by `angle` (L), or None
        i = _first(np.abs(dpsi) >= angle, i0)
        return None if i is None else float(along[i])

    if ind.get("advance_L") is not None and "advance_L" in trial.keys:
        a, tr = ind["advance_L"], ind["transfer_L"] * side
        e1, n1 = pt(a, 0.0)
        e2, n2 = pt(a, tr)
        ax.plot([y0, e1], [x0, n1], "r--", label=f"advance {ind['advance_L']:.2f} L (IMO <= 4.5 L)")
        ax.plot([e1, e2], [n1, n2], "m--", label=f"transfer {ind['transfer_L']:.2f} L")
    a180 = at_turn(math.pi)
    if ind.get("tactical_diameter_L") is not None and "tactical_diameter_L" in trial.keys and a180 is not None:
        # across the initial course where the heading has turned 180 deg, from the course line
        e3, n3 = pt(a180, 0.0)
        e4, n4 = pt(a180, ind["tactical_diameter_L"] * side)
        ax.plot([e3, e4], [n3, n4], "g--", label=f"tactical diameter {ind['tactical_diameter_L']:.2f} L at 180° "
                                                 f"(IMO <= 5 L)")
        ax.plot([e4], [n4], "go", ms=5)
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
    _legend_outside(ax)
    fig.tight_layout()
    return _save(fig, path)


def _limit(ax, y, text, color="r", ls="--"):
    """A limit line at y, kept inside the panel's y-range, and named in the legend."""
    ax.axhline(y, color=color, linewidth=0.8, linestyle=ls, label=text)
    lo, hi = ax.get_ylim()
    pad = 0.05 * (hi - lo)
    ax.set_ylim(min(lo, y - pad), max(hi, y + pad))


def _heading_panel(ax, trial, res, ind):
    t = res["time"]
    ax.plot(t, np.degrees(res["ship.psi"] - res["ship.psi"][0]), label="heading change (deg)")
    if trial.info.get("steer") == "rudder" and "maneuver.rudder_cmd" in res.dtype.names:
        ax.plot(t, np.degrees(res["maneuver.rudder_cmd"]), "--", label="rudder set-point in force (deg)")
        ax.plot(t, np.degrees(res["rudder.angle"]), ":", label="rudder angle (deg, 2.32 deg/s gear)")
    else:
        ax.plot(t, np.degrees(res["maneuver.azimuth_cmd"]), "--", label="azimuth set-point in force (deg)")
        ax.plot(t, np.degrees(res["propulsion[1].azimuth"]), ":", label="pod 1 azimuth (deg)")
    if trial.name == "zigzag":
        h = trial.info["angle_deg"]
        ax.axhline(h, color="0.5", linewidth=0.7, label=f"switching levels +/-{h:g} deg")
        ax.axhline(-h, color="0.5", linewidth=0.7)
        d = np.degrees(res["ship.psi"] - res["ship.psi"][0])
        for k, (i, key) in enumerate(zip(zigzag_extremes(res, trial), ("overshoot1_deg", "overshoot2_deg"))):
            if ind.get(key) is not None:
                ax.plot([t[i]], [d[i]], "v" if d[i] > 0 else "^", color="C3", ms=8,
                        label=f"{'first' if k == 0 else 'second'} overshoot {ind[key]:.2f} deg")
    ax.set_ylabel("deg")


def _shaft_panel(ax, res, md):
    """The crash stop's first panel (its heading does not change): the shafts' speeds, ahead to astern."""
    t = res["time"]
    w_r = float(res["propulsionMotor.omega_rated"][0]) if "propulsionMotor.omega_rated" in res.dtype.names \
        else _start(md, "propulsionMotor.omega_rated", float("nan"))
    for n, lab in (("propulsion[1].omega_pu", "propulsion motor 1"), ("propulsion[2].omega_pu", "propulsion motor 2")):
        if n in res.dtype.names:
            ax.plot(t, res[n], "--" if "2" in n else "-", label=f"{lab} speed")
    ax.axhline(0.0, color="k", linewidth=0.5)
    ax.set_ylabel(f"per unit of {w_r * 30 / math.pi:.0f} rpm")
    turned = float(np.max(np.abs(np.degrees(res["ship.psi"] - res["ship.psi"][0]))))
    ax.set_title(f"shaft speeds, ahead to astern (the heading changes by at most {turned:.1g} deg)", fontsize=9)


def _currents(ax, res, md, names, relay):
    t = res["time"]
    for n, lab in names:
        if n in res.dtype.names and np.max(np.abs(res[n])) > 0:
            ax.plot(t, res[n], "--" if "[2]" in n else "-", label=lab)  # motor 2 dashed: often equal to 1
    name, text = relay
    v = _start(md, name, None)
    if v:
        _limit(ax, v, text.format(v=v))


def time_figure(trial, res, md, length: float, ind: dict, path: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = res["time"]
    crash = trial.name == "crash-stop" and "propulsion[1].P_brake" in res.dtype.names
    n = 6 if crash else 5
    fig, axs = plt.subplots(n, 1, figsize=(12, 2.7 * n + 1), sharex=True)
    if trial.name == "crash-stop":
        _shaft_panel(axs[0], res, md)
    else:
        _heading_panel(axs[0], trial, res, ind)
    ax = axs[1]
    ax.plot(t, res["ship.u"], label="surge u (m/s)")
    ax.plot(t, res["ship.v"], label="sway v (m/s, + starboard)")
    ax.plot(t, np.degrees(res["ship.r"]) * 10, label="yaw rate x10 (deg/s)")
    ax.set_ylabel("m/s, deg/s")
    # the generator's current against its I> relay, the motors' against their converters' trip
    _currents(axs[2], res, md, (("genset[1].I_pu", "generator set 1 I_G"),), ("protection.I1_pu", "generator relay I> {v:g} I_r"))
    axs[2].set_ylabel("generator current,\nper unit of its I_r")
    _currents(axs[3], res, md, (("propulsion[1].I_pu", "propulsion motor 1"), ("propulsion[2].I_pu", "propulsion motor 2"),
                                ("bowThruster.I_pu", "bow thruster motor"), ("sternThruster.I_pu", "stern thruster motor")),
              ("protection.conv_I_pu", "propulsion converters' trip {v:g} I_r"))
    axs[3].set_ylabel("motor currents,\nper unit of each I_r")
    ax = axs[4]
    f_r = _start(md, "genset.f_rated", 50.0)
    ax.plot(t, res["bus.U_pu"], label="bus voltage (pu of U_r)")
    ax.plot(t, res["bus.f"] / f_r, label=f"bus frequency (pu of {f_r:g} Hz)")
    for n, lab, color in (("protection.U_under_pu", "U<", "C0"), ("protection.U_over_pu", "U>", "C0"),
                          ("protection.f_under_pu", "f<", "C1"), ("protection.f_over_pu", "f>", "C1")):
        v = _start(md, n, None)
        if v:
            _limit(ax, v, f"relay {lab} {v:g}", color=color, ls=":")
    ax.set_ylabel("per unit")
    if crash:
        ax = axs[5]
        p_r = float(res["protection.P_rated"][0]) if "protection.P_rated" in res.dtype.names \
            else _start(md, "genset.P_rated", float("nan"))
        ax.plot(t, res["genset[1].P"] / 1e3, label="generator set 1 power (kW)")
        ax.plot(t, res["propulsion[1].P_brake"] / 1e3, label="braking resistor 1 (kW)")
        ax.plot(t, res["propulsion[1].P_in"] / 1e3, ":", label="converter 1 input (kW)")
        ax.axhline(0.0, color="k", linewidth=0.5)
        p_rev = _start(md, "protection.P_rev_pu", None)
        if p_rev:
            _limit(ax, -p_rev * p_r / 1e3, f"reverse-power relay -{p_rev:g} P_r = {-p_rev * p_r / 1e3:.0f} kW")
        ax.set_ylabel("kW")
    axs[-1].set_xlabel("time t (s)")
    for ax in axs:
        ax.axvline(trial.t_start, color="k", linewidth=0.6)
        ax.grid(True, linewidth=0.5)
        _legend_outside(ax)
    fig.suptitle(f"{trial.title} - time histories (vertical line: maneuver.start)")
    fig.tight_layout(rect=(0, 0, 1, 0.975))
    return _save(fig, path)


def plot(trial, res, md, length: float, ind: dict, p1: str, p2: str) -> list[str]:
    """Draws the track figure to `p1` and the time histories to `p2` (scripts/run-trial names them by the run)."""
    track_figure(trial, res, md, length, ind, p1)
    time_figure(trial, res, md, length, ind, p2)
    return [p1, p2]
