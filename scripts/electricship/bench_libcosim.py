#!/usr/bin/env python3
"""Wall time of libcosim (libcosimpy) runs of the FMU against simulated time, tolerance and the
number of instances, per solver.method, as one PNG plot (docs/performance.md).

The run: the propulsion start of the paper's maneuver (both alpha_set = 0.3 from t = 0, K_TR =
0.15), 0.1 s communication step; each point is the best of --repeats runs in this process.
Sweeps: simulated time 50 ... 389 s (1 instance, rtol 1e-6); solver.rtol 1e-4 ... 1e-7 (389 s,
1 instance); 1 ... 8 instances (100 s, rtol 1e-6). Prints a Markdown table; writes the plot to
--out (default out/, untracked) only.

Usage: .venv/bin/python -m electricship.bench_libcosim [--fmu PATH] [--out DIR] [--repeats 3] [--no-plot]
"""
from __future__ import annotations

import argparse
import os
import sys
import time

from electricship.paths import ROOT  # noqa: E402
NS = 1_000_000_000
STEP = 0.1


def run(fmu: str, t_end: float, rtol: float, instances: int, method: int) -> float:
    """Wall time (s) of one libcosim run."""
    from libcosimpy.CosimExecution import CosimExecution

    ex = CosimExecution.from_step_size(step_size=round(STEP * NS))
    from libcosimpy.CosimSlave import CosimLocalSlave

    for k in range(instances):
        idx = ex.add_local_slave(CosimLocalSlave(fmu_path=fmu, instance_name=f"ship{k}"))
        vr = {v.name.decode(): v.reference for v in ex.slave_variables(idx)}
        for name in ("propulsion[1].alpha_set", "propulsion[2].alpha_set"):
            ex.real_initial_value(idx, vr[name], 0.3)
        ex.real_initial_value(idx, vr["solver.rtol"], rtol)
        ex.real_initial_value(idx, vr["plant.K_TR"], 0.15)
        ex.integer_initial_value(idx, vr["solver.method"], method)
    t0 = time.perf_counter()
    ok = ex.simulate_until(target_time=round(t_end * NS))
    wall = time.perf_counter() - t0
    if not ok:
        raise RuntimeError(f"libcosim run failed (t_end {t_end}, rtol {rtol}, {instances} instances)")
    return wall


TITLES = {"simulated time (s)": "(a) against the simulated time: 1 instance, rtol 1e-6",
          "solver.rtol (1)": "(b) against the tolerance: 389.4 s, 1 instance",
          "instances (1)": "(c) against the instances: 100 s each, rtol 1e-6"}
CAPTION = ("What it shows: the wall time one libcosim run of the FMU takes (the best of {repeats} run(s) per point), "
           "with the default solver (method 0, Runge-Kutta-Merson) and the stiff one (method 1, Rosenbrock "
           "ROS34PW2), as one quantity varies. How to read it: (a) a constant cost per simulated second is a "
           "straight line through 0; points below the dashed line run faster than 10,000 x real time. (b) A flat "
           "line: the tolerance does not set the cost (RKM's step is held by stability, ROS34PW2's by the 0.1 s "
           "communication step). (c) A straight line: each instance costs the same, the instances run one after "
           "the other. Wall times move with the machine's load (a loaded machine scatters the points; the "
           "instruction counts of scripts/bench --callgrind do not move); docs/performance.md section 7.")


def draw(results: dict, repeats: int):
    """The three panels of the plot with their caption; returns the figure."""
    import textwrap

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(14, 5.6))
    for ax, (sweep, rows) in zip(axes, results.items()):
        x = [r[0] for r in rows]
        ax.plot(x, [r[1] * 1e3 for r in rows], "o-", label="solver.method = 0 (RKM)")
        ax.plot(x, [r[2] * 1e3 for r in rows], "s-", label="solver.method = 1 (ROS34PW2)")
        if sweep.startswith("simulated"):
            ax.plot(x, [t / 1e4 * 1e3 for t in x], "k--", label="10,000 × real time")
        if sweep.startswith("solver.rtol"):
            ax.set_xscale("log")
        ax.set_title(TITLES.get(sweep, sweep), fontsize=10, loc="left")
        ax.set_xlabel(sweep)
        ax.set_ylabel("wall time (ms)")
        ax.set_ylim(bottom=0)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, loc="best")
    fig.suptitle("ElectricShip FMU in libcosim: wall time, 0.1 s communication step, alpha_set = 0.3")
    fig.text(0.01, 0.01, "\n".join(textwrap.wrap(CAPTION.format(repeats=repeats), 190)), fontsize=8.5,
             va="bottom", ha="left")
    fig.tight_layout(rect=(0, 0.16, 1, 1))
    return fig


def main() -> int:
    ap = argparse.ArgumentParser(prog=".venv/bin/python -m electricship.bench_libcosim", description=__doc__.split("\n\n")[0], epilog=__doc__.split("\n\n", 1)[1],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fmu", default=os.environ.get("ELECTRIC_SHIP_FMU", os.path.join(ROOT, "target", "fmu", "ElectricShip.fmu")),
                    help="the FMU (default target/fmu/ElectricShip.fmu or $ELECTRIC_SHIP_FMU)")
    ap.add_argument("--out", default=os.path.join(ROOT, "out"), help="directory of the plot (default out/)")
    ap.add_argument("--repeats", type=int, default=3, help="runs per point; the fastest counts (default 3)")
    ap.add_argument("--no-plot", action="store_true", help="print the table only, draw no plot")
    a = ap.parse_args()
    if not os.path.exists(a.fmu):
        print(f"bench_libcosim: no FMU at {a.fmu} (scripts/build-fmu builds it)", file=sys.stderr)
        return 2
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level

    log_output_level(CosimLogLevel.ERROR)
    best = lambda *args: min(run(a.fmu, *args) for _ in range(a.repeats))  # noqa: E731
    sweeps = {
        "simulated time (s)": [(t, (t, 1e-6, 1)) for t in (50.0, 100.0, 200.0, 389.4)],
        "solver.rtol (1)": [(r, (389.4, r, 1)) for r in (1e-4, 1e-5, 1e-6, 1e-7)],
        "instances (1)": [(n, (100.0, 1e-6, n)) for n in (1, 2, 4, 8)],
    }
    results = {}
    print("libcosim, propulsion start at alpha_set = 0.3, 0.1 s communication step; wall = best of", a.repeats)
    print("| sweep | value | wall, method 0 RKM (ms) | wall, method 1 ROS34PW2 (ms) | simulated s per wall s, all instances (0 / 1) |")
    print("|---|---|---|---|---|")
    for sweep, points in sweeps.items():
        rows = []
        for value, args in points:
            w0, w1 = best(*args, 0), best(*args, 1)
            t_sim, n = args[0], args[2]
            rows.append((value, w0, w1))
            print(f"| {sweep} | {value:g} | {w0 * 1e3:.1f} | {w1 * 1e3:.1f} | {t_sim * n / w0:.0f} / {t_sim * n / w1:.0f} |")
        results[sweep] = rows
    if a.no_plot:
        return 0
    fig = draw(results, a.repeats)
    os.makedirs(a.out, exist_ok=True)
    path = os.path.join(a.out, "bench_libcosim.png")
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    from electricship import venv_python

    venv_python.ensure()
    sys.exit(main())
