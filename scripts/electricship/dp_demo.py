#!/usr/bin/env python3
"""The OSP dp-ship demo (examples/osp/dp-ship/) in libcosim: the ideal-thruster demo as it
ships, and the same DP system with ElectricShip as the vessel's power and propulsion plant.

Scenario (both runs, 600 s by default): station keeping at the origin against OSOM's current and
waves, then at t = 200 s the reference generator's north way-point becomes 5 m, to be reached
at t = 300 s (the 5 m move north); the rest is station keeping at the new point.

Runs (each prints its figures; --json prints one JSON object instead):
  ideal      the demo's own system (SystemStructure.ssd = its OspSystemStructure.xml): ThMPC's
             commanded forces are OSOM's forces
  electric   ElectricShip in the loop (SystemStructure_ElectricShip.ssd): ThMPC's commands go
             to ElectricShip (vessel.preset = 2, hull.external, plant.thrust_control), its
             delivered thrusts and actual azimuths to OSOM, its delivered forces to the observer
  trip       electric, and generator set 2 trips at --trip-time (genset[2].trip_cmd; default 215 s,
             just before the move's largest demand, 240 kW at 217 s), PMS on
  trip-nopms the same trip with the power management out of service (pms.enabled = false)
  bow-start  electric without the bow thruster (its command held at 0) and set 2 taken off the
             bus at 120 s (plant.n_online = 1, one set holding station); at 150 s ThMPC's command
             reaches it and requests its start (thrust control): the PMS blocks it for want of
             spare power and starts the standby set; the start goes ahead once that set is on the bus

Figures: position error |(north, east) - reference| (RMS and largest), commanded vs delivered
thrust per thruster, and energy: for ElectricShip the electrical energy the sets delivered
(genset[1].E + genset[2].E) and the thrusters drew (propulsion[j].E_in, bowThruster.E_in,
sternThruster.E_in) at the end of the run, FMU outputs integrated inside the FMU at every
accepted integrator step and located event (docs/model.md section 16b.2), not from these
samples; for both, the ideal-propeller (actuator-disc, bollard) power of the delivered thrusts,
P = |T|^1.5 / sqrt(2 rho A) with OSOM's disc areas (12 m^2 main, 3.14 m^2 tunnel), integrated
here over the recorded samples (a figure of the thrusts OSOM receives, not of the FMU). Writes out/dp-ship/dp_<run>.csv, dp_demo.png (ideal and
electric) and dp_faults.png (electric and the fault runs).

Usage: scripts/dp-demo [--runs ideal,electric,trip,trip-nopms,bow-start] [--duration 600]
                       [--trip-time 215] [--out out/dp-ship] [--json]
"""
from __future__ import annotations

import argparse
import json
import os
import sys

from electricship import venv_python  # noqa: E402

venv_python.help_first(__doc__)
venv_python.ensure()

import numpy as np  # noqa: E402

from electricship import dp_cosim as d  # noqa: E402
from electricship import progress  # noqa: E402

T_SET_OFF = 120.0  # bow-start: set 2 taken off the bus (plant.n_online 2 -> 1)
T_BOW_REQUEST = 150.0  # bow-start: ThMPC's bow-thruster command reaches ElectricShip (start request)
RECOVERED_M = 0.01  # a fault run has recovered when its track is back within 1 cm of the no-fault one
RUNS = ("ideal", "electric", "trip", "trip-nopms", "bow-start")
CMD = ["ta.F1c", "ta.F2c", "ta.F3c"]
DELIVERED = ["ship.propulsion[1].thrust", "ship.propulsion[2].thrust", "ship.bowThruster.side_force"]
SET_ENERGY = ["genset[1].E", "genset[2].E"]
THRUSTER_ENERGY = ["propulsion[1].E_in", "propulsion[2].E_in", "bowThruster.E_in", "sternThruster.E_in"]


def run_one(kind: str, sc: d.Scenario, trip_time: float) -> dict:
    if kind == "ideal":
        return d.ideal_system().run(sc, d.RECORD)
    params: dict = {}
    events = list(sc.events)
    if kind in ("trip", "trip-nopms"):
        events.append((trip_time, "ship", "genset[2].trip_cmd", True))
        if kind == "trip-nopms":
            params["pms.enabled"] = False
    if kind == "bow-start":
        # no bow thruster until T_BOW_REQUEST: its command held at 0 (a non-zero one starts it)
        events += [(0.0, "ship", "bowThruster.thrust_set", 0.0), (T_SET_OFF, "ship", "plant.n_online", 1),
                   (T_BOW_REQUEST, "ship", "bowThruster.thrust_set", None)]
    s = d.electric_system(params)
    sc2 = d.Scenario(sc.t_end, sc.t_move, sc.x_wp, sc.t_reach, events)
    return s.run(sc2, {**d.RECORD, "ship": d.ES_RECORD}, record_bool={"ship": d.ES_BOOL})


