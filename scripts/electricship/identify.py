#!/usr/bin/env python3
"""Fits hull coefficients to recorded maneuvers by output-error least squares through the FMU.

Usage: scripts/identify [--vessel V] [--free NAMES] [--base preset|estimate] [--start estimate|preset]
                        [--validate FILE ...] [--json] FILE ...
       scripts/identify --make-synthetic DIR [--vessel V] [--seed N]

Each FILE is one recorded maneuver in the CSV form of docs/mmg.md section 8 (time, the commands
under the FMU's input names, the measured motion under its output names; units in brackets).
Every record is replayed through the FMU (fmpy) with its commands, the simulated motion compared
with the measured one at the samples (residuals weighted by each channel's --sigma), and the
free coefficients moved by Levenberg-Marquardt with forward-difference sensitivities (one FMU
run per free coefficient and record per iteration, in --jobs worker processes). The
coefficients that are not free come from --base: the vessel preset's values, or the estimate
from the particulars (hull.estimate = true); --set NAME=VALUE sets any parameter (particulars,
coefficients) above both. Prints the fitted coefficients with 95 % confidence intervals (from
the Jacobian at the optimum and the residual variance), their correlation matrix, the RMS
residuals per maneuver and channel, and for every --validate FILE (maneuvers not used in the
fit) its turning indicators (advance, transfer, tactical diameter) or zig-zag overshoots,
measured against predicted with the start and the fitted coefficients (a turn replays the
record's command; a zig-zag is run by the model, its own heading reversing the command). --json prints one JSON
object instead. Writes nothing but --plot's figure and --make-synthetic's files.

--make-synthetic DIR writes the synthetic sea trial of docs/mmg.md section 8 made by the FMU
with the vessel's own coefficients (KVLCC2's captive set for --vessel kvlcc2) plus measurement
noise (seeded): turning_35_starboard.csv, zigzag_10_starboard.csv (to fit),
zigzag_20_starboard.csv, turning_35_port.csv (to validate).

Examples:
  scripts/identify --make-synthetic out/trial
  scripts/identify --vessel kvlcc2 out/trial/turning_35_starboard.csv out/trial/zigzag_10_starboard.csv \\
      --validate out/trial/zigzag_20_starboard.csv out/trial/turning_35_port.csv
"""
from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time

if __name__ == "__main__":
    from electricship import venv_python

    venv_python.help_first(__doc__)

import numpy as np

from electricship import identify_fit as fit
from electricship import identify_model as im
from electricship import standard_trials as st
from electricship import trial_csv

from electricship.paths import ROOT  # noqa: E402
# The dominant linear and nonlinear sway/yaw derivatives of the MMG hull (the ones a turn and a
# zig-zag determine best, docs/mmg.md section 8)
DEFAULT_FREE = {1: ["mmg.Y_v", "mmg.Y_r", "mmg.N_v", "mmg.N_r", "mmg.Y_vvv", "mmg.N_vvr"],
                0: ["hull.C21", "hull.C24", "hull.C61", "hull.C65", "hull.C66"]}
# The synthetic trial: (file stem, kind, angle deg, side, duration after the execute s)
SYNTHETIC = [("turning_35_starboard", "turning", 35.0, "starboard", 400.0),
             ("zigzag_10_starboard", "zigzag", 10.0, "starboard", 800.0),
             ("zigzag_20_starboard", "zigzag", 20.0, "starboard", 450.0),
             ("turning_35_port", "turning", 35.0, "port", 400.0)]
SYNTHETIC_DT, SYNTHETIC_APPROACH = 2.0, 20.0


def parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="scripts/identify", description=__doc__.split("\n\n")[0],
                                 epilog=__doc__.split("\n\n", 2)[2], formatter_class=argparse.RawDescriptionHelpFormatter,
                                 usage=__doc__.split("\n\n")[1][len("Usage: "):].replace("scripts/identify ", "%(prog)s ", 1))
    ap.add_argument("files", nargs="*", help="recorded maneuvers to fit (CSV, docs/mmg.md section 8)")
    ap.add_argument("--vessel", default="kvlcc2", metavar="V",
                    help="the ship the runs start from: a vessel.preset by name (example = 0, kvlcc2 = 1, dp = 2) "
                         "or a vessel file (.ssv, docs/vessel-file.md; a relative path from the repository root "
                         "when run as scripts/identify); default kvlcc2")
    ap.add_argument("--free", default=None,
                    help="comma-separated parameters to fit (default: MMG hull mmg.Y_v,mmg.Y_r,mmg.N_v,mmg.N_r,"
                         "mmg.Y_vvv,mmg.N_vvr; paper hull hull.C22,hull.C23,hull.C62,hull.C66)")
    ap.add_argument("--base", choices=("preset", "estimate"), default="preset",
                    help="where the hull coefficients that are not free come from: the vessel preset's values or the "
                         "estimate from the particulars, hull.estimate = true (default preset)")
    ap.add_argument("--start", choices=("estimate", "preset"), default="estimate",
                    help="start values of the free coefficients (default estimate)")
    ap.add_argument("--perturb", type=float, default=None,
                    help="instead of --start: the preset's values times (1 + PERTURB), e.g. 0.3")
    ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                    help="a parameter's value (SI, as the model description), above the preset and the estimate; repeatable")
    ap.add_argument("--channels", default=None,
                    help="comma-separated measured channels to fit (default: every measured column of each file)")
    ap.add_argument("--sigma", action="append", default=[], metavar="CHANNEL=SD",
                    help="standard deviation of a channel in the units the files use by default (deg, deg/s, m/s, m); "
                         "defaults ship.u, ship.v, ship.speed 0.02 m/s, ship.psi 0.1 deg, ship.r 0.01 deg/s, ship.x, ship.y 1 m")
    ap.add_argument("--interval", type=float, default=None,
                    help="resample every record to this communication step (s; default: the records' own samples)")
    ap.add_argument("--duration", type=float, default=None,
                    help="fit only the first DURATION seconds of every fitted record (default: all of it; e.g. the "
                         "turn and its first 360 deg, not a long steady circle and a pull-out)")
    ap.add_argument("--validate", nargs="+", default=[], metavar="FILE",
                    help="held-out maneuvers: their indicators measured against predicted")
    ap.add_argument("--jobs", type=int, default=2, help="worker processes, each with one FMU instance (default 2)")
    ap.add_argument("--max-iter", type=int, default=30, help="Levenberg-Marquardt iterations at most (default 30)")
    ap.add_argument("--fmu", default=os.environ.get("ELECTRIC_SHIP_FMU", os.path.join(ROOT, "target", "fmu", "ElectricShip.fmu")),
                    help="the FMU (default $ELECTRIC_SHIP_FMU or target/fmu/ElectricShip.fmu)")
    ap.add_argument("--plot", metavar="PNG", default=None,
                    help="write a figure: per record its track and heading, measured and predicted from the start and "
                         "the fitted coefficients")
    ap.add_argument("--json", action="store_true", help="print one JSON object instead of the report")
    ap.add_argument("--make-synthetic", metavar="DIR", default=None,
                    help="write the synthetic trial's four CSV files to DIR and exit")
    ap.add_argument("--seed", type=int, default=17, help="noise seed of --make-synthetic (default 17)")
    ap.add_argument("--noise", type=float, default=1.0,
                    help="--make-synthetic: noise standard deviations times this (default 1: the --sigma defaults)")
    return ap


class UsageError(ValueError):
    pass


def parse_pairs(items: list[str], what: str) -> dict:
    out = {}
    for it in items:
        name, eq, val = it.partition("=")
        try:
            out[name.strip()] = float(val)
        except ValueError:
            raise UsageError(f"{what} {it!r}: expected NAME=NUMBER") from None
        if not eq:
            raise UsageError(f"{what} {it!r}: expected NAME=NUMBER")
    return out


def sigmas(args) -> dict:
    sd = dict(fit.SIGMA)
    for name, v in parse_pairs(args.sigma, "--sigma").items():
        if name not in sd:
            raise UsageError(f"--sigma {name}: not a measured channel ({', '.join(sd)})")
        if not v > 0:
            raise UsageError(f"--sigma {name}: must be > 0")
        unit = trial_csv.MEASURED[name]
        sd[name] = v * trial_csv.UNITS[trial_csv.WRITE_UNITS.get(unit, unit)][1]
    return sd


