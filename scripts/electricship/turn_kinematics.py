#!/usr/bin/env python3
"""The steady turn's kinematics: drift angle, pivot point, speed loss (docs/mmg.md section 7a).

Runs the FMU's steady 35 deg turn at service speed and reads, once the turn has settled, the
FMU's own body-frame outputs ship.u, ship.v (at the hull's reference point: G for the paper's
hull, midship for the MMG hull) and ship.r:

* drift angle beta = atan(-v/u) at the reference point (deg; the FMU's ship.drift alongside);
* pivot point x_p = -v/r: where on the centreline the sway velocity is zero, forward of the
  reference point, in ship lengths L (0.5 L = the bow); a steady turn has x_p = R sin(beta),
  R the turning radius of the reference point, U/r (printed as a check; 2R beside the FMU's own
  circle fit of the track over the same window, maneuver.turning_diameter: equal when settled);
* speed loss: U = sqrt(u^2 + v^2) in the steady turn over the approach speed.

The runs (RUNS): the example vessel (vessel.preset = 0) with the paper's hull (hull.model = 0, C66
calibrated; and with its a-priori C66, hull::estimate's cross-flow value 0.8394) and with the MMG hull (hull.model = 1, the example vessel's mmg.* defaults), both pods at
35 deg to starboard at the telegraph alpha = 1; and KVLCC2 (vessel.preset = 1, captive-model
coefficients, validated against MARIN's free-running tests, docs/mmg.md section 6.1) with its rudder
at 35 deg, as a ship whose hull is measured. Each starts in the steady straight run (init.steady,
vessel.u_start = ship.v0), runs APPROACH_LV ship-length times L/v0 straight, puts the pods or the
rudder over with maneuver.start, and runs TURN_LV more; the steady values are the means over the
last WINDOW_LV (their spread is printed: a settled turn's is small).

Prints a table (or --json); writes nothing.

Usage: .venv/bin/python -m electricship.turn_kinematics [--json] [--fmu PATH] [--run paper mmg kvlcc2 ...]
"""
from __future__ import annotations

import argparse
import contextlib
import json
import math
import sys

from electricship import venv_python  # noqa: E402

if __name__ == "__main__":
    venv_python.help_first(__doc__)
    venv_python.ensure()

APPROACH_LV, TURN_LV, WINDOW_LV = 2.0, 60.0, 10.0  # in L/v0
STEPS_PER_LV = 10
AZIMUTH_DEG = 35.0
RUNS = {
    "paper": {"title": "example vessel, paper hull (C66 calibrated), pods 35 deg",
              "starts": {"vessel.preset": 0, "hull.model": 0}, "steer": "pods"},
    "paper-apriori": {"title": "example vessel, paper hull with the a-priori C66 = 0.8394, pods 35 deg",
                      "starts": {"vessel.preset": 0, "hull.model": 0, "hull.C66": 0.8394}, "steer": "pods"},
    "mmg": {"title": "example vessel, MMG hull (its mmg.* defaults), pods 35 deg",
            "starts": {"vessel.preset": 0, "hull.model": 1}, "steer": "pods"},
    "kvlcc2": {"title": "KVLCC2, captive-model MMG hull, rudder 35 deg",
               "starts": {"vessel.preset": 1}, "steer": "rudder"},
}


