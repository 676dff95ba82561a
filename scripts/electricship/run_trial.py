#!/usr/bin/env python3
"""Runs one standard maneuver of the ElectricShip FMU through fmpy and reports its indicators.

Maneuvers (docs/model.md §16a): paper (the paper's maneuver: alpha 0.3, bow thruster at T = 15),
turning (turning circle at service speed, both pods, or the rudder, at --angle), zigzag
(--angle/--angle zig-zag by pod azimuth, or by the rudder, executed inside the FMU: maneuver.kind = 1,
its switching located by the integrator), thruster-turn (bow thruster only, from
rest), sway (both tunnel thrusters and the pods athwartships), crash-stop (full ahead to full astern
with the four-quadrant propeller, propeller.four_quadrant = true). Every run prints the indicators computed inside the FMU (maneuver.*
outputs) and from the sampled track, the IMO MSC.137(76) criteria and the electrical report, and
writes <out>/<run>.csv, <out>/<run>_track.png (track, ship outlines, indicators) and
<out>/<run>_time.png (time histories), <run> naming the run:
trial_<vessel>_<maneuver>[_<angle>_<side>][_ktr<K_TR>][_sets<n>][_alpha<a>] (angle for turning and
zigzag, side for paper (its thruster's side), turning, zigzag, thruster-turn
and sway; K_TR where given and for paper; sets where
not 2), and prints the path of every file it wrote. --json prints only one JSON object: the
indicators (ship lengths and degrees; null where not applicable or not reached), "imo" (the
MSC.137(76) criteria and verdicts), "hull" (which hull the vessel's trials use, and why),
"published" (kvlcc2: the comparison with the published results) and "files" (the CSV and PNG files it wrote, as without --json).
paper runs at the main job's K_TR = 0.15 (scripts/run-maneuver's Fig. 7 run) unless --ktr is given,
to T = 65 as the main job's continued run (its tactical diameter; D_C over 30 <= T <= 40).

Vessels (--vessel, docs/mmg.md §4): example (the paper's Arcticaborg, L = 65.1 m, two pods: it
steers by the pods' azimuth; outside the scope of MSC.137(76), its verdicts are informative) and
kvlcc2 (vessel.preset = 1: the KVLCC2 tanker at full scale, L = 320 m, MMG standard method, one
screw and a rudder: it steers by the rudder, maneuver.zigzag_by_rudder; 15.5 kn approach with both
drives at alpha 1, the self-propulsion rpm held; rudder rate 2.32 deg/s; turning and zigzag only).
Examples:
  scripts/run-trial --vessel kvlcc2 --maneuver turning --angle 35 --side starboard --json
  scripts/run-trial --vessel kvlcc2 --maneuver zigzag --angle 10      (20 for the 20/20 test)
"""
from __future__ import annotations

import argparse
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
JSON_KEYS = ("advance_L", "transfer_L", "tactical_diameter_L", "turning_diameter_L", "overshoot1_deg",
             "overshoot2_deg", "head_reach_L", "lateral_deviation_L", "stop_time_s")
