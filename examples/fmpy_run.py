#!/usr/bin/env python3
"""ElectricShip in fmpy: the paper's maneuver of the example vessel (scripts/paper-maneuver.csv:
both pods at alpha = 0.3, the bow thruster started at full pitch at T = 15), simulated with
fmpy.simulate_fmu in communication steps of 0.5 s; prints the end state and the FMU's own
maneuver indicators, each with its unit; an indicator not reached by the end reads "not reached"
with the heading turned (the FMU outputs 0 for it, maneuver.time_90 / time_180 = -1). Needs scripts/build-fmu first.
Usage: .venv/bin/python examples/fmpy_run.py [--json]     (--json: one JSON line, for the tests)
"""

from __future__ import annotations

import json
import sys

import numpy as np
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FMU = ROOT / "target" / "fmu" / "ElectricShip.fmu"
TABLE = ROOT / "scripts" / "paper-maneuver.csv"
OUTPUTS = ["ship.x", "ship.y", "ship.psi", "ship.u", "bus.f", "bowThruster.thrust",
           "maneuver.advance", "maneuver.transfer", "maneuver.tactical_diameter", "maneuver.turning_diameter",
           "maneuver.time_90", "maneuver.time_180", "maneuver.t_start", "quality.f_min"]
# the FMU outputs 0 for an indicator it has not reached yet (docs/variables.md): which crossing makes
# each known; -1 s until it happened (maneuver.time_90 / time_180), the fit's 0 m for D_C
REACHED_BY = {"maneuver.advance": ("maneuver.time_90", 90), "maneuver.transfer": ("maneuver.time_90", 90),
              "maneuver.tactical_diameter": ("maneuver.time_180", 180)}


def figures(result, units: dict) -> list[str]:
    """One line per output at the end: value and unit, or "not reached" with the heading turned."""
    end = {name: float(result[name][-1]) for name in OUTPUTS}
    t, t0 = float(result["time"][-1]), end["maneuver.t_start"]
    i0 = int(np.searchsorted(result["time"], t0 - 1e-9)) if t0 >= 0 else 0
    turned = abs(end["ship.psi"] - float(result["ship.psi"][i0])) * 180.0 / np.pi
    lines = []
    for name, value in end.items():
        unit = units.get(name, "")
        text = f"{value: .6g} {unit}".rstrip()
        if name in REACHED_BY and end[REACHED_BY[name][0]] < 0:
            text = (f"not reached (heading turned only {turned:.1f} deg of {REACHED_BY[name][1]} by t = {t:.1f} s, "
                    f"since maneuver.start at {t0:.1f} s)")
        elif name == "maneuver.turning_diameter" and value <= 0:
            text = "not reached (no circle fitted yet)"
        elif name in ("maneuver.time_90", "maneuver.time_180") and value < 0:
            text = f"not reached ({value:g} s: the FMU's marker)"
        lines.append(f"  {name:28s} {text}")
    return lines


def main(argv: list[str]) -> int:
    if any(a in ("-h", "--help") for a in argv):
        print(__doc__)
        return 0
    import fmpy
    if not FMU.is_file():
        print("error: build the FMU first: scripts/build-fmu", file=sys.stderr)
        return 1
    # the input table: time (s) and the FMU's inputs by name; fmpy holds each value until the next row
    raw = np.genfromtxt(TABLE, delimiter=",", names=True, deletechars="")
    stop = float(raw["time"][-1])
    result = fmpy.simulate_fmu(str(FMU), stop_time=stop, step_size=0.5, output_interval=0.5,
                               input=raw, output=OUTPUTS)
    end = {name: float(result[name][-1]) for name in OUTPUTS}
    if "--json" in argv:
        print(json.dumps({"time": float(result["time"][-1]), "rows": len(result), "end": end}))
    else:
        print(f"paper maneuver in fmpy {fmpy.__version__}: {len(result)} output points up to t = {stop:.1f} s")
        units = {v.name: v.unit or "" for v in fmpy.read_model_description(str(FMU)).modelVariables}
        units["ship.psi"] = units.get("ship.psi") or "rad"
        for line in figures(result, units):
            print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
