#!/usr/bin/env python3
"""The share of an fmpy run's wall time spent inside the FMU (docs/performance.md).

Runs the paper's maneuver (T = 0 ... 40, the input table of scripts/electricship/trials.py) through
fmpy.simulate_fmu at a 0.1 s communication step, once per solver.method (0 = RKM, 1 =
ROS34PW2), and times every FMI call fmpy makes during the stepping (doStep, get/set of Real,
Integer and Boolean: the FMU's own work plus fmpy's ctypes marshalling of that call) against
the run's whole wall time. Prints one Markdown table; writes nothing.

Usage: .venv/bin/python -m electricship.bench_fmpy [--fmu PATH] [--step 0.1] [--repeats 3]
"""
from __future__ import annotations

import argparse
import os
import sys
import time


from electricship import venv_python  # noqa: E402

if __name__ == "__main__":
    venv_python.help_first(__doc__)
    venv_python.ensure()

from electricship import trials  # noqa: E402

from electricship.paths import ROOT  # noqa: E402
TIMED = ["doStep", "getReal", "getInteger", "getBoolean", "setReal", "setInteger", "setBoolean"]
OUTPUTS = ["ship.x", "ship.y", "ship.psi", "bus.U_pu", "bus.f", "propulsion[1].I_pu"]


class CallTimer:
    """Wraps fmpy's FMU2Slave methods in TIMED to sum their wall time."""

    def __init__(self):
        from fmpy.fmi2 import FMU2Slave

        self.cls = FMU2Slave
        self.saved = {name: getattr(FMU2Slave, name) for name in TIMED}
        self.inside = 0.0
        self.calls = 0

    def __enter__(self):
        for name, fn in self.saved.items():
            setattr(self.cls, name, self._wrap(fn))
        return self

    def _wrap(self, fn):
        def timed(*args, **kwargs):
            t0 = time.perf_counter()
            try:
                return fn(*args, **kwargs)
            finally:
                self.inside += time.perf_counter() - t0
                self.calls += 1
        return timed

    def __exit__(self, *exc):
        for name, fn in self.saved.items():
            setattr(self.cls, name, fn)


def run_once(fmu: str, method: int, step: float):
    table = trials.paper_maneuver_table(trials.EXAMPLE_L, trials.EXAMPLE_V0, trials.EXAMPLE_PD_MAX)
    stop = trials.T_END * trials.EXAMPLE_L / trials.EXAMPLE_V0
    with CallTimer() as timer:
        t0 = time.perf_counter()
        import fmpy
        fmpy.simulate_fmu(fmu, start_time=0.0, stop_time=stop, step_size=step, output_interval=step,
                          start_values={"solver.method": method, "plant.K_TR": 0.15}, input=table,
                          output=OUTPUTS, validate=False)
        wall = time.perf_counter() - t0
    return stop, wall, timer.inside, timer.calls


def main() -> int:
    ap = argparse.ArgumentParser(prog=".venv/bin/python -m electricship.bench_fmpy", description=__doc__.splitlines()[0])
    ap.add_argument("--fmu", default=os.environ.get("ELECTRIC_SHIP_FMU", os.path.join(ROOT, "target", "fmu", "ElectricShip.fmu")),
                    help="the FMU (default target/fmu/ElectricShip.fmu or $ELECTRIC_SHIP_FMU)")
    ap.add_argument("--step", type=float, default=0.1, help="communication step (s)")
    ap.add_argument("--repeats", type=int, default=3, help="runs per method; the fastest is shown")
    a = ap.parse_args()
    if not os.path.exists(a.fmu):
        print(f"bench_fmpy: no FMU at {a.fmu} (scripts/build-fmu builds it)", file=sys.stderr)
        return 2
    print(f"fmpy.simulate_fmu, paper's maneuver, K_TR = 0.15, communication step {a.step} s, best of {a.repeats}")
    print("| solver.method | simulated (s) | fmpy wall (ms) | inside FMI calls (ms) | share inside | FMI calls | x real time (fmpy) |")
    print("|---|---|---|---|---|---|---|")
    for method in (0, 1):
        best = min((run_once(a.fmu, method, a.step) for _ in range(a.repeats)), key=lambda r: r[1])
        stop, wall, inside, calls = best
        print(f"| {method} | {stop:.1f} | {wall * 1e3:.1f} | {inside * 1e3:.1f} | {100 * inside / wall:.1f} % | {calls} | {stop / wall:.0f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
