#!/usr/bin/env python3
"""ElectricShip's SSP 1.0 package (target/fmu/ElectricShip.ssp, built by scripts/build-fmu) in
the two SSP masters: OSP libcosim (libcosimpy) and Ecos (ecospy).

The package holds SystemStructure.ssd (the example vessel, parameter set ExampleVessel.ssv) and
KTR025.ssd (the same ship with a bow thruster of power share K_TR = 0.25, KTR025.ssv) and
KVLCC2.ssd (the KVLCC2 tanker: KVLCC2.ssv is the vessel file vessels/kvlcc2.ssv, vessel.preset = 1
and every parameter at the preset's value). Both masters
run each configuration for 20 s in steps of 0.5 s and print the end state: the example vessel
with the pods at alpha = 0.3 and the bow thruster started at full pitch (gamma = 1, P/D = 1);
KVLCC2 at full telegraph (both circuits alpha = 1) with the rudder at 35 deg starboard from t = 0: it
starts in that steady turn (init.steady solves the operating point of the initial inputs: about
2.9 m/s, down from the 15.5 kn of its straight run).

libcosim opens the .ssp (SystemStructure.ssd) or any .ssd of the unpacked package; Ecos 0.7
opens only SystemStructure.ssd and applies a parameter set only when init() names it, so for
KTR025 and KVLCC2 the script unpacks the package and puts their .ssd in the place of SystemStructure.ssd.
Usage: .venv/bin/python examples/ssp_run.py [--json]     (--json: one JSON line, for the tests)
"""

from __future__ import annotations

import json
import math
import shutil
import sys
import tempfile
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SSP = ROOT / "target" / "fmu" / "ElectricShip.ssp"
H, N = 0.5, 40
EXAMPLE_INPUTS = {"propulsion[1].alpha_set": 0.3, "propulsion[2].alpha_set": 0.3,
                  "bowThruster.gamma_set": 1.0, "bowThruster.pitch_set": 1.0}
# KVLCC2's two propulsion circuits drive its one shaft in tandem (docs/mmg.md §3): equal commands
KVLCC2_INPUTS = {"propulsion[1].alpha_set": 1.0, "propulsion[2].alpha_set": 1.0, "rudder.angle_set": math.radians(35.0)}
WATCHED = ["ship.L", "plant.K_TR", "ship.u", "ship.v", "ship.r", "bowThruster.thrust", "propulsion[1].thrust",
           "bus.f"]
# parameter set -> (its .ssd, the inputs of the run)
CONFIGS = {"ExampleVessel": ("SystemStructure.ssd", EXAMPLE_INPUTS), "KTR025": ("KTR025.ssd", EXAMPLE_INPUTS),
           "KVLCC2": ("KVLCC2.ssd", KVLCC2_INPUTS)}


def run_libcosim(ssd_or_ssp: Path, inputs: dict) -> dict:
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    log_output_level(CosimLogLevel.ERROR)
    ns = 1_000_000_000
    ex = CosimExecution.from_ssp_file(ssp_path=str(ssd_or_ssp), step_size=round(H * ns))
    ship = ex.slave_index_from_instance_name("ship")
    vr = {v.name.decode(): v.reference for v in ex.slave_variables(ship)}
    for name, value in inputs.items():
        ex.real_initial_value(ship, vr[name], value)
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    assert ex.simulate_until(target_time=round(N * H * ns)), "libcosim failed"
    return dict(zip(WATCHED, obs.last_real_values(ship, [vr[n] for n in WATCHED])))


def run_ecos(package_dir: Path, parameter_set: str, inputs: dict) -> dict:
    from ecospy.EcosSimulation import EcosSimulation
    with EcosSimulation(ssp_path=str(package_dir), step_size=H) as sim:
        sim.init(parameter_set=parameter_set)
        for name, value in inputs.items():
            sim.set_real("ship::" + name, value)
        sim.step(N)
        values = {name: sim.get_real("ship::" + name) for name in WATCHED}
        sim.terminate()
    return values


def main(argv: list[str]) -> int:
    if any(a in ("-h", "--help") for a in argv):
        print(__doc__)
        return 0
    if not SSP.is_file():
        print("error: build the package first: scripts/build-fmu", file=sys.stderr)
        return 1
    results = {}
    with tempfile.TemporaryDirectory() as tmp:
        for name, (ssd, inputs) in CONFIGS.items():
            unpacked = Path(tmp) / name
            zipfile.ZipFile(SSP).extractall(unpacked)
            results[f"libcosim:{name}"] = run_libcosim(SSP if ssd == "SystemStructure.ssd" else unpacked / ssd, inputs)
            if ssd != "SystemStructure.ssd":
                shutil.copy(unpacked / ssd, unpacked / "SystemStructure.ssd")
            results[f"ecos:{name}"] = run_ecos(unpacked, name, inputs)
    if "--json" in argv:
        print(json.dumps(results))
    else:
        print(f"ElectricShip.ssp after {N * H:g} s (example vessel: pods at alpha 0.3, bow thruster at full pitch; "
              "KVLCC2: alpha 1, rudder 35 deg)")
        print(f"{'':22s}" + "".join(f"{w:>20s}" for w in WATCHED))
        for key, values in results.items():
            print(f"{key:22s}" + "".join(f"{values[w]:20.10g}" for w in WATCHED))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