MANEUVERS = ("paper", "turning", "zigzag", "crash-stop", "thruster-turn", "sway")
VESSELS = {"example": 0, "kvlcc2": 1}
# Which hull each vessel's trials use, and why (docs/mmg.md section 7a; electricship.turn_kinematics measures
# the steady 35 deg turn's drift and pivot point of both hulls): printed by every report, "hull" in --json.
HULLS = {
    "example": ("paper hull (hull.model = 0, (P29)-(P34), hull.C66 calibrated to the paper's D_C = 4.0 L): the "
                "model the paper publishes and the only one calibrated for this vessel; its turning kinematics are "
                "not a real ship's (35 deg pod turn at v0: drift 29 deg, pivot point 0.60 L ahead of G, i.e. ahead "
                "of the bow), so its turning lengths reproduce the paper, not a trial (docs/mmg.md section 7a)"),
    "kvlcc2": ("MMG hull (hull.model = 1) with KVLCC2's captive-model coefficients (Yasukawa & Yoshimura 2015), "
               "validated against MARIN's free-running tests (docs/mmg.md section 6.1)"),
}
# Runs of a vessel when --approach / --duration are not given (s): the turning circle, the zig-zag
# and the crash stop start at their approach speed in the telegraph's steady operating point
# (vessel.u_start with init.steady, no run-up), so a short straight run suffices (60 s, both
# vessels; before the steady start the example vessel ran up from rest for 250 s); KVLCC2's turn and zig-zag are slow
# (L/V = 40 s): the turning run reaches >= 720 deg of heading change (the steady turn's circle is
# fitted over its last 40 %), the zig-zag run its second overshoot.
VESSEL_RUNS = {"kvlcc2": {"approach": 60.0, "turning": 3000.0, "zigzag": 1200.0}}
APPROACH_S = 60.0
# the paper's variant, the main job's (scripts/run-maneuver, figures.FIG7_KTR): the default K_TR of --maneuver paper
PAPER_KTR = 0.15
# ... and its run continued (inputs held) to the main job's --stop-T for the tactical diameter (180 deg after T = 40)
PAPER_STOP_T = 65.0
DEFAULT_ANGLE = {"turning": 35.0, "zigzag": 10.0}
SIDED = ("paper", "turning", "zigzag", "thruster-turn", "sway")  # --side changes the run


def parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="scripts/run-trial", description=__doc__.split("\n\n")[0],
                                 epilog=__doc__.split("\n\n", 1)[1], formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--maneuver", required=True, choices=MANEUVERS, help="the trial to run (required)")
    ap.add_argument("--vessel", default="example", metavar="{example,kvlcc2,FILE}",
                    help="vessel.preset start value (example = 0: pods; kvlcc2 = 1: KVLCC2, MMG hull, steers by "
                         "its rudder, turning and zigzag only); kvlcc2 needs an FMU that declares vessel.preset; "
                         "or a vessel file (FILE.ssv, docs/vessel-file.md: every parameter of your ship, validated "
                         "on load), whose name (the file's stem) names the output files "
                         "(default: example, the FMU's own particulars)")
    ap.add_argument("--alpha", type=float, default=None,
                    help="approach telegraph: converter frequency set-point of both drives, per unit (default 1.0 = "
                         "service speed v0; kvlcc2: the self-propulsion rpm of 15.5 kn, held; sway: 0.083, trimmed for a steady heading of the example vessel; paper: fixed 0.3)")
    ap.add_argument("--angle", type=float, default=None,
                    help="turning: pod azimuth, or rudder angle (kvlcc2), in deg (default 35); zigzag: azimuth or "
                         "rudder angle and heading change of the zig-zag (deg, default 10 = the 10/10 test; 20 = 20/20)")
    ap.add_argument("--side", choices=("starboard", "port"), default="starboard",
                    help="side of the (first) turn or of the sway (default starboard)")
    ap.add_argument("--ktr", type=float, default=None, help="plant.K_TR, bow thruster share (default: paper 0.15 as the main job; others the FMU's)")
    ap.add_argument("--n-online", type=int, choices=(1, 2), default=2, help="generator sets on the bus (default 2)")
    ap.add_argument("--approach", type=float, default=None,
                    help="straight approach before maneuver.start (s; turning, zigzag and crash-stop; default 60: "
                         "they start at their approach speed, vessel.u_start with init.steady)")
    ap.add_argument("--duration", type=float, default=None,
                    help="run after maneuver.start (s; default turning 600, zigzag 300, thruster-turn 600, sway 300; "
                         "kvlcc2: turning 3000, zigzag 1200; paper: from T = 15 to T = 65, the main job's run continued for "
                         "the tactical diameter, D_C fitted over 30 <= T <= 40)")
    ap.add_argument("--interval", type=float, default=0.5, help="communication step (s, default 0.5)")
    ap.add_argument("--out", default=os.path.join(REPO, "out"), help="directory of the CSV and PNG files (default out/)")
    ap.add_argument("--fmu", default=os.path.join(REPO, "target", "fmu", "ElectricShip.fmu"),
                    help="the FMU (default target/fmu/ElectricShip.fmu)")
    ap.add_argument("--no-plots", action="store_true", help="write no PNG files")
    ap.add_argument("--json", action="store_true", help="print only one JSON object: the indicators, the IMO verdicts, the "
                    "published-results comparison (kvlcc2) and the files written")
    return ap


