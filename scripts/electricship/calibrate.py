#!/usr/bin/env python3
"""Calibrates the one free coefficient of the hull, C_66 (quadratic cross-flow yaw damping,
docs/model.md §13), against the paper's one published point: D_C = 4.0 L at K_TR = 0.15 (Fig. 6).

Runs the paper's maneuver (scripts/electricship/trials.py, the same input table and the same D_C definition
as the main job and the tests) through the built FMU with fmpy, and solves D_C(C_66) = 4.0 L by
a secant iteration on log C_66 started from a bracket. K_TR = 0.20 is NOT used: it stays a
prediction. Prints every iterate and the result; the result is the default of `hull.C66`
(`hull::C66_CALIBRATED` in src/model/hydro/hull.rs), recorded with its shift from the a-priori
cross-flow estimate in docs/parameters.md.

With `--coef hull.C65 --set hull.C66=0.839385` the same search solves for another coefficient
with the others held (here: the linear yaw damping needed if C_66 kept its a-priori value).

Usage: .venv/bin/python -m electricship.calibrate [--fmu PATH] [--target 4.0] [--ktr 0.15]
       [--coef NAME] [--set NAME=VALUE ...]
"""
from __future__ import annotations

import argparse
import math
import sys

from electricship import venv_python  # noqa: E402

if __name__ == "__main__":
    venv_python.help_first(__doc__)

from electricship import maneuver  # noqa: E402
from electricship import trials  # noqa: E402


def d_c(fmu: str, k_tr: float, value: float, coef: str = "hull.C66", held: dict | None = None) -> float:
    res, length, v0 = maneuver.run(fmu, k_tr, extra={**(held or {}), coef: value})
    ind = trials.indicators(res["time"], res["ship.x"], res["ship.y"], res["ship.psi"], length, v0)
    return ind.turning_diameter / length


class Formatter(argparse.ArgumentDefaultsHelpFormatter, argparse.RawDescriptionHelpFormatter):
    """The options with their defaults, the description and epilog as written."""


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog=".venv/bin/python -m electricship.calibrate", description=__doc__.split("\n\n")[0], epilog=__doc__.split("\n\n", 1)[1],
                                 formatter_class=Formatter)
    ap.add_argument("--fmu", default=trials.FMU, help="the FMU to run")
    ap.add_argument("--target", type=float, default=4.0, help="D_C in ship lengths")
    ap.add_argument("--ktr", type=float, default=0.15, help="K_TR of the calibration run")
    ap.add_argument("--rtol", type=float, default=1e-4, help="relative tolerance on D_C")
    ap.add_argument("--coef", default="hull.C66", help="the coefficient solved for")
    ap.add_argument("--set", nargs="*", default=[], metavar="NAME=VALUE", help="parameters held at a value")
    args = ap.parse_args(argv)
    import fmpy

    held = {}
    for item in args.set:
        name, _, value = item.partition("=")
        held[name] = float(value)
    md = fmpy.read_model_description(args.fmu)
    current = maneuver.start_value(md, args.coef)
    name = args.coef.split(".")[-1]

    def f(x: float) -> float:
        return d_c(args.fmu, args.ktr, x, args.coef, held) - args.target

    lo, hi = 0.5, 50.0
    f_lo, f_hi = f(lo), f(hi)
    print(f"bracket: {name} = {lo}: D_C - target = {f_lo:+.4f} L; {name} = {hi}: {f_hi:+.4f} L")
    if f_lo * f_hi > 0:
        print(f"no sign change in the bracket: the target cannot be met by {name} alone")
        return 1
    a, fa, b, fb = math.log(lo), f_lo, math.log(hi), f_hi
    c = b
    for it in range(40):
        # secant step (regula falsi with the Illinois modification keeps the bracket)
        c = b - fb * (b - a) / (fb - fa)
        fc = f(math.exp(c))
        print(f"iteration {it + 1}: {name} = {math.exp(c):.6g}: D_C = {fc + args.target:.6f} L")
        if abs(fc) <= args.rtol * args.target:
            break
        if fc * fb < 0:
            a, fa = b, fb
        else:
            fa *= 0.5
        b, fb = c, fc
    x = math.exp(c)
    print()
    print(f"calibrated {name} = {x:.5g}  (D_C({args.ktr}) = {fc + args.target:.5f} L, target {args.target} L)")
    print(f"current default of {args.coef} in the FMU: {current:.6g} ({x / current:.3f} x of it)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
