#!/usr/bin/env python3
"""The example vessel's turning circle (the paper's maneuver: both pods at alpha_set = 0.3, the bow
thruster at full pitch from T = 15) with the paper's hull (hull.model = 0, calibrated C66) and
with the MMG hull (hull.model = 1: the MMG standard method's hull forces with the example vessel's
defaults mmg.*: Clarke et al. linear derivatives and added masses, KVLCC2's nonlinear
derivatives, the pods and the thruster as external forces; docs/mmg.md section 7).

Prints D_C (steady circulation diameter, circle fitted over 30 <= T <= 40), tactical diameter,
advance and transfer in ship lengths L for K_TR = 0.15 and 0.20; an indicator the run did not reach
reads "not reached", with a note of how far the heading turned by the end. With --plot PATH it draws both
tracks (x north, y east, metres, equal axes) into a PNG; it writes nothing else.

Usage: scripts/electricship/compare_hulls.py [--ktr 0.15 0.20] [--plot out/hulls.png] [--fmu PATH]
"""
from __future__ import annotations

import argparse
import math
import os
import sys

from electricship import venv_python  # noqa: E402

if __name__ == "__main__":
    venv_python.help_first(__doc__)
    venv_python.ensure()

from electricship import maneuver  # noqa: E402
import numpy as np  # noqa: E402
from electricship import trials  # noqa: E402

HULLS = {"paper": {}, "mmg": {"hull.model": 1}}


def run_all(fmu: str, ktrs):
    rows = []
    for ktr in ktrs:
        for name, extra in HULLS.items():
            res, length, v0 = maneuver.run(fmu, ktr, extra)
            ind = trials.indicators(res["time"], res["ship.x"], res["ship.y"], res["ship.psi"], length, v0)
            rows.append((name, ktr, ind.in_lengths(length), res, heading_turned(res, length, v0)))
    return rows


def cell(value: float, width: int) -> str:
    """A figure in ship lengths, or "not reached" (never nan, never 0)."""
    return f"{value:{width}.3f}" if math.isfinite(value) else "not reached".rjust(max(width, 11))


def heading_turned(res, length: float, v0: float) -> tuple[float, float, float]:
    """(degrees turned from T = 15 to the last sample, that sample's T, its time in s)."""
    t = res["time"]
    i0 = int(np.searchsorted(t * v0 / length, trials.T_THRUSTER - 1e-9))
    turned = abs(float(res["ship.psi"][-1]) - float(res["ship.psi"][i0])) * 180.0 / math.pi
    return turned, float(t[-1]) * v0 / length, float(t[-1])


def table(rows) -> list[str]:
    """The indicators' table; below it, for each run with an indicator not reached, which and why."""
    out = [f"{'hull':6s} {'K_TR':>5s} {'D_C/L':>11s} {'tactical/L':>11s} {'advance/L':>11s} {'transfer/L':>11s}"]
    notes = []
    for name, ktr, ind, _, (turned, T, t) in rows:
        vals = {"D_C": ind.turning_diameter, "tactical diameter": ind.tactical_diameter,
                "advance": ind.advance, "transfer": ind.transfer}
        out.append(f"{name:6s} {ktr:5.2f} " + " ".join(cell(v, 11) for v in vals.values()))
        missing = [k for k, v in vals.items() if not math.isfinite(v)]
        if missing:
            notes.append(f"  {name} hull, K_TR = {ktr:.2f}: {', '.join(missing)} not reached (heading turned only "
                         f"{turned:.1f} deg by T = {T:.0f}, t = {t:.0f} s; the tactical diameter needs 180 deg, "
                         f"advance and transfer 90 deg)")
    return out + notes


def plot(rows, path: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.5, 6.5))
    for name, ktr, ind, res, _ in rows:
        ax.plot(res["ship.y"], res["ship.x"], label=f"{name} hull, K_TR = {ktr:.2f}: D_C = {ind.turning_diameter:.2f} L")
    ax.set_xlabel("y east (m)")
    ax.set_ylabel("x north (m)")
    ax.set_aspect("equal")
    ax.grid(True)
    ax.legend(fontsize=8)
    ax.set_title("Example vessel, the paper's maneuver: paper hull vs MMG hull")
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog=".venv/bin/python -m electricship.compare_hulls", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ktr", type=float, nargs="+", default=[0.15, 0.20], help="the K_TR values to run (default 0.15 0.20)")
    ap.add_argument("--plot", default=None, help="draw the tracks into this PNG")
    ap.add_argument("--fmu", default=trials.FMU, help="the FMU (default target/fmu/ElectricShip.fmu or $ELECTRIC_SHIP_FMU)")
    args = ap.parse_args(argv)
    rows = run_all(args.fmu, args.ktr)
    for line in table(rows):
        print(line)
    if args.plot:
        os.makedirs(os.path.dirname(os.path.abspath(args.plot)), exist_ok=True)
        plot(rows, args.plot)
        print(f"wrote {args.plot}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