def thrust_figures(r: dict, delivered: list[str]) -> dict:
    out = {}
    for k, (c, dl) in enumerate(zip(CMD, delivered), start=1):
        cmd, dv = r[c], r[dl]
        out[f"T{k}"] = {"cmd_mean_kN": float(np.mean(np.abs(cmd))) / 1e3, "del_mean_kN": float(np.mean(np.abs(dv))) / 1e3,
                        "cmd_max_kN": float(np.max(np.abs(cmd))) / 1e3, "del_max_kN": float(np.max(np.abs(dv))) / 1e3,
                        "rms_diff_kN": float(np.sqrt(np.mean((cmd - dv) ** 2))) / 1e3,
                        "max_shortfall_kN": float(np.max(np.abs(cmd) - np.abs(dv))) / 1e3}
    return out


def figures(kind: str, r: dict, trip_time: float, base: dict | None) -> dict:
    f = {"run": kind, "t_end_s": float(r["t"][-1]), "tracking": d.tracking(r),
         "tracking_move": d.tracking(r, t_from=200.0) if r["t"][-1] > 200.0 else None}
    delivered = CMD if kind == "ideal" else DELIVERED
    f["thrust"] = thrust_figures(r, delivered)
    f["ideal_propeller_energy_kWh"] = d.ideal_energy(r, delivered) / 3.6e6
    if kind != "ideal":
        p = r["ship.genset[1].P"] + r["ship.genset[2].P"]
        # the FMU's own energies at the last communication point (every one is a sample of them)
        f["set_energy_kWh"] = float(sum(r[f"ship.{v}"][-1] for v in SET_ENERGY)) / 3.6e6
        f["thruster_energy_kWh"] = float(sum(r[f"ship.{v}"][-1] for v in THRUSTER_ENERGY)) / 3.6e6
        f["set_power_max_kW"] = float(np.max(p)) / 1e3
        f["bus_f_Hz"] = [float(np.min(r["ship.bus.f"])), float(np.max(r["ship.bus.f"]))]
        f["bus_U_pu"] = [float(np.min(r["ship.bus.U_pu"])), float(np.max(r["ship.bus.U_pu"]))]
        late = r["t"] >= min(20.0, float(r["t"][-1]))  # after the bow thruster's soft start (3 ... 10 s)
        f["bus_f_Hz_from_20s"] = [float(np.min(r["ship.bus.f"][late])), float(np.max(r["ship.bus.f"][late]))]
        f["bus_U_pu_from_20s"] = [float(np.min(r["ship.bus.U_pu"][late])), float(np.max(r["ship.bus.U_pu"][late]))]
        f["blackout"] = bool(np.any(r["ship.pms.blackout"] > 0.5))
        f["pms_limiting_s"] = float(np.sum(r["ship.pms.limiting"] > 0.5) * (r["t"][1] - r["t"][0]))
    if kind in ("trip", "trip-nopms"):
        f["fault"] = fault_figures(r, trip_time, base)
    if kind == "bow-start":
        f["bow_start"] = bow_start_figures(r)
    return f


def position_error(r: dict) -> np.ndarray:
    return np.hypot(r["osom.q[1]"] - r["ref.x_ref"], r["osom.q[2]"] - r["ref.y_ref"])


def fault_figures(r: dict, t_trip: float, base: dict | None) -> dict:
    """The trip's effect, against the no-fault run `base` (same waves, same reference): the
    excursion is the largest distance between the two tracks from the trip on; the recovery
    time runs from the trip until that distance is back below RECOVERED_M or 10 % of its largest
    value, whichever is larger, for good (None: not by the end of the run). Also the largest position error from the trip on,
    how long the PMS limited the thrusters and the largest thrust shortfall."""
    after = r["t"] >= t_trip
    out = {"t_trip_s": t_trip, "error_max_after_trip_m": float(np.max(position_error(r)[after]))}
    if base is not None:
        dev = np.hypot(r["osom.q[1]"] - base["osom.q[1]"], r["osom.q[2]"] - base["osom.q[2]"])
        dev[~after] = 0.0
        peak = float(np.max(dev))
        out["excursion_m"] = peak
        out["t_excursion_s"] = float(r["t"][np.argmax(dev)])
        outside = np.nonzero(dev > max(RECOVERED_M, 0.1 * peak))[0]
        if peak == 0.0 or len(outside) == 0:
            out["recovery_s"] = 0.0
        elif outside[-1] == len(dev) - 1:
            out["recovery_s"] = None
        else:
            out["recovery_s"] = float(r["t"][outside[-1] + 1] - t_trip)
    lim = r["ship.pms.limiting"] > 0.5
    out["pms_limiting_s"] = float(np.sum(lim & after) * (r["t"][1] - r["t"][0]))
    short = np.maximum(np.abs(r["ta.F1c"]) - np.abs(r["ship.propulsion[1].thrust"]),
                       np.abs(r["ta.F2c"]) - np.abs(r["ship.propulsion[2].thrust"]))
    out["thrust_shortfall_max_kN"] = float(np.max(short[after])) / 1e3
    out["sets_online_end"] = int(r["ship.genset[1].online"][-1] + r["ship.genset[2].online"][-1])
    out["blackout_s"] = float(r["t"][np.argmax(r["ship.pms.blackout"] > 0.5)]) if np.any(r["ship.pms.blackout"] > 0.5) else None
    return out


