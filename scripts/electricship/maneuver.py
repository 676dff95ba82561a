#!/usr/bin/env python3
"""The main job: the paper's maneuver (docs/model.md §16a) for K_TR = 0.05 ... 0.25 through fmpy.

Writes one CSV of results per run (out/maneuver_KTR_<k>.csv), prints the table of the steady
circulation diameter D_C, tactical diameter, advance and transfer (in ship lengths), the electrical
report of every run (docs/model.md §15: peak currents, lowest and highest voltage and frequency, trips, and
the verdict: carried within the limits and the closest limit, or which limit was crossed and when),
and draws the paper's Fig. 6 (tracks) and Fig. 7 (mode indicators at K_TR = 0.15) as PNG files in out/
(fig6_tracks.png, fig7_mode_indicators.png). A run off the defaults names its files by what differs,
so that it never overwrites the main job's: --n-online 1 adds _sets1, --interval 0.1 _dt0.1,
--stop-T 50 _T50 (out/maneuver_KTR_0.15_sets1.csv, out/fig6_tracks_sets1.png ...), --vessel FILE
the file's name first (--vessel myship.ssv: out/maneuver_KTR_0.15_myship.csv); every path
written is printed.

Usage: scripts/run-maneuver [--vessel FILE] [--ktr 0.05 0.10 ...] [--n-online 1|2] [--interval S] [--stop-T T] [--out DIR] [--fmu PATH] [--no-plots]
"""
from __future__ import annotations

import argparse
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))