SHIP = ["ship.x", "ship.y", "ship.psi", "ship.u", "ship.v", "ship.r", "ship.speed", "ship.T"]
MAN = ["maneuver.advance", "maneuver.transfer", "maneuver.tactical_diameter", "maneuver.turning_diameter",
       "maneuver.time_90", "maneuver.time_180", "maneuver.overshoot1", "maneuver.overshoot2",
       "maneuver.time_overshoot1", "maneuver.zigzag_switches", "maneuver.azimuth_cmd", "maneuver.head_reach",
       "maneuver.lateral_deviation", "maneuver.time_to_stop"]
MORE = ["propulsion[1].P_brake", "propulsion[2].P_brake", "maneuver.P_brake_max", "propulsion[1].azimuth", "propulsion[1].omega_pu", "propulsion[2].omega_pu", "sternThruster.I_pu", "sternThruster.P_in",
        "maneuver.rudder_cmd", "maneuver.zigzag_by_rudder", "rudder.angle", "propulsionMotor.omega_rated", "ship.B",
        "protection.P_rated"]


def start_of(md, name):
    for v in md.modelVariables:
        if v.name == name:
            return v.start
    return None


def fmu_indicators(last, length: float) -> dict:
    """The FMU's indicators at the end of the run, in the JSON's units (None until known)."""
    def dist(n, known):
        return float(last[n]) / length if known else None

    def ang(n):
        v = float(last[n])
        return math.degrees(v) if v >= 0 else None
    got90, got180 = float(last["maneuver.time_90"]) >= 0, float(last["maneuver.time_180"]) >= 0
    stop = float(last["maneuver.time_to_stop"])
    dc = float(last["maneuver.turning_diameter"])
    return {
        "advance_L": dist("maneuver.advance", got90), "transfer_L": dist("maneuver.transfer", got90),
        "tactical_diameter_L": dist("maneuver.tactical_diameter", got180),
        "turning_diameter_L": dc / length if dc > 0 else None,
        "overshoot1_deg": ang("maneuver.overshoot1"), "overshoot2_deg": ang("maneuver.overshoot2"),
        "head_reach_L": dist("maneuver.head_reach", stop >= 0), "lateral_deviation_L": dist("maneuver.lateral_deviation", stop >= 0),
        "stop_time_s": stop if stop >= 0 else None,
    }


def particulars(fmu: str, starts: dict) -> tuple[float, float, float, bool]:
    """ship.L (m), ship.v0 (m/s), bowThruster.pd_max and maneuver.zigzag_by_rudder (the vessel
    steers by the MMG hull's own rudder) as the initialized FMU has them with `starts` (a
    vessel preset may change them from their start values)."""
    import fmpy

    names = {v.name for v in fmpy.read_model_description(fmu).modelVariables}
    out = ["ship.L", "ship.v0", "bowThruster.pd_max"] + [n for n in ("maneuver.zigzag_by_rudder",) if n in names]
    r = fmpy.simulate_fmu(fmu, stop_time=0.0, step_size=1.0, start_values=starts, validate=False, output=out)
    by_rudder = "maneuver.zigzag_by_rudder" in out and bool(r["maneuver.zigzag_by_rudder"][0])
    return float(r["ship.L"][0]), float(r["ship.v0"][0]), float(r["bowThruster.pd_max"][0]), by_rudder


