#!/usr/bin/env python3
"""ElectricShip in Ecos (ecospy): one model instance "ship" in an Ecos simulation structure,
communication steps of 0.5 s; both pods set to alpha = 0.3 after initialisation, 40 steps (20 s),
then the end state. Variables are addressed as "ship::<FMU variable name>". Needs
scripts/build-fmu first.
Usage: .venv/bin/python examples/ecos_run.py [--json]     (--json: one JSON line, for the tests)
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FMU = ROOT / "target" / "fmu" / "ElectricShip.fmu"
H, N = 0.5, 40
WATCHED = ["ship.u", "propulsion[1].omega_pu", "propulsion[1].M_pu", "bus.f", "genset[1].P"]


def main(argv: list[str]) -> int:
    if any(a in ("-h", "--help") for a in argv):
        print(__doc__)
        return 0
    from ecospy.EcosSimulation import EcosSimulation
    from ecospy.EcosSimulationStructure import EcosSimulationStructure
    if not FMU.is_file():
        print("error: build the FMU first: scripts/build-fmu", file=sys.stderr)
        return 1
    structure = EcosSimulationStructure()
    structure.add_model("ship", str(FMU))
    with EcosSimulation(structure=structure, step_size=H) as sim:
        sim.init()
        for name in ("propulsion[1].alpha_set", "propulsion[2].alpha_set"):
            sim.set_real("ship::" + name, 0.3)
        t = sim.step(N)
        end = {name: sim.get_real("ship::" + name) for name in WATCHED}
        sim.terminate()
    if "--json" in argv:
        print(json.dumps({"time": t, "end": end}))
    else:
        print(f"Ecos: t = {t:.1f} s")
        for name, value in end.items():
            print(f"  {name:28s} {value: .6g}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