def vessel_parameters(args) -> dict:
    """--vessel's parameters: {vessel.preset: k} for a preset's name, else every value of the
    vessel file (vessel.preset first; electricship.vessel_file checks it against the FMU)."""
    if args.vessel in im.VESSELS:
        return {"vessel.preset": im.VESSELS[args.vessel]}
    from electricship import vessel_file

    if not args.vessel.endswith(".ssv"):
        raise UsageError(f"--vessel {args.vessel}: neither a preset ({', '.join(im.VESSELS)}) nor a vessel file (.ssv)")
    try:
        return dict(vessel_file.load(args.vessel, args.fmu).values)
    except vessel_file.VesselFileError as exc:
        raise UsageError(f"--vessel {exc}") from None


def base_parameters(args, md_vars: dict) -> dict:
    base = vessel_parameters(args)
    for name, v in parse_pairs(args.set, "--set").items():
        if name not in md_vars:
            raise UsageError(f"--set {name}: the FMU declares no such variable")
        if md_vars[name].causality != "parameter":
            raise UsageError(f"--set {name}: not a parameter (causality {md_vars[name].causality})")
        base[name] = v
    return base


def load_records(paths: list[str], interval: float | None) -> list:
    recs = [trial_csv.read(p) for p in paths]
    names = [r.name for r in recs]
    for r in recs:
        if names.count(r.name) > 1:
            raise UsageError(f"two records are named {r.name!r} (file names must differ)")
    if interval is not None:
        if not interval > 0:
            raise UsageError("--interval must be > 0")
        recs = [trial_csv.resample(r, interval) for r in recs]
    return recs


def channel_weights(recs: list, selected: str | None, sd: dict) -> dict:
    out = {}
    for r in recs:
        chans = list(r.measured) if selected is None else [c.strip() for c in selected.split(",")]
        missing = [c for c in chans if c not in r.measured]
        if missing:
            raise UsageError(f"{r.name}: --channels {missing[0]} is not measured in that file")
        out[r.name] = {c: sd[c] for c in chans}
    return out


# ------------------------------------------------------------------------------------ indicators

def execute_index(rec) -> int:
    """The execute: the first sample whose steering command left its first value by > 0.1 deg."""
    cmd = rec.commands[rec.steering()]
    moved = np.nonzero(np.abs(cmd - cmd[0]) > math.radians(0.1))[0]
    if len(moved) == 0:
        raise UsageError(f"{rec.name}: the steering command never moves: neither a turn nor a zig-zag")
    return int(moved[0])


def indicators(rec, track: dict, length: float) -> dict:
    """Turning (heading change >= 180 deg in the measured record) or zig-zag indicators of a track
    (the measured one or a replay), measured from the execute."""
    i0 = execute_index(rec)
    cmd = rec.commands[rec.steering()]
    sign = 1.0 if cmd[i0] > cmd[0] else -1.0  # + rudder or azimuth turns to starboard
    psi = rec.measured.get("ship.psi")
    if psi is None:  # heading from the yaw rate
        r = rec.measured["ship.r"]
        psi = np.concatenate([[0.0], np.cumsum(0.5 * (r[1:] + r[:-1]) * np.diff(rec.time))])
    t0 = float(rec.time[i0])
    speed = track.get("ship.u", track.get("ship.speed", np.ones_like(rec.time)))
    res = {"time": rec.time, "ship.x": track.get("ship.x"), "ship.y": track.get("ship.y"),
           "ship.psi": track.get("ship.psi", psi), "ship.r": track.get("ship.r"), "ship.u": speed}
    if np.max(np.abs(psi[i0:] - psi[i0])) >= math.pi:
        if res["ship.x"] is None or res["ship.y"] is None:
            return {"maneuver": "turning", "side": "starboard" if sign > 0 else "port",
                    "note": "no ship.x, ship.y columns: no turning indicators"}
        ind = st.track_indicators(res, t0, length)
        return {"maneuver": "turning", "side": "starboard" if sign > 0 else "port",
                **{k + "_L": (None if ind[k] is None else ind[k] / length) for k in ("advance", "transfer", "tactical_diameter")}}
    check = 5.0 * round(math.degrees(float(np.max(np.abs(cmd - cmd[0])))) / 5.0)
    z = st.zigzag_from_track(res, t0, math.radians(check), sign)
    deg = lambda a: None if a is None else math.degrees(a)  # noqa: E731
    return {"maneuver": "zigzag", "check_deg": check, "side": "starboard" if sign > 0 else "port",
            "overshoot1_deg": deg(z["overshoot1"]), "overshoot2_deg": deg(z["overshoot2"])}