def vessel_of(args) -> tuple[str, str, dict]:
    """(label, kind, start values) of --vessel: a preset's name (its vessel.preset) or a vessel
    file (its stem, the preset it is based on, every value of the file; electricship/vessel_file.py
    validates it and stops with its problems). kind, "example" or "kvlcc2" (a file based on
    another preset: "example"), chooses the runs' defaults (VESSEL_RUNS) and the maneuvers."""
    if args.vessel in VESSELS:
        return args.vessel, args.vessel, {"vessel.preset": VESSELS[args.vessel]}
    key = (os.path.abspath(args.vessel), os.path.abspath(args.fmu))
    if key not in _VESSELS:
        _VESSELS[key] = _vessel_file(args)
    return _VESSELS[key]


_VESSELS: dict = {}  # (file, FMU) -> vessel_of's answer: the file is read and checked once


def _vessel_file(args) -> tuple[str, str, dict]:
    from electricship import vessel_file

    if not os.path.isfile(args.vessel):
        raise SystemExit(f"scripts/run-trial: --vessel {args.vessel}: no such file (give {' or '.join(VESSELS)}, or a "
                         "vessel file, docs/vessel-file.md)")
    v = vessel_file.load_or_exit(args.vessel, args.fmu, "scripts/run-trial")
    kind = {p: n for n, p in VESSELS.items()}.get(v.preset, "example")
    return v.name, kind, v.values


def published_vessel(args) -> bool:
    """KVLCC2's published comparison applies: --vessel kvlcc2 or the shipped vessels/kvlcc2.ssv's
    values (a file edited from it is another ship)."""
    label, kind, values = vessel_of(args)
    if kind != "kvlcc2":
        return False
    if args.vessel in VESSELS:
        return True
    from electricship import vessel_file

    return values == vessel_file.load(vessel_file.shipped("kvlcc2"), args.fmu).values


def vessel_defaults(args) -> tuple[float, float | None]:
    """--approach and --duration (s) when not given: the vessel's (VESSEL_RUNS), else the
    example vessel's (approach APPROACH_S, the maneuver's own duration)."""
    runs = VESSEL_RUNS.get(vessel_of(args)[1], {})
    approach = args.approach if args.approach is not None else runs.get("approach", APPROACH_S)
    duration = args.duration if args.duration is not None else runs.get(args.maneuver)
    return approach, duration


def run(args):
    """Builds the trial, runs it; returns (trial, result, md, length, v0)."""
    import fmpy
    import numpy as np  # noqa: F401
    from electricship import scenarios
    from electricship import standard_trials as st

    md = fmpy.read_model_description(args.fmu)
    names = {v.name for v in md.modelVariables}
    label, kind, vessel = vessel_of(args)
    if args.vessel != "example" and "vessel.preset" not in names:
        raise SystemExit(f"scripts/run-trial: --vessel {args.vessel} needs the parameter vessel.preset, which "
                         f"{os.path.relpath(args.fmu)} does not declare (this FMU has only the example vessel)")
    if kind != "example" and args.maneuver not in VESSEL_RUNS[kind]:
        raise SystemExit(f"scripts/run-trial: --vessel {args.vessel} runs turning and zigzag only (it has no tunnel "
                         f"thrusters and its MMG propeller is first-quadrant), not {args.maneuver}")
    vessel = vessel if "vessel.preset" in names else {}
    length, v0, pd_max, by_rudder = particulars(args.fmu, vessel)
    approach, duration = vessel_defaults(args)
    if args.maneuver == "paper" and duration is None:
        from electricship import trials

        duration = (PAPER_STOP_T - trials.T_THRUSTER) * length / v0
    trial = st.build(args.maneuver, length=length, v0=v0, pd_max=pd_max, angle_deg=args.angle, side=args.side,
                     alpha=args.alpha, approach_s=approach, duration_s=duration, k_tr=k_tr_of(args),
                     n_online=args.n_online, steer="rudder" if by_rudder else "pods")
    # the vessel's values first (vessel.preset leading), the trial's own settings win
    trial.starts = {**vessel, **trial.starts} if args.vessel not in VESSELS else {**trial.starts, **vessel}
    outputs = SHIP + MAN + [n for n in scenarios.ELECTRICAL + MORE if n in names]
    errors = []  # the FMU's error messages (status >= fmi2Error), logged whatever the debug logging

    def log(env, name, status, category, msg):  # fmpy's own printing, and the errors kept for the report
        fmpy.fmi1.printLogMessage(env, name, status, category, msg)
        if status >= 3:
            errors.append(msg)

    try:
        res = fmpy.simulate_fmu(args.fmu, start_time=0.0, stop_time=trial.stop, step_size=args.interval,
                                output_interval=args.interval, start_values=trial.starts, input=trial.table,
                                output=outputs, validate=False, logger=log)
    except fmpy.fmi1.FMICallException as exc:
        why = errors[-1].decode(errors="replace") if errors else str(exc)
        raise SystemExit(f"scripts/run-trial: the FMU refused the {args.maneuver} run of {label}: {why}") from None
    return trial, res, md, length, v0


