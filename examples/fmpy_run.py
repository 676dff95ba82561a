#!/usr/bin/env python3
"""ElectricShip in fmpy: the paper's maneuver of the example vessel (scripts/paper-maneuver.csv:
both pods at alpha = 0.3, the bow thruster started at full pitch at T = 15), simulated with
fmpy.simulate_fmu in communication steps of 0.5 s; prints the end state and the FMU's own
maneuver indicators. Needs scripts/build-fmu first.
Usage: .venv/bin/python examples/fmpy_run.py [--json]     (--json: one JSON line, for the tests)
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FMU = ROOT / "target" / "fmu" / "ElectricShip.fmu"
TABLE = ROOT / "scripts" / "paper-maneuver.csv"
OUTPUTS = ["ship.x", "ship.y", "ship.psi", "ship.u", "bus.f", "bowThruster.thrust",
           "maneuver.advance", "maneuver.transfer", "maneuver.turning_diameter", "quality.f_min"]


def main(argv: list[str]) -> int:
    if any(a in ("-h", "--help") for a in argv):
        print(__doc__)
        return 0
    import fmpy
    import numpy as np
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
        for name, value in end.items():
            print(f"  {name:28s} {value: .6g}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
