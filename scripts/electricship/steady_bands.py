#!/usr/bin/env python3
"""The first seconds of a run with its inputs held constant: the bands of bus frequency and
voltage, the speed and the generator sets' load (docs/model.md §16c, steady-state
initialisation).

  kvlcc2   vessel.preset = 1 (starts at 15.5 kn), both drives at alpha 1.0 (scripts/run-trial's
           approach telegraph), two sets on the bus
  example  the example vessel's trial start: both drives at the approach telegraph (alpha 1.0,
           the trials' default), two sets on the bus, vessel.u_start = v0 (under way)

Usage: .venv/bin/python -m electricship.steady_bands [--fmu PATH] [--seconds 60] [--old] [kvlcc2|example|runup ...]
  --old sets init.steady = false (the start before the steady-state initialisation) where the
  FMU declares it.
"""
from __future__ import annotations

import argparse
import sys

from electricship import venv_python  # noqa: E402

if __name__ == "__main__":
    venv_python.help_first(__doc__)

import numpy as np  # noqa: E402

from electricship import trials  # noqa: E402

CASES = {
    "kvlcc2": ({"vessel.preset": 1},
               {"propulsion[1].alpha_set": 1.0, "propulsion[2].alpha_set": 1.0, "plant.n_online": 2}),
    "example": ({"vessel.u_start": trials.EXAMPLE_V0},
                {"propulsion[1].alpha_set": 1.0, "propulsion[2].alpha_set": 1.0, "plant.n_online": 2}),
    "runup": ({}, {"propulsion[1].alpha_set": 1.0, "propulsion[2].alpha_set": 1.0, "plant.n_online": 2}),
}

OUTPUTS = ["bus.f", "bus.U_pu", "ship.u", "genset[1].P", "genset[1].rack_pu"]


def bands(case: str, fmu: str = trials.FMU, seconds: float = 60.0, old: bool = False, interval: float = 0.05) -> dict:
    """min/max of bus.f (Hz) and bus.U_pu over [0, seconds] with the inputs held constant, the
    speed at both ends (m/s) and set 1's power at t = 0 (W)."""
    import fmpy

    starts, inputs = CASES[case]
    starts = dict(starts, **inputs)
    md = fmpy.read_model_description(fmu)
    names = {v.name for v in md.modelVariables}
    if "init.steady" in names:
        starts["init.steady"] = not old
    elif not old:
        raise SystemExit(f"{fmu} has no init.steady: it starts the old way; use --old")
    res = fmpy.simulate_fmu(fmu, start_time=0.0, stop_time=seconds, step_size=interval, output_interval=interval,
                            start_values=starts, output=OUTPUTS, validate=False)
    f, u = res["bus.f"], res["bus.U_pu"]
    return {"f_min": float(np.min(f)), "f_max": float(np.max(f)), "u_min": float(np.min(u)), "u_max": float(np.max(u)),
            "speed_0": float(res["ship.u"][0]), "speed_end": float(res["ship.u"][-1]),
            "p_set1_0": float(res["genset[1].P"][0]), "rack_0": float(res["genset[1].rack_pu"][0])}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog=".venv/bin/python -m electricship.steady_bands", description=" ".join(__doc__.split("\n\n")[0].split()),
                                 formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    ap.add_argument("--fmu", default=trials.FMU, help="the FMU to run")
    ap.add_argument("--seconds", type=float, default=60.0, help="length of each run with the inputs held (s)")
    ap.add_argument("--old", action="store_true",
                    help="set init.steady = false (the start before the steady-state initialisation) where the FMU declares it")
    ap.add_argument("cases", nargs="*", default=list(CASES), help="which starts to run: kvlcc2, example, runup")
    a = ap.parse_args(argv)
    for c in a.cases:
        b = bands(c, a.fmu, a.seconds, a.old)
        print(f"{c:8s} {'old start' if a.old else 'steady start'}, first {a.seconds:g} s: "
              f"f {b['f_min']:.6f} .. {b['f_max']:.6f} Hz, U {b['u_min']:.7f} .. {b['u_max']:.7f} pu, "
              f"u {b['speed_0']:.4f} -> {b['speed_end']:.4f} m/s, set 1 P(0) {b['p_set1_0'] / 1e3:.1f} kW, "
              f"rack(0) {b['rack_0']:.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