def k_tr_of(args) -> float | None:
    """--ktr, or for the paper's maneuver the main job's PAPER_KTR; None: the FMU's own."""
    if args.ktr is None and args.maneuver == "paper":
        return PAPER_KTR
    return args.ktr


def run_name(args) -> str:
    """The files' stem: trial_<vessel>_<maneuver>[_<angle>_<side>][_ktr<k>][_sets<n>][_alpha<a>]."""
    parts = ["trial", vessel_of(args)[0], args.maneuver]
    if args.maneuver in DEFAULT_ANGLE:
        parts.append(f"{args.angle if args.angle is not None else DEFAULT_ANGLE[args.maneuver]:g}")
    if args.maneuver in SIDED:
        parts.append(args.side)
    k = k_tr_of(args)
    parts += [f"ktr{k:g}"] if k is not None else []
    parts += [f"sets{args.n_online}"] if args.n_online != 2 else []
    parts += [f"alpha{args.alpha:g}"] if args.alpha is not None else []
    return "_".join(parts)


def write_files(trial, res, md, length, fmu_ind, args) -> list[str]:
    """The run's CSV and (without --no-plots) PNG files; returns [(path relative to the working
    directory, whether it replaced a file of the same name)]."""
    from electricship import trial_plots
    from electricship import trials

    os.makedirs(args.out, exist_ok=True)
    stem = os.path.join(args.out, run_name(args))
    paths = [stem + ".csv"] + ([] if args.no_plots else [stem + "_track.png", stem + "_time.png"])
    existed = {p: os.path.exists(p) for p in paths}
    trials.write_table(paths[0], res)
    if not args.no_plots:
        trial_plots.plot(trial, res, md, length, fmu_ind, paths[1], paths[2])
    return [(os.path.relpath(p), existed[p]) for p in paths]


def track_json(trial, res, length: float) -> dict:
    """The same indicators from the sampled track (scripts/electricship/standard_trials.py)."""
    import numpy as np
    from electricship import standard_trials as st
    from electricship import trials

    tr = st.track_indicators(res, trial.t_start, length)
    d = lambda v: None if v is None else v / length  # noqa: E731
    out = {"advance_L": d(tr["advance"]), "transfer_L": d(tr["transfer"]), "tactical_diameter_L": d(tr["tactical_diameter"]),
           "turning_diameter_L": None, "overshoot1_deg": None, "overshoot2_deg": None,
           "head_reach_L": d(tr["head_reach"]), "lateral_deviation_L": d(tr["lateral_deviation"]), "stop_time_s": tr["time_to_stop"]}
    if "maneuver.fit_T_start" in trial.starts or trial.name == "paper":
        a = trial.starts.get("maneuver.fit_T_start", trials.T_FIT[0])
        b = trial.starts.get("maneuver.fit_T_end", trials.T_FIT[1])
        w = (res["ship.T"] >= a - 1e-9) & (res["ship.T"] <= b + 1e-9)
        if np.count_nonzero(w) >= 5:
            out["turning_diameter_L"] = 2 * trials.fit_circle(res["ship.x"][w], res["ship.y"][w])[2] / length
    if trial.name == "zigzag":
        z = st.zigzag_from_track(res, trial.t_start, math.radians(trial.info["angle_deg"]), trial.info["sign"])
        out["overshoot1_deg"] = None if z["overshoot1"] is None else math.degrees(z["overshoot1"])
        out["overshoot2_deg"] = None if z["overshoot2"] is None else math.degrees(z["overshoot2"])
    return out


