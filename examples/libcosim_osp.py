#!/usr/bin/env python3
"""ElectricShip in OSP libcosim (libcosimpy) through an OSP system structure: a bridge
telegraph FMU (examples/osp/Telegraph.py, built here with pythonfmu) commands the pods through
OSP-IS variable-group connections, and reads pod 1's shaft signals (a Generic group) back
(examples/osp/OspSystemStructure.xml; ElectricShip's groups are in
target/fmu/ElectricShip_OspModelDescription.xml, which libcosim reads beside the FMU).

Runs 20 s in steps of 0.5 s with both pods at alpha = 0.3 and prints, at the end, what the ship
computed and what the telegraph received. Needs scripts/build-fmu first.
Usage: .venv/bin/python examples/libcosim_osp.py [--json]     (--json: one JSON line, for the tests)
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CONFIG = ROOT / "examples" / "osp" / "OspSystemStructure.xml"
NS = 1_000_000_000  # libcosim counts time in ns
T_END = 20.0
SHIP = ["ship.u", "propulsion[1].alpha_set", "propulsion[1].M_pu", "propulsion[1].omega_pu"]
TELEGRAPH = ["pod1_alpha", "pod1_torque", "pod1_speed", "pod1_power"]


def build_telegraph() -> None:
    subprocess.run([sys.executable, "-m", "pythonfmu", "build", "-f", str(ROOT / "examples/osp/Telegraph.py"),
                    "-d", str(ROOT / "target/examples")], check=True, capture_output=True)


def main(argv: list[str]) -> int:
    if any(a in ("-h", "--help") for a in argv):
        print(__doc__)
        return 0
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    if not (ROOT / "target/fmu/ElectricShip_OspModelDescription.xml").is_file():
        print("error: build the FMU first: scripts/build-fmu", file=sys.stderr)
        return 1
    build_telegraph()
    log_output_level(CosimLogLevel.ERROR)
    ex = CosimExecution.from_osp_config_file(osp_path=str(CONFIG))
    index = {ex.slave_index_from_instance_name(n): n for n in ("ship", "telegraph")}
    ship, telegraph = (next(i for i, n in index.items() if n == name) for name in ("ship", "telegraph"))
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    ok = ex.simulate_until(target_time=round(T_END * NS))

    def values(slave, names):
        vr = {v.name.decode(): v.reference for v in ex.slave_variables(slave)}
        return dict(zip(names, obs.last_real_values(slave, [vr[n] for n in names])))

    result = {"ok": bool(ok), "time": ex.status().current_time / NS,
              "ship": values(ship, SHIP), "telegraph": values(telegraph, TELEGRAPH)}
    if "--json" in argv:
        print(json.dumps(result))
    else:
        print(f"t = {result['time']:.1f} s (libcosim, OSP system structure)")
        for who in ("ship", "telegraph"):
            for name, value in result[who].items():
                print(f"  {who}.{name:28s} {value: .6g}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