def compare(measured: dict, predicted: dict) -> dict:
    """Errors: turning lengths in % of the measured, overshoots in deg."""
    err = {}
    for k, v in measured.items():
        p = predicted.get(k)
        if k == "check_deg" or not isinstance(v, float) or not isinstance(p, float):
            continue
        err[k.replace("_L", "_pct") if k.endswith("_L") else k] = (100.0 * (p - v) / v) if k.endswith("_L") else p - v
    return err


# ------------------------------------------------------------------------------------ commands

def make_synthetic(args, md_vars) -> dict:
    base = base_parameters(args, md_vars)
    runner = im.Runner(args.fmu, base)
    try:
        got = runner.read(["ship.v0", "maneuver.zigzag_by_rudder"])
        v0 = got["ship.v0"]
        steer = "rudder.angle_set" if got["maneuver.zigzag_by_rudder"] else "pods"  # the hull's own rudder, else the pods
        rng = np.random.default_rng(args.seed)
        os.makedirs(args.make_synthetic, exist_ok=True)
        written = []
        for stem, kind, ang, side, dur in SYNTHETIC:
            rec = im.synthetic(runner, kind, ang, side, u0=v0, alpha=1.0, dt=SYNTHETIC_DT, approach_s=SYNTHETIC_APPROACH,
                               duration_s=dur, steer=steer)
            im.add_noise(rec, rng, args.noise)
            path = os.path.join(args.make_synthetic, stem + ".csv")
            trial_csv.write(path, rec, [f"synthetic trial by scripts/identify --make-synthetic: vessel {args.vessel} "
                                        f"(vessel.preset = {base['vessel.preset']}), its own hull coefficients",
                                        f"noise (seed {args.seed}, x {args.noise:g}): " + ", ".join(
                                            f"{k} {v:g}" for k, v in im.NOISE.items()) + " (SI)"])
            written.append(path)
        return {"files": written}
    finally:
        runner.close()


def start_values(args, runner, free: list) -> dict:
    """The free coefficients' start: --perturb, or --start (a value given by --set is kept either
    way: the estimate keeps an explicit value, section 5)."""
    if args.perturb is not None:
        pre = im.coefficients(runner, free, "preset")
        return {n: v * (1.0 + args.perturb) for n, v in pre.items()}
    return im.coefficients(runner, free, args.start)