def applicable(trial, ind: dict) -> dict:
    return {k: (ind[k] if k in trial.keys else None) for k in JSON_KEYS}


def fmt(v, unit):
    return "n/r" if v is None else f"{v:.3f} {unit}"


def report(trial, res, md, length, v0, fmu_ind, trk_ind, args) -> list[str]:
    from electricship import scenarios
    from electricship import standard_trials as st

    last = res[-1]
    lines = [f"{trial.title}: L = {length:.1f} m, v0 = {v0:.2f} m/s, start at t = {trial.t_start:.1f} s, "
             f"end t = {trial.stop:.1f} s (communication step {args.interval:g} s)",
             start_line(trial, res),
             f"hull: {HULLS[args.vessel]}",
             "indicators (FMU, located inside the integrator step | from the sampled track):"]
    units = {"_L": "L", "_deg": "deg", "_s": "s"}
    for k in JSON_KEYS:
        if k not in trial.keys:
            continue
        u = next(u for s, u in units.items() if k.endswith(s))
        lines.append(f"  {k:22s} {fmt(fmu_ind[k], u):>14s} | {fmt(trk_ind[k], u):>14s}")
    for n, lab in (("maneuver.time_90", "time to 90 deg"), ("maneuver.time_180", "time to 180 deg")):
        v = float(last[n])
        lines.append(f"  {lab:22s} {fmt(v if v >= 0 else None, 's'):>14s}")
    if trial.name == "zigzag":
        v = float(last["maneuver.time_overshoot1"])
        lines.append(f"  {'time of 1st overshoot':22s} {fmt(v if v >= 0 else None, 's'):>14s}   "
                     f"({int(last['maneuver.zigzag_switches'])} {trial.info['steer'] if trial.info['steer'] == 'rudder' else 'azimuth'} reversals)")
    if trial.name in ("thruster-turn", "sway"):
        psi = math.degrees(float(last["ship.psi"]) - float(res["ship.psi"][0]))
        dx, dy = float(last["ship.x"] - res["ship.x"][0]), float(last["ship.y"] - res["ship.y"][0])
        lines.append(f"  at the end: heading change {psi:.1f} deg, displacement {dx / length:.3f} L north, "
                     f"{dy / length:.3f} L east, speed {float(last['ship.speed']):.3f} m/s")
    if trial.name == "crash-stop":
        lines += crash_lines(res, md, trial)
    angle = trial.info.get("angle_deg")
    lines += st.imo_lines(fmu_ind, trial.name, angle, length, v0)
    if published_vessel(args):
        from electricship import kvlcc2_published

        lines += kvlcc2_published.report_lines(trial.name, args.angle, args.side, fmu_ind)
    lines += scenarios.electrical_report(res, md, trial.starts, trial.title)
    return lines


def start_line(trial, res) -> str:
    """How the run started: under way in its steady operating point, or from rest."""
    u0 = float(res["ship.u"][0])
    if "vessel.u_start" in trial.starts and u0 > 0:
        return (f"start: under way at {u0:.3f} m/s ({u0 / 0.514444:.2f} kn) in the steady operating point of the "
                f"telegraph (init.steady: no run-up), straight approach {trial.t_start:.0f} s")
    return "start: from rest (drives stopped)"


