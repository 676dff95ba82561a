"""The standard trials as input tables, their indicators measured from a sampled track, and the IMO
MSC.137(76) criteria (docs/model.md §16a).

Plain numpy; used by scripts/electricship/run_trial.py and the pytest suite. Conventions as scripts/electricship/trials.py:
earth frame x north, y east (m); heading psi (rad, unwrapped, + = bow to starboard); t in seconds.
Every trial under way (turning, zig-zag, crash stop) starts at its approach speed in the steady
operating point of its telegraph `alpha` (vessel.u_start > 0 with init.steady, docs/model.md §16c:
no run-up; the speed is the one the telegraph holds, vessel.u_start only the solve's first guess),
runs a straight approach, then `maneuver.start` turns true at `t_start` and the FMU measures its
indicators from there (outputs maneuver.*); the functions here measure the same from the sampled
track, so that a test can compare both. The paper's maneuver, the thruster turn and the sway start
from rest, as they are defined.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

if __name__ == "__main__":
    from electricship import venv_python

    venv_python.library_module(__doc__)

import numpy as np

from electricship import scenarios
from electricship import trials

# The sway's pod telegraph: trimmed by hand (scripts/run-trial --maneuver sway --alpha A for A = 0.065,
# 0.07, 0.075, 0.08, 0.083, 0.085 gave heading changes of 12.3, 9.5, 6.4, 2.8, -0.0, -1.9 deg after
# 300 s, with the calibrated hull.C66 = 3.5593) so that the pods' yaw moment balances the thrusters'
# for the example vessel; open loop, no heading control. Re-trim when the hull or thrusters change.
SWAY_ALPHA = 0.083

MANEUVERS = ("paper", "turning", "zigzag", "crash-stop", "thruster-turn", "sway")
# The trials that start under way at their approach speed (the others start from rest).
UNDER_WAY = ("turning", "zigzag", "crash-stop")

# What the turning circle and the zig-zag put over, and how the reports name it.
STEER = {"pods": "pod azimuth", "rudder": "rudder"}

# The crash stop's astern telegraph and run after the start (s): the ship stops in ~45 s.
CRASH_ALPHA_ASTERN = -1.0
CRASH_DURATION_S = 120.0


@dataclass
class Trial:
    """One ready-made maneuver: the input table, the FMU's start values, the stop time (s), the
    time of maneuver.start (s) and what its report states."""

    name: str
    title: str
    table: np.ndarray
    starts: dict
    stop: float
    t_start: float
    keys: tuple  # JSON keys that apply to this maneuver
    info: dict = field(default_factory=dict)


def _inputs(alpha: float, n_online: int, extra: dict | None = None) -> dict:
    d = {"propulsion[1].alpha_set": alpha, "propulsion[2].alpha_set": alpha, "plant.n_online": n_online}
    d.update(extra or {})
    return d


def build(maneuver: str, *, length: float, v0: float, pd_max: float = 1.0, angle_deg: float | None = None,
          side: str = "starboard", alpha: float | None = None, approach_s: float = 60.0, duration_s: float | None = None,
          k_tr: float | None = None, n_online: int = 2, steer: str = "pods", under_way: bool = True) -> Trial:
    """The input table and start values of `maneuver` (one of MANEUVERS) for a ship of length
    `length` (m) and service speed `v0` (m/s). `angle_deg`: pod azimuth of the turning circle
    (default 35) or the zig-zag's angle (default 10: the 10/10 test; 20 gives 20/20); `side` of the
    first turn; `alpha`: telegraph (converter frequency set-point, per unit) of the approach;
    `approach_s`: straight run before maneuver.start; `duration_s`: run after it (a default per
    maneuver); `k_tr`: plant.K_TR (None: the FMU's default); `n_online`: generator sets on the bus;
    `steer`: what the turning circle and the zig-zag put over, "pods" (their azimuth) or "rudder"
    (rudder.angle_set: a vessel with the MMG hull's own rudder, e.g. KVLCC2; the FMU's zig-zag
    then commands the rudder itself, output maneuver.zigzag_by_rudder); `under_way`: the turning circle,
    zig-zag and crash stop start at their approach speed (vessel.u_start, the steady start; False: from
    rest, the approach then a run-up)."""
    if maneuver not in MANEUVERS:
        raise ValueError(f"unknown maneuver {maneuver!r}; one of {', '.join(MANEUVERS)}")
    if side not in ("starboard", "port"):
        raise ValueError(f"side must be starboard or port, not {side!r}")
    if steer not in STEER:
        raise ValueError(f"steer must be one of {', '.join(STEER)}, not {steer!r}")
    sgn = 1.0 if side == "starboard" else -1.0
    starts = {} if k_tr is None else {"plant.K_TR": k_tr}
    tb = length / v0
    if alpha is None:
        alpha = SWAY_ALPHA if maneuver == "sway" else 1.0
    if maneuver in UNDER_WAY and under_way:
        # the steady start's first guess: the speed scales with the telegraph (the solve finds it)
        starts["vessel.u_start"] = v0 * max(abs(alpha), 0.1)
    if maneuver == "paper":
        # the paper's maneuver (docs/model.md §16a): alpha 0.3 from rest, bow thruster at T = 15
        tab = trials.paper_maneuver_table(length, v0, pd_max)
        tab["plant.n_online"] = n_online
        tab["bowThruster.pitch_set"] *= sgn
        t_s = trials.T_THRUSTER * tb
        # duration_s: continued past the paper's T = 40 with the inputs held (as scripts/run-maneuver --stop-T)
        stop = trials.T_END * tb if duration_s is None else max(trials.T_END * tb, t_s + duration_s)
        tab[-1]["time"] = max(float(tab[-1]["time"]), stop)
        return Trial("paper", "the paper's maneuver (bow thruster at T = 15, alpha 0.3)", tab, starts,
                     stop, t_s, ("advance_L", "transfer_L", "tactical_diameter_L", "turning_diameter_L"))
    if maneuver == "turning":
        a = math.radians(35.0 if angle_deg is None else angle_deg)
        dur = 600.0 if duration_s is None else duration_s
        t_s = approach_s
        put_over = ({"rudder.angle_set": sgn * a} if steer == "rudder" else
                    {"propulsion[1].azimuth_set": sgn * a, "propulsion[2].azimuth_set": sgn * a})
        chg = [(0.0, _inputs(alpha, n_online)), (t_s, {**put_over, "maneuver.start": True})]
        # the steady turn's circle: the last 40 % of the run
        starts.update({"maneuver.fit_T_start": (t_s + 0.6 * dur) / tb, "maneuver.fit_T_end": (t_s + dur) / tb})
        return Trial("turning", f"turning circle, {STEER[steer]} at {math.degrees(a):.0f} deg to {side}, alpha {alpha:g}",
                     scenarios.table(chg, t_s + dur), starts, t_s + dur, t_s,
                     ("advance_L", "transfer_L", "tactical_diameter_L", "turning_diameter_L"),
                     {"azimuth_deg": math.degrees(a), "steer": steer})
    if maneuver == "zigzag":
        a = math.radians(10.0 if angle_deg is None else angle_deg)
        dur = 300.0 if duration_s is None else duration_s
        t_s = approach_s
        starts.update({"maneuver.kind": 1, "maneuver.zigzag_azimuth": sgn * a, "maneuver.zigzag_heading": a})
        chg = [(0.0, _inputs(alpha, n_online)), (t_s, {"maneuver.start": True})]
        d = round(math.degrees(a))
        return Trial("zigzag", f"{d}/{d} zig-zag by {STEER[steer]}, first to {side}, alpha {alpha:g}",
                     scenarios.table(chg, t_s + dur), starts, t_s + dur, t_s, ("overshoot1_deg", "overshoot2_deg"),
                     {"angle_deg": math.degrees(a), "sign": sgn, "steer": steer})
    if maneuver == "crash-stop":
        # full ahead to full astern: the converters reverse the motors under their current, power
        # and braking-resistor limits; the four-quadrant propeller carries the reversal
        dur = CRASH_DURATION_S if duration_s is None else duration_s
        t_s = approach_s
        starts["propeller.four_quadrant"] = True
        chg = [(0.0, _inputs(alpha, n_online)),
               (t_s, {"propulsion[1].alpha_set": CRASH_ALPHA_ASTERN * alpha, "propulsion[2].alpha_set": CRASH_ALPHA_ASTERN * alpha,
                      "maneuver.start": True})]
        return Trial("crash-stop", f"crash stop, alpha {alpha:g} ahead to {CRASH_ALPHA_ASTERN * alpha:g} astern "
                     "(four-quadrant propeller)", scenarios.table(chg, t_s + dur), starts, t_s + dur, t_s,
                     ("head_reach_L", "lateral_deviation_L", "stop_time_s"))
    if maneuver == "thruster-turn":
        dur = 600.0 if duration_s is None else duration_s
        chg = [(0.0, _inputs(0.0, n_online, {"bowThruster.gamma_set": 1.0, "bowThruster.pitch_set": sgn * pd_max,
                                              "maneuver.start": True}))]
        return Trial("thruster-turn", f"bow thruster only, from rest, bow to {side}", scenarios.table(chg, dur),
                     starts, dur, 0.0, ())
    # sway: both tunnel thrusters and the pods athwartships push the ship to `side`
    dur = 300.0 if duration_s is None else duration_s
    starts.setdefault("plant.K_TR", 0.046296296296296294)
    starts["plant.K_TR_stern"] = starts["plant.K_TR"]
    az = -sgn * math.pi / 2  # + azimuth pushes the stern to port: -90 deg pushes it to starboard
    chg = [(0.0, _inputs(0.0, n_online, {
        "bowThruster.gamma_set": 1.0, "bowThruster.pitch_set": sgn * pd_max, "sternThruster.gamma_set": 1.0,
        "sternThruster.pitch_set": sgn * pd_max, "propulsion[1].azimuth_set": az, "propulsion[2].azimuth_set": az,
        "maneuver.start": True})),
           (60.0, {"propulsion[1].alpha_set": alpha, "propulsion[2].alpha_set": alpha})]
    return Trial("sway", f"sideways to {side}: both thrusters, pods athwartships at alpha {alpha:g} from t = 60 s",
                 scenarios.table(chg, dur), starts, dur, 0.0, ())


# ------------------------------------------------------------------------------------ from the track

def _first_crossing(t, f, level):
    """First time f reaches level (linear interpolation) and the interpolation weight's index."""
    idx = np.nonzero(f >= level)[0]
    if len(idx) == 0 or idx[0] == 0:
        return None
    i = idx[0]
    w = (level - f[i - 1]) / (f[i] - f[i - 1])
    return i, w


def track_indicators(res, t_start: float, length: float) -> dict:
    """The indicators measured from a sampled result (fmpy's structured array with time, ship.x,
    ship.y, ship.psi, ship.r, ship.u), all from the sample at t_start: advance, transfer, tactical
    diameter (m), time to 90/180 deg (s), zig-zag overshoots (rad, for the command's first side =
    the sign of the first heading change) and the time of the first (s), and the stop (m, s).
    Values not reached are None. The steady turning diameter is left to trials.fit_circle."""
    t, x, y, psi, r, u = (np.asarray(res[n], float) for n in ("time", "ship.x", "ship.y", "ship.psi", "ship.r", "ship.u"))
    i0 = int(np.searchsorted(t, t_start - 1e-9))
    t, x, y, psi, r, u = t[i0:], x[i0:], y[i0:], psi[i0:], r[i0:], u[i0:]
    s0, c0 = math.sin(psi[0]), math.cos(psi[0])
    along = (x - x[0]) * c0 + (y - y[0]) * s0
    across = -(x - x[0]) * s0 + (y - y[0]) * c0
    dpsi = psi - psi[0]
    side = 1.0 if dpsi[-1] >= 0 else -1.0
    out = {}

    def at(arr, hit):
        i, w = hit
        return float(arr[i - 1] + w * (arr[i] - arr[i - 1]))

    h90 = _first_crossing(t, np.abs(dpsi), math.pi / 2)
    h180 = _first_crossing(t, np.abs(dpsi), math.pi)
    out["advance"] = at(along, h90) if h90 else None
    out["transfer"] = side * at(across, h90) if h90 else None
    out["time_90"] = at(t, h90) - t[0] if h90 else None
    out["tactical_diameter"] = side * at(across, h180) if h180 else None
    out["time_180"] = at(t, h180) - t[0] if h180 else None
    hs = _first_crossing(t, -u, 0.0) if u[0] > 0 else None
    out["head_reach"] = at(along, hs) if hs else None
    out["lateral_deviation"] = at(across, hs) if hs else None
    out["time_to_stop"] = at(t, hs) - t[0] if hs else None
    return out


def zigzag_from_track(res, t_start: float, heading: float, sign: float, reference: float | None = None) -> dict:
    """Zig-zag overshoots from a sampled heading: the extremes of the heading change after the
    first and second crossing of ±heading (rad), each beyond `heading`; the time of the first
    extreme from t_start (s). `sign` = +1 when the first turn is to starboard. The heading change
    is measured from `reference` (rad; default: the heading at t_start). None if not reached."""
    t = np.asarray(res["time"], float)
    i0 = int(np.searchsorted(t, t_start - 1e-9))
    t = t[i0:]
    psi0 = float(res["ship.psi"][i0]) if reference is None else reference
    d = sign * (np.asarray(res["ship.psi"], float)[i0:] - psi0)
    out = {"overshoot1": None, "overshoot2": None, "time_overshoot1": None}
    i1 = np.nonzero(d >= heading)[0]
    if len(i1) == 0:
        return out
    i1 = i1[0]
    i2 = np.nonzero(d[i1:] <= -heading)[0]
    end1 = i1 + i2[0] if len(i2) else len(d)
    k = i1 + int(np.argmax(d[i1:end1]))
    if k < end1 - 1:  # the extreme is inside the record, not at its end
        out["overshoot1"] = float(d[k] - heading)
        out["time_overshoot1"] = float(t[k] - t[0])
    if len(i2):
        i3 = np.nonzero(d[end1:] >= heading)[0]
        end2 = end1 + i3[0] if len(i3) else len(d)
        k2 = end1 + int(np.argmin(d[end1:end2]))
        if k2 < end2 - 1:
            out["overshoot2"] = float(-d[k2] - heading)
    return out


# ------------------------------------------------------------------------------------ IMO criteria

def imo_limits(length: float, speed: float) -> dict:
    """IMO MSC.137(76) Standards for ship manoeuvrability, §5.2: limits of the indicators for a ship
    of length `length` (m) at the test speed `speed` (m/s). Overshoot limits in degrees; the
    10/10 limits depend on L/V (s)."""
    lv = length / speed
    o1 = 10.0 if lv < 10 else 20.0 if lv >= 30 else 5.0 + 0.5 * lv
    o2 = 25.0 if lv < 10 else 40.0 if lv >= 30 else 17.5 + 0.75 * lv
    return {"L_over_V_s": lv, "advance_L": 4.5, "tactical_diameter_L": 5.0, "overshoot1_10_deg": o1,
            "overshoot2_10_deg": o2, "overshoot1_20_deg": 25.0, "head_reach_L": 15.0}


def in_scope(length: float) -> bool:
    """MSC.137(76) §1.2 applies to ships of 100 m in length and over (and chemical tankers and gas
    carriers of any length, which the example vessel is not)."""
    return length >= 100.0


def imo_lines(ind: dict, maneuver: str, angle_deg: float | None, length: float, speed: float) -> list[str]:
    """The report's lines of the indicators (JSON keys, lengths and degrees) against the criteria."""
    lim = imo_limits(length, speed)
    tag = (f" [in scope: L = {length:.0f} m >= 100 m, MSC.137(76) §1.2]" if in_scope(length) else
           " [informative: L < 100 m, outside the scope of MSC.137(76) §1.2]")
    rows = imo_rows(ind, maneuver, angle_deg, lim)
    if not rows:
        return ["IMO MSC.137(76): no criterion applies to this maneuver"]
    lines = [f"IMO MSC.137(76) criteria (L/V = {lim['L_over_V_s']:.2f} s){tag}"]
    for name, v, limit, unit in rows:
        if v is None:
            lines.append(f"  {name}: not reached in the run (limit {limit:.2f} {unit})")
        else:
            ok = "meets" if v <= limit else "EXCEEDS"
            lines.append(f"  {name}: {v:.2f} {unit} {ok} the limit {limit:.2f} {unit}")
    return lines


def imo_verdicts(ind: dict, maneuver: str, angle_deg: float | None, length: float, speed: float) -> dict:
    """The criteria of imo_lines as scripts/run-trial --json gives them: in_scope (MSC.137(76) §1.2),
    L/V (s) and per criterion value, limit, unit and verdict ("meets", "exceeds", "not reached")."""
    lim = imo_limits(length, speed)
    crit = [{"criterion": name, "value": v, "limit": limit, "unit": unit,
             "verdict": "not reached" if v is None else "meets" if v <= limit else "exceeds"}
            for name, v, limit, unit in imo_rows(ind, maneuver, angle_deg, lim)]
    return {"in_scope": in_scope(length), "L_over_V_s": lim["L_over_V_s"], "criteria": crit}


def imo_rows(ind: dict, maneuver: str, angle_deg: float | None, lim: dict) -> list[tuple]:
    """(criterion, indicator or None, limit, unit) of the maneuver under MSC.137(76) §5.2."""
    rows = []
    if maneuver == "turning":
        rows += [("advance", ind["advance_L"], lim["advance_L"], "L"),
                 ("tactical diameter", ind["tactical_diameter_L"], lim["tactical_diameter_L"], "L")]
    elif maneuver == "zigzag":
        if round(angle_deg or 10) == 10:
            rows += [("10/10 first overshoot", ind["overshoot1_deg"], lim["overshoot1_10_deg"], "deg"),
                     ("10/10 second overshoot", ind["overshoot2_deg"], lim["overshoot2_10_deg"], "deg")]
        elif round(angle_deg) == 20:
            rows += [("20/20 first overshoot", ind["overshoot1_deg"], lim["overshoot1_20_deg"], "deg")]
    elif maneuver == "crash-stop":
        rows += [("head reach", ind["head_reach_L"], lim["head_reach_L"], "L")]
    return rows