def identify(args, md_vars) -> dict:
    t_start = time.monotonic()
    if not args.files:
        raise UsageError("no recorded maneuver given (FILE ...)")
    base = base_parameters(args, md_vars)
    recs = load_records(args.files, args.interval)
    if args.duration is not None:
        if not args.duration > 0:
            raise UsageError("--duration must be > 0")
        recs = [trial_csv.truncate(r, args.duration) for r in recs]
    held = load_records(args.validate, None) if args.validate else []  # as recorded: the execute not moved
    weights = channel_weights(recs, args.channels, sigmas(args))
    probe = im.Runner(args.fmu, base)
    try:
        hull_model = int(probe.read(["hull.model"])["hull.model"])
        free = [n.strip() for n in args.free.split(",")] if args.free else DEFAULT_FREE[hull_model]
        for n in free:
            if n not in md_vars or md_vars[n].causality != "parameter" or md_vars[n].type != "Real":
                raise UsageError(f"--free {n}: not a Real parameter of the FMU")
        rest = [n for n in im.hull_names(hull_model) if n not in free]
        fixed = im.coefficients(probe, rest, args.base)
        fixed.update({k: v for k, v in base.items() if k in rest})
        theta0 = start_values(args, probe, free)
        length = probe.read(["ship.L"])["ship.L"]
    finally:
        probe.close()
    log = (lambda s: print(s, file=sys.stderr)) if args.json else print
    log(f"fitting {', '.join(free)} to {len(recs)} record(s), {sum(len(r.time) for r in recs)} samples; the other "
        f"{len(rest)} hull coefficients from the {args.base}")
    prob = fit.Problem(args.fmu, base, recs, free, fixed, weights, args.jobs)
    try:
        th0 = np.array([theta0[n] for n in free])
        res = fit.levenberg_marquardt(prob, th0, max_iter=args.max_iter, log=log)
        stats = fit.statistics(res)
        start_sims = prob.simulate([th0])[0]
        rms0 = fit.rms_per_channel(prob, start_sims, prob.pose0)
        rms1 = fit.rms_per_channel(prob, res["sims"], res["pose"])
    finally:
        prob.close()
    out = {"vessel": args.vessel, "base": args.base, "free": free, "records": [r.name for r in recs],
           "samples": stats["n"], "iterations": res["iterations"], "cost_start": res["history"][0], "cost": res["cost"],
           "residual_variance": stats["s2"],
           "coefficients": {n: {"start": float(th0[i]), "fitted": float(res["theta"][i]), "sd": float(stats["sd"][i]),
                                "ci95": float(stats["ci95"][i])} for i, n in enumerate(free)},
           "correlation": [[float(x) for x in row] for row in stats["corr"]],
           "rms_start": rms0, "rms": rms1}
    plots = [(f"fitted: {r.name}", r.time, {"measured": r.measured, "start": t0, "fitted": t1})
             for r, t0, t1 in zip(recs, prob.tracks(start_sims, prob.pose0), prob.tracks(res["sims"], res["pose"]))]
    if held:
        out["validation"] = validate(args, base, fixed, free, th0, res["theta"], held, length, plots)
    if args.plot:
        from electricship import identify_plot

        identify_plot.plot(args.plot, plots, length)
        out["plot"] = args.plot
    out["runtime_s"] = time.monotonic() - t_start
    out["fmu_runs"] = prob.runs
    return out


def zigzag_run(runner, rec, meas: dict, values: dict, length: float) -> dict:
    """A held-out zig-zag predicted as the test is run: the model's own heading reverses the
    command (identify_model.synthetic at the record's sample step, execute, approach speed,
    telegraph and check angle), not a replay of the record's rudder, which reversed at the
    times the measured heading crossed the check angle."""
    i0 = execute_index(rec)
    steer = rec.steering()
    u0 = rec.measured.get("ship.u", rec.measured.get("ship.speed"))
    alpha = float(rec.commands.get("propulsion[1].alpha_set", rec.commands.get("propulsion[2].alpha_set"))[0])
    dt = float(np.median(np.diff(rec.time)))
    sim = im.synthetic(runner, "zigzag", meas["check_deg"], meas["side"],
                       u0=float(u0[0]) if u0 is not None and u0[0] > 0 else runner.service_speed(),
                       alpha=alpha, dt=dt, approach_s=float(rec.time[i0] - rec.time[0]),
                       duration_s=float(rec.time[-1] - rec.time[i0]),
                       steer="rudder.angle_set" if steer == "rudder.angle_set" else "pods", values=values)
    return indicators(sim, sim.measured, length), im.to_record_frame(rec, sim.measured)


def validate(args, base, fixed, free, th0, th1, held, length, plots: list) -> dict:
    runner = im.Runner(args.fmu, base)
    try:
        out = {}
        for rec in held:
            meas = indicators(rec, rec.measured, length)
            pred, tracks = {}, {"measured": rec.measured}
            for label, th in (("start", th0), ("fitted", th1)):
                values = {**fixed, **dict(zip(free, map(float, th)))}
                if meas["maneuver"] == "zigzag":
                    pred[label], tracks[label] = zigzag_run(runner, rec, meas, values, length)
                    tracks[label]["time"] = rec.time[0] + np.arange(len(tracks[label]["ship.psi"])) * float(np.median(np.diff(rec.time)))
                else:
                    tracks[label] = runner.simulate(rec, values)
                    pred[label] = indicators(rec, tracks[label], length)
            out[rec.name] = {"measured": meas, "predicted_start": pred["start"], "predicted": pred["fitted"],
                             "error_start": compare(meas, pred["start"]), "error": compare(meas, pred["fitted"])}
            plots.append((f"held out: {rec.name}", rec.time, tracks))
        return out
    finally:
        runner.close()