def crash_lines(res, md, trial) -> list[str]:
    """The crash stop's drive figures: the motors' reversal, the braking resistors, the bus power."""
    import numpy as np

    last = res[-1]
    p_rev = float(start_of(md, "protection.P_rev_pu"))
    p_br = float(trial.starts.get("converter.P_brake_pu", start_of(md, "converter.P_brake_pu")))
    after = res["time"] >= trial.t_start
    om = [float(np.min(res[f"propulsion[{j}].omega_pu"][after])) for j in (1, 2)]
    lines = [f"  motors reversed: lowest shaft speed {om[0]:.3f} / {om[1]:.3f} per unit (end "
             f"{float(last['propulsion[1].omega_pu']):.3f}); converters' peak current {float(last['quality.I_conv_max_pu']):.3f} I_r "
             f"(limit converter.I_lim band, relay protection.conv_I_pu)",
             f"  braking resistors: peak {float(last['maneuver.P_brake_max']) / 1e3:.1f} kW both (FMU, every accepted step); "
             f"each limited to converter.P_brake_pu = {p_br:g} of rated motor power",
             f"  lowest set power {float(last['quality.P_min_pu']):.3f} P_r (reverse-power relay at -{p_rev:g} P_r): "
             + ("no reverse power on the bus" if float(last["quality.P_min_pu"]) >= 0 else
                ("reverse power within the relay's setting" if float(last["quality.P_min_pu"]) > -p_rev else "REVERSE POWER beyond the relay's setting"))]
    return lines


def indicators(argv: list[str]) -> tuple[dict, object, object]:
    """Runs the trial of the command line `argv` (as scripts/run-trial takes it, without --json)
    and returns (the FMU's indicators as --json prints them, the trial, the sampled result):
    the one way the tests and other scripts run a trial."""
    args = parser().parse_args(argv)
    trial, res, _md, length, _v0 = run(args)
    return applicable(trial, fmu_indicators(res[-1], length)), trial, res


def main(argv=None) -> int:
    args = parser().parse_args(argv)
    if not os.path.isfile(args.fmu):
        raise SystemExit(f"scripts/run-trial: {args.fmu} does not exist (scripts/build-fmu builds it)")
    trial, res, md, length, v0 = run(args)
    fmu_ind = fmu_indicators(res[-1], length)
    if args.json:
        files = write_files(trial, res, md, length, fmu_ind, args)
        print(json.dumps(json_object(trial, fmu_ind, length, v0, args, files)))
        return 0
    trk_ind = track_json(trial, res, length)
    for line in report(trial, res, md, length, v0, fmu_ind, trk_ind, args):
        print(line)
    for p, replaced in write_files(trial, res, md, length, fmu_ind, args):
        print(f"{'CSV' if p.endswith('.csv') else 'PNG'} -> {p}" + (" (replaced the earlier file of this run)" if replaced else ""))
    return 0


def json_object(trial, fmu_ind, length, v0, args, files) -> dict:
    """--json's object: the indicators (JSON_KEYS), "imo" (criteria and verdicts), "published"
    (kvlcc2: the report's comparison lines; [] where none is tabulated) and "files"."""
    from electricship import standard_trials as st

    out = applicable(trial, fmu_ind)
    out["hull"] = HULLS[args.vessel]
    out["imo"] = st.imo_verdicts(fmu_ind, trial.name, trial.info.get("angle_deg"), length, v0)
    if published_vessel(args):
        from electricship import kvlcc2_published

        out["published"] = [ln.strip() for ln in kvlcc2_published.report_lines(trial.name, args.angle, args.side, fmu_ind)]
    out["files"] = [p for p, _ in files]
    return out


if __name__ == "__main__":
    from electricship import venv_python

    venv_python.ensure()
    sys.exit(main())