def steady_turn(ship, run: dict) -> dict:
    """One run (module doc): the steady turn's kinematics from the FMU's outputs."""
    ship.reset()
    ship.slave.setupExperiment(startTime=0.0)
    for k, v in {**run["starts"], "propulsion[1].alpha_set": 1.0, "propulsion[2].alpha_set": 1.0}.items():
        ship.set(k, v)
    ship.slave.enterInitializationMode()
    v0 = ship.get("ship.v0")  # the preset's
    ship.set("vessel.u_start", v0)  # the steady start's first guess (a fixed parameter: settable here)
    # the FMU's own circle fit of the track over the same window (T = t v0 / L)
    ship.set("maneuver.fit_T_start", APPROACH_LV + TURN_LV - WINDOW_LV)
    ship.set("maneuver.fit_T_end", APPROACH_LV + TURN_LV)
    ship.slave.exitInitializationMode()
    ship.t = 0.0
    length = ship.get("ship.L")
    lv = length / v0
    h = lv / STEPS_PER_LV
    for _ in range(int(APPROACH_LV * STEPS_PER_LV)):
        ship.step(h)
    u_approach = math.hypot(ship.get("ship.u"), ship.get("ship.v"))
    a = math.radians(AZIMUTH_DEG)
    if run["steer"] == "rudder":
        ship.set("rudder.angle_set", a)
    else:
        ship.set("propulsion[1].azimuth_set", a)
        ship.set("propulsion[2].azimuth_set", a)
    ship.set("maneuver.start", True)
    samples = []
    n_turn, n_window = int(TURN_LV * STEPS_PER_LV), int(WINDOW_LV * STEPS_PER_LV)
    for i in range(n_turn):
        ship.step(h)
        if i >= n_turn - n_window:
            samples.append({k: ship.get(f"ship.{k}") for k in ("u", "v", "r", "drift")})
    mean = {k: sum(s[k] for s in samples) / len(samples) for k in samples[0]}
    pivots = [-s["v"] / s["r"] / length for s in samples]
    u, v, r = mean["u"], mean["v"], mean["r"]
    speed = math.hypot(u, v)
    beta = math.atan2(-v, u)
    radius = speed / abs(r)
    return {
        "title": run["title"], "length_m": length, "v0_m_s": v0, "approach_speed_m_s": u_approach,
        "drift_deg": math.degrees(beta), "drift_output_deg": math.degrees(mean["drift"]),
        "pivot_L": -v / r / length, "pivot_spread_L": max(pivots) - min(pivots),
        "pivot_from_bow_L": 0.5 - (-v / r / length),
        "radius_L": radius / length, "R_sin_beta_L": radius * math.sin(abs(beta)) / length,
        "turning_diameter_fit_L": ship.get("maneuver.turning_diameter") / length,
        "speed_ratio": speed / u_approach, "yaw_rate_deg_s": math.degrees(r),
    }


def measure(fmu: str, keys) -> dict:
    from electricship import fmu_instance

    ship = fmu_instance.ShipFmu(fmu, "kinematics")
    try:
        with contextlib.redirect_stdout(sys.stderr):  # fmpy prints the FMU's log messages
            return {k: steady_turn(ship, RUNS[k]) for k in keys}
    finally:
        ship.close()


def table(out: dict) -> list[str]:
    lines = [f"{'run':13s} {'drift':>7s} {'pivot/L':>8s} {'from bow/L':>10s} {'R/L':>6s} {'R sin b/L':>9s} "
             f"{'U/U_0':>6s} {'D_fit/L':>7s}  title"]
    for k, r in out.items():
        lines.append(f"{k:13s} {r['drift_deg']:7.1f} {r['pivot_L']:8.3f} {r['pivot_from_bow_L']:10.3f} "
                     f"{r['radius_L']:6.3f} {r['R_sin_beta_L']:9.3f} {r['speed_ratio']:6.3f} {r['turning_diameter_fit_L']:7.3f}  "
                     f"{r['title']}")
    return lines


def main(argv=None) -> int:
    from electricship import fmu_instance

    ap = argparse.ArgumentParser(prog="python -m electricship.turn_kinematics", description=__doc__.split("\n\n")[0],
                                 epilog=__doc__.split("\n\n", 1)[1], formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--run", nargs="+", choices=tuple(RUNS), default=list(RUNS), help="the runs (default all)")
    ap.add_argument("--json", action="store_true", help="one JSON object instead of the table")
    ap.add_argument("--fmu", default=None, help="the FMU (default target/fmu/ElectricShip.fmu or $ELECTRIC_SHIP_FMU)")
    args = ap.parse_args(argv)
    out = measure(args.fmu or fmu_instance.default_fmu(), args.run)
    print(json.dumps(out, indent=1) if args.json else "\n".join(table(out)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