def fmt_report(out: dict) -> str:
    names = out["free"]
    lines = [f"{len(out['records'])} record(s) ({', '.join(out['records'])}), {out['samples']} weighted residuals; "
             f"{out['iterations']} iterations, {out['fmu_runs']} FMU runs, {out['runtime_s']:.1f} s",
             f"cost {out['cost_start']:.6g} -> {out['cost']:.6g}; residual variance s^2 = {out['residual_variance']:.4g} "
             "(1 when the residuals are the --sigma noise)", "",
             f"{'coefficient':<14}{'start':>12}{'fitted':>12}{'+- 95 %':>11}"]
    for n in names:
        c = out["coefficients"][n]
        lines.append(f"{n:<14}{c['start']:>12.5g}{c['fitted']:>12.5g}{c['ci95']:>11.3g}")
    short = [n.split(".", 1)[-1][:9] for n in names]
    lines += ["", "correlation", " " * 14 + "".join(f"{n:>10}" for n in short)]
    for n, row in zip(names, out["correlation"]):
        lines.append(f"{n:<14}" + "".join(f"{x:>10.3f}" for x in row))
    lines += ["", "RMS residual per record and channel (start -> fitted; deg, deg/s, m/s, m)"]
    for rec, chans in out["rms"].items():
        parts = []
        for c, v in chans.items():
            f = 180.0 / math.pi if c in ("ship.psi", "ship.r") else 1.0
            parts.append(f"{c} {out['rms_start'][rec][c] * f:.3g} -> {v * f:.3g}")
        lines.append(f"  {rec}: " + ", ".join(parts))
    for rec, v in out.get("validation", {}).items():
        m = v["measured"]
        keys = [k for k in m if k.endswith("_L") or k.endswith("_deg") and k != "check_deg"]
        lines += ["", f"held out: {rec} ({m['maneuver']}{' ' + format(m['check_deg'], 'g') if 'check_deg' in m else ''}, "
                      f"{m.get('side', '')}): measured / predicted from the start / fitted"]
        if "note" in m:
            lines.append(f"  {m['note']}")
        for k in keys:
            val = lambda d: "n/a" if d.get(k) is None else f"{d[k]:.3f}"  # noqa: E731
            e = v["error"].get(k.replace("_L", "_pct") if k.endswith("_L") else k)
            unit = "%" if k.endswith("_L") else " deg"
            lines.append(f"  {k:<22}{val(m):>9}{val(v['predicted_start']):>9}{val(v['predicted']):>9}"
                         + ("" if e is None else f"   error {e:+.2f}{unit}"))
    return "\n".join(lines)


def stdout_to_stderr():
    """--json: stdout carries the JSON object only. The FMU's log messages (fmpy prints them on
    stdout, also in the worker processes) go to stderr; returns the original stdout."""
    sys.stdout.flush()
    real = os.fdopen(os.dup(1), "w")
    os.dup2(2, 1)
    return real


def main(argv=None) -> int:
    args = parser().parse_args(argv)
    import fmpy

    out_file = stdout_to_stderr() if args.json else sys.stdout

    try:
        md_vars = {v.name: v for v in fmpy.read_model_description(args.fmu, validate=False).modelVariables}
    except Exception as exc:  # a missing or broken FMU
        print(f"scripts/identify: {args.fmu}: {exc}", file=sys.stderr)
        return 2
    try:
        if args.make_synthetic:
            out = make_synthetic(args, md_vars)
            print(json.dumps(out, indent=1) if args.json else "\n".join(f"wrote {p}" for p in out["files"]), file=out_file)
            return 0
        out = identify(args, md_vars)
    except (UsageError, trial_csv.TrialFormatError, im.SimulationError, KeyError) as exc:
        print(f"scripts/identify: {exc}", file=sys.stderr)
        return 2
    print(json.dumps(out, indent=1) if args.json else fmt_report(out), file=out_file)
    out_file.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main())