def bow_start_figures(r: dict) -> dict:
    """When the start was blocked, when the standby set came on the bus, when the block was lifted
    (the first sample after the first blocked one that is not blocked) and when the soft starter
    had reached half voltage."""
    t = r["t"]
    blocked = r["ship.bowThruster.start_blocked"] > 0.5
    on2 = r["ship.genset[2].online"] > 0.5
    first = lambda m: float(t[np.argmax(m)]) if np.any(m) else None  # noqa: E731
    t_b = first(blocked)
    lifted = first(~blocked & (t > t_b)) if t_b is not None else None
    return {"blocked_from_s": t_b, "set2_online_s": first(on2 & (t > T_BOW_REQUEST)), "released_s": lifted,
            "spare_at_request_kW": float(r["ship.pms.spare_power"][np.searchsorted(t, T_BOW_REQUEST)]) / 1e3,
            "gamma_half_s": first(r["ship.bowThruster.gamma"] > 0.5), "blocked_s": float(np.sum(blocked) * (t[1] - t[0]))}


def write_csv(path: str, r: dict) -> None:
    cols = list(r)
    np.savetxt(path, np.column_stack([r[c] for c in cols]), delimiter=",", header=",".join(cols), comments="")


def read_csv(path: str) -> dict:
    a = np.genfromtxt(path, delimiter=",", names=True, deletechars="")
    return {n: np.asarray(a[n]) for n in a.dtype.names}


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(prog="scripts/dp-demo", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", default="ideal,electric,trip,trip-nopms,bow-start",
                    help="comma-separated runs to make (see Runs above; default: all five)")
    ap.add_argument("--duration", type=float, default=600.0, help="simulated time of each run (s; default 600)")
    ap.add_argument("--trip-time", type=float, default=215.0,
                    help="time of generator set 2's trip in the trip runs (s; default 215)")
    ap.add_argument("--out", default=os.path.join(d.REPO, "out", "dp-ship"),
                    help="folder of the CSV files and plots (default: out/dp-ship)")
    ap.add_argument("--json", action="store_true", help="print one JSON object of every run's figures instead of the text report")
    ap.add_argument("--reuse", action="store_true", help="read the runs from <out>/dp_<run>.csv when present (figures and plot only)")
    a = ap.parse_args(argv)
    runs = [k for k in a.runs.split(",") if k]
    bad = [k for k in runs if k not in RUNS]
    if bad:
        ap.error(f"unknown run(s) {bad}; choose from {RUNS}")
    os.makedirs(a.out, exist_ok=True)
    d.write_systems()
    sc = d.Scenario(t_end=a.duration)
    results, figs = {}, {}
    for k in runs:
        csv = os.path.join(a.out, f"dp_{k}.csv")
        if a.reuse and os.path.isfile(csv):
            results[k] = read_csv(csv)
        else:
            # a run takes minutes in libcosim: a line at its start and one every 10 s (stderr)
            with progress.heartbeat(f"dp-demo: run {k}, {a.duration:g} s simulated", stream=sys.stderr):
                results[k] = run_one(k, sc, a.trip_time)
            write_csv(csv, results[k])
        figs[k] = figures(k, results[k], a.trip_time, results.get("electric"))
        if not a.json:
            print(json.dumps(figs[k], indent=1))
    from electricship import dp_plot
    lim = dp_plot.limits(d.ES_FMU)
    main_runs = {k: results[k] for k in ("ideal", "electric") if k in results}
    if main_runs:
        dp_plot.plot(main_runs, figs, os.path.join(a.out, "dp_demo.png"), lim)
    fault_runs = {k: results[k] for k in ("electric", "trip", "trip-nopms", "bow-start") if k in results}
    if len(fault_runs) > 1 or (fault_runs and "electric" not in fault_runs):
        dp_plot.plot(fault_runs, figs, os.path.join(a.out, "dp_faults.png"), lim)
    if a.json:
        print(json.dumps(figs))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