def parser() -> argparse.ArgumentParser:
    """The command line (stdlib only, so that --help answers before anything is installed)."""
    ap = argparse.ArgumentParser(prog="scripts/run-maneuver", description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    ap.add_argument("--ktr", type=float, nargs="+", default=[0.05, 0.10, 0.15, 0.20, 0.25],
                    help="thruster power ratios K_TR to run")
    ap.add_argument("--out", default=os.path.join(REPO, "out"), help="directory of the CSV files and figures")
    ap.add_argument("--fmu", default=os.path.join(REPO, "target", "fmu", "ElectricShip.fmu"), help="the FMU to run")
    ap.add_argument("--interval", type=float, default=0.5,
                    help="communication step (s); the report's extremes are tracked inside the FMU and do not depend on it")
    ap.add_argument("--n-online", type=int, default=2, choices=(1, 2), help="generator sets on the bus")
    ap.add_argument("--stop-T", type=float, default=65.0,
                    help="where 180° of heading change comes after the paper's T = 40, continue the run to this "
                         "relative time for the tactical diameter (40: do not)")
    ap.add_argument("--no-plots", action="store_true", help="skip Fig. 6 and Fig. 7")
    ap.add_argument("--vessel", metavar="FILE", default=None,
                    help="a vessel file (.ssv, docs/vessel-file.md): the paper's maneuver of that ship, its name (the "
                         "file's stem) in the files' names (default: the example vessel, the FMU's start values)")
    return ap


if __name__ == "__main__" and {"-h", "--help"} & set(sys.argv[1:]):
    parser().print_help()
    sys.exit(0)

import numpy as np  # noqa: E402

from electricship import figures  # noqa: E402
from electricship import scenarios  # noqa: E402
from electricship import trials  # noqa: E402

OUTPUTS = [
    "ship.x", "ship.y", "ship.psi", "ship.u", "ship.v", "ship.r", "ship.speed", "ship.drift", "ship.T",
    "genset[1].omega_pu", "genset[1].M_D_pu", "genset[1].M_G_pu", "genset[1].I_pu", "genset[1].P",
    "bus.U_pu", "bus.f",
    "propulsion[1].omega_pu", "propulsion[1].M_pu", "propulsion[1].I_pu", "propulsion[1].thrust",
    "propulsion[2].omega_pu", "propulsion[2].M_pu", "propulsion[2].I_pu",
    "bowThruster.omega_pu", "bowThruster.M_pu", "bowThruster.I_pu", "bowThruster.thrust",
    "bowThruster.side_force", "bowThruster.yaw_moment",
    "maneuver.advance", "maneuver.transfer", "maneuver.tactical_diameter", "maneuver.turning_diameter",
]
# the electrical report's outputs (scripts/electricship/scenarios.py) and the figures' (scripts/electricship/figures.py)
OUTPUTS += [n for n in scenarios.ELECTRICAL + figures.OUTPUTS if n not in OUTPUTS]


def start_value(md, name: str) -> float:
    for v in md.modelVariables:
        if v.name == name:
            return float(v.start)
    raise KeyError(name)


def run(fmu: str, k_tr: float, extra: dict | None = None, output_interval: float = 0.5, n_online: int = 2,
        stop_T: float = trials.T_END):
    """Runs the paper's maneuver at one K_TR with `n_online` sets on the bus to relative time `stop_T`
    (the inputs held after T = 40); `extra`: more start values (a vessel file's: its ship.L, ship.v0 and
    bowThruster.pd_max then time the maneuver); returns (result, length, v0)."""
    import fmpy

    md = fmpy.read_model_description(fmu)
    extra = extra or {}
    length, v0, pd_max = (float(extra.get(n, start_value(md, n))) for n in ("ship.L", "ship.v0", "bowThruster.pd_max"))
    table = trials.paper_maneuver_table(length, v0, pd_max)
    table["plant.n_online"] = n_online
    starts = dict(extra)
    starts["plant.K_TR"] = k_tr
    stop = stop_T * length / v0
    table[-1]["time"] = max(float(table[-1]["time"]), stop)
    res = trials.simulate(fmu, table, starts, OUTPUTS, stop, output_interval)
    return res, length, v0


def run_tag(args) -> str:
    """The files' suffix of a run off the defaults ("" for the main job): _sets<n>, _dt<s>, _T<T>."""
    d = {a.dest: a.default for a in parser()._actions}
    tag = f"_{os.path.splitext(os.path.basename(args.vessel))[0]}" if args.vessel else ""
    tag += f"_sets{args.n_online}" if args.n_online != d["n_online"] else ""
    tag += f"_dt{args.interval:g}" if args.interval != d["interval"] else ""
    return tag + (f"_T{args.stop_T:g}" if args.stop_T != d["stop_T"] else "")


def load_vessel(args) -> dict:
    """The start values of --vessel FILE (electricship/vessel_file.py validates it: the run stops with
    every problem named), {} for the example vessel."""
    if not args.vessel:
        return {}
    from electricship import vessel_file

    return vessel_file.load_or_exit(args.vessel, args.fmu, "scripts/run-maneuver").values


def written(path: str) -> str:
    """`path` as printed, saying when it replaced a file (of the same run: the names differ otherwise)."""
    return os.path.relpath(path) + (" (replaced the earlier file of this run)" if os.path.exists(path) else "")


def main(argv=None) -> int:
    args = parser().parse_args(argv)
    tag = run_tag(args)
    import fmpy

    os.makedirs(args.out, exist_ok=True)
    md = fmpy.read_model_description(args.fmu)
    vessel = load_vessel(args)
    sv = figures.start_values(md)
    sv.update({k: float(x) for k, x in vessel.items()})
    runs, tracks, rows = [], [], []
    for k_tr in args.ktr:
        t0 = time.perf_counter()
        res, length, v0 = run(args.fmu, k_tr, vessel, output_interval=args.interval, n_online=args.n_online)
        wall = time.perf_counter() - t0
        csv_path = os.path.join(args.out, f"maneuver_KTR_{k_tr:.2f}{tag}.csv")
        shown = written(csv_path)
        trials.write_table(csv_path, res)
        rel = trials.indicators(res["time"], res["ship.x"], res["ship.y"], res["ship.psi"], length, v0).in_lengths(length)
        sim_t = float(res["time"][-1])
        print(f"run K_TR = {k_tr:.2f}: {sim_t:.1f} s simulated in {wall:.2f} s wall "
              f"({sim_t / wall:.0f}x real time) -> {shown}", flush=True)
        track = res
        if not np.isfinite(rel.tactical_diameter) and args.stop_T > trials.T_END:
            # 180 deg not reached by T = 40: the same maneuver, continued (inputs held), for the
            # tactical diameter, and for advance and transfer where 90 deg too came after T = 40;
            # D_C stays the paper's run's (its fit window ends at T = 40)
            track, _, _ = run(args.fmu, k_tr, vessel, output_interval=args.interval, n_online=args.n_online,
                              stop_T=args.stop_T)
            ext = trials.indicators(track["time"], track["ship.x"], track["ship.y"], track["ship.psi"], length, v0)
            rel.tactical_diameter = ext.tactical_diameter / length
            if not np.isfinite(rel.advance):
                rel.advance, rel.transfer = ext.advance / length, ext.transfer / length
            print(f"  continued to T = {args.stop_T:g} for the tactical diameter", flush=True)
        rows.append((k_tr, rel))
        runs.append((k_tr, res))
        tracks.append((k_tr, track))
    print()
    print("Paper's maneuver (docs/model.md §16a), measured from T = 15, in ship lengths L; the bow thruster")
    print("is re-rated by K_TR: P = K_TR x 3240 kW (both propulsion motors), D ~ sqrt(P) at constant tip speed")
    print(f"{'K_TR':>6} {'thruster':>9} {'D_C':>6} {'tactical':>9} {'advance':>8} {'transfer':>9}")
    for k_tr, rel in rows:
        def f(v, w=8):
            return f"{v:{w}.2f}" if np.isfinite(v) else " " * (w - 3) + "n/r"
        p_thr, _ = figures.thruster_rating(sv, k_tr)
        print(f"{k_tr:6.2f} {p_thr / 1e3:6.0f} kW {f(rel.turning_diameter, 6)} {f(rel.tactical_diameter, 9)} "
              f"{f(rel.advance)} {f(rel.transfer, 9)}")
    print(f"(D_C: circle over {trials.T_FIT[0]:g} <= T <= {trials.T_FIT[1]:g}; the tactical diameter (and advance and "
          f"transfer where 90° comes after T = 40) from the run continued to T = {args.stop_T:g}; n/r: not reached)")
    print()
    print(f"Electrical report (docs/model.md §15, §16b), {args.n_online} generator set(s) on the bus, T = 0 ... 40; "
          "extremes tracked inside the FMU at every step (independent of --interval)")
    for k_tr, res in runs:
        for line in scenarios.electrical_report(res, md, {**vessel, "plant.K_TR": k_tr}, f"K_TR = {k_tr:.2f}"):
            print(line)
    if args.no_plots:
        return 0
    f6 = os.path.join(args.out, f"fig6_tracks{tag}.png")
    shown = written(f6)
    drawn = figures.figure6(tracks, sv, f6)
    print(f"Fig. 6 (K_TR = {', '.join(f'{k:.2f}' for k in drawn)}) -> {shown}")
    if any(abs(k - figures.FIG7_KTR) < 1e-9 for k in args.ktr):
        res7, _, _ = run(args.fmu, figures.FIG7_KTR, vessel, output_interval=figures.FIG7_INTERVAL, n_online=args.n_online)
        f7 = os.path.join(args.out, f"fig7_mode_indicators{tag}.png")
        shown = written(f7)
        limits = scenarios.settings(md, {**vessel, "plant.K_TR": figures.FIG7_KTR})
        figures.figure7(res7, sv, limits, figures.FIG7_KTR, args.n_online, f7)
        print(f"Fig. 7 (K_TR = {figures.FIG7_KTR:.2f}, its own run sampled every {figures.FIG7_INTERVAL} s) -> "
              f"{shown}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
