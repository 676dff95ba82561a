"""Maneuvers as input tables, and the maneuvering indicators measured from a track.

Plain numpy; used by scripts/electricship/maneuver.py, scripts/electricship/calibrate.py and the pytest suite, so that every
run of the paper's maneuver (docs/model.md §16a) is the same static input table and every indicator is
computed by the same code.

Conventions: earth frame x north, y east (m); heading psi (rad, unwrapped, + = bow to starboard);
time t in seconds; relative time T = t v0 / L.
"""
from __future__ import annotations

import csv
import os
from dataclasses import dataclass

import sys

from electricship import venv_python  # noqa: E402

if __name__ == "__main__":
    venv_python.help_first(__doc__)

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
FMU = os.path.join(REPO, "target", "fmu", "ElectricShip.fmu")

# The paper's maneuver (docs/model.md §16a), in relative time.
T_THRUSTER = 15.0  # bow thruster switched in
T_END = 40.0  # end of the run
T_FIT = (30.0, 40.0)  # window of the least-squares circle for D_C
ALPHA_SET = 0.3  # telegraph for ~0.3 v0

INPUT_NAMES = [
    "propulsion[1].alpha_set",
    "propulsion[2].alpha_set",
    "bowThruster.gamma_set",
    "bowThruster.pitch_set",
    "maneuver.start",
]


# Every input of the FMU with its start value, so that an input table sets all of them
# (docs/variables.md); the paper's maneuver changes only the first five.
OTHER_INPUTS = [
    ("propulsion[1].azimuth_set", np.float64, 0.0),
    ("propulsion[2].azimuth_set", np.float64, 0.0),
    ("rudder.angle_set", np.float64, 0.0),
    ("sternThruster.gamma_set", np.float64, 0.0),
    ("sternThruster.pitch_set", np.float64, 0.0),
    ("plant.n_online", np.int32, 2),
    ("grid.U_pu", np.float64, 1.0),
    ("grid.f_pu", np.float64, 1.0),
    ("plant.hotel_scale", np.float64, 1.0),
    ("genset[1].trip_cmd", np.bool_, False),
    ("genset[2].trip_cmd", np.bool_, False),
    ("grid.P_available", np.float64, 0.0),
    ("vessel.u", np.float64, 0.0),
    ("vessel.v", np.float64, 0.0),
    ("vessel.r", np.float64, 0.0),
    ("vessel.psi", np.float64, 0.0),
    ("propulsion[1].thrust_set", np.float64, 0.0),
    ("propulsion[2].thrust_set", np.float64, 0.0),
    ("bowThruster.thrust_set", np.float64, 0.0),
    ("sternThruster.thrust_set", np.float64, 0.0),
]


def paper_maneuver_table(length: float, v0: float, pd_max: float) -> np.ndarray:
    """The paper's maneuver as an fmpy input table (structured array, steps as repeated times).

    At t = 0 both alpha_set step to 0.3 (they are 0.3 from the first row on: the FMU starts at
    rest with alpha = 0, and the converter ramp does the rest); at T = 15 the bow thruster's
    soft starter is commanded on (gamma_set = 1), its pitch to +PD_max (starboard), and
    maneuver.start turns true; the run ends at T = 40.
    """
    t15 = T_THRUSTER * length / v0
    t40 = T_END * length / v0
    rows = [
        (0.0, ALPHA_SET, ALPHA_SET, 0.0, 0.0, False),
        (t15, ALPHA_SET, ALPHA_SET, 0.0, 0.0, False),
        (t15, ALPHA_SET, ALPHA_SET, 1.0, pd_max, True),
        (t40, ALPHA_SET, ALPHA_SET, 1.0, pd_max, True),
    ]
    rest = tuple(v for _, _, v in OTHER_INPUTS)
    rows = [r + rest for r in rows]
    dtype = ([("time", np.float64)] + [(n, np.float64) for n in INPUT_NAMES[:-1]] + [(INPUT_NAMES[-1], np.bool_)]
             + [(n, t) for n, t, _ in OTHER_INPUTS])
    return np.array(rows, dtype=dtype)


def write_table(path: str, table: np.ndarray) -> None:
    """Writes an input table or a result array as CSV (header = time + variable names;
    booleans as 0/1)."""
    with open(path, "w", newline="") as f:
        write_rows(f, table)


def write_rows(f, table: np.ndarray) -> None:
    """Writes an input table as CSV rows to the open text file f."""
    w = csv.writer(f)
    w.writerow(table.dtype.names)
    for row in table:
        w.writerow([int(v) if isinstance(v, (bool, np.bool_, np.integer)) else repr(float(v)) for v in row])


def read_table(path: str) -> np.ndarray:
    """Reads a CSV input table written by write_table into an fmpy input array."""
    with open(path, newline="") as f:
        r = csv.reader(f)
        names = next(r)
        rows = [tuple(x for x in row) for row in r]
    kinds = {"maneuver.start": np.bool_, "plant.n_online": np.int32,
             "genset[1].trip_cmd": np.bool_, "genset[2].trip_cmd": np.bool_}
    dtype = [(n, kinds.get(n, np.float64)) for n in names]

    def conv(n, v):
        k = kinds.get(n, np.float64)
        return bool(int(v)) if k is np.bool_ else int(v) if k is np.int32 else float(v)

    data = [tuple(conv(n, v) for n, v in zip(names, row)) for row in rows]
    return np.array(data, dtype=dtype)


def fit_circle(x: np.ndarray, y: np.ndarray) -> tuple[float, float, float]:
    """Least-squares circle through points (algebraic Kasa fit refined by Gauss-Newton on the
    geometric distances). Returns (xc, yc, R)."""
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    a = np.column_stack([x, y, np.ones_like(x)])
    b = x * x + y * y
    c, *_ = np.linalg.lstsq(a, b, rcond=None)
    xc, yc = c[0] / 2, c[1] / 2
    r = np.sqrt(max(c[2] + xc * xc + yc * yc, 0.0))
    for _ in range(50):
        dx, dy = x - xc, y - yc
        d = np.hypot(dx, dy)
        d = np.where(d == 0, 1e-300, d)
        res = d - r
        j = np.column_stack([-dx / d, -dy / d, -np.ones_like(d)])
        step, *_ = np.linalg.lstsq(j, -res, rcond=None)
        xc, yc, r = xc + step[0], yc + step[1], r + step[2]
        if np.max(np.abs(step)) < 1e-12 * max(1.0, abs(r)):
            break
    return float(xc), float(yc), float(abs(r))


@dataclass
class Indicators:
    """Maneuvering indicators in metres (NaN where not reached)."""

    advance: float
    transfer: float
    tactical_diameter: float
    turning_diameter: float  # D_C, circle fitted over T_FIT

    def in_lengths(self, length: float) -> "Indicators":
        return Indicators(*(v / length for v in (self.advance, self.transfer, self.tactical_diameter, self.turning_diameter)))


def _crossing(t: np.ndarray, f: np.ndarray, level: float) -> float:
    """First time at which f (monotone-ish) reaches level, linearly interpolated; NaN if never."""
    idx = np.nonzero(f >= level)[0]
    if len(idx) == 0:
        return float("nan")
    i = idx[0]
    if i == 0:
        return float(t[0])
    return float(t[i - 1] + (level - f[i - 1]) * (t[i] - t[i - 1]) / (f[i] - f[i - 1]))


def indicators(t: np.ndarray, x: np.ndarray, y: np.ndarray, psi: np.ndarray, length: float, v0: float) -> Indicators:
    """Advance and transfer at 90 deg of heading change, tactical diameter at 180 deg, all measured
    from the position and heading at T = 15; D_C from the circle fitted over 30 <= T <= 40."""
    trel = t * v0 / length
    i0 = int(np.searchsorted(trel, T_THRUSTER - 1e-9))
    x0, y0, psi0 = x[i0], y[i0], psi[i0]
    dpsi = np.abs(psi[i0:] - psi0)
    ts = t[i0:]
    # along the initial heading (advance) and across it, positive towards the turn (transfer)
    along = (x[i0:] - x0) * np.cos(psi0) + (y[i0:] - y0) * np.sin(psi0)
    across = -(x[i0:] - x0) * np.sin(psi0) + (y[i0:] - y0) * np.cos(psi0)
    sign = 1.0 if (psi[-1] - psi0) >= 0 else -1.0
    across = across * sign

    def at(level):
        tc = _crossing(ts, dpsi, level)
        if np.isnan(tc):
            return float("nan"), float("nan")
        return float(np.interp(tc, ts, along)), float(np.interp(tc, ts, across))

    adv, tr = at(np.pi / 2)
    _, tac = at(np.pi)
    w = (trel >= T_FIT[0] - 1e-9) & (trel <= T_FIT[1] + 1e-9)
    if np.count_nonzero(w) >= 5:
        _, _, r = fit_circle(x[w], y[w])
        dc = 2 * r
    else:
        dc = float("nan")
    return Indicators(adv, tr, tac, dc)


def simulate(fmu: str, table: np.ndarray, start_values: dict, output: list[str], stop_time: float,
             output_interval: float = 0.5):
    """Runs the FMU through fmpy with the input table; returns fmpy's structured result."""
    import fmpy

    return fmpy.simulate_fmu(
        fmu,
        start_time=0.0,
        stop_time=stop_time,
        step_size=output_interval,
        output_interval=output_interval,
        start_values=start_values,
        input=table,
        output=output,
        validate=False,
    )


PAPER_TABLE_CSV = os.path.join(REPO, "scripts", "paper-maneuver.csv")
# The example vessel's particulars that fix the table's times (ship.L, ship.v0, bowThruster.pd_max
# start values; tests/python/test_propulsion_complex.py checks them against the FMU).
EXAMPLE_L, EXAMPLE_V0, EXAMPLE_PD_MAX = 65.1, 13.0 * (1852.0 / 3600.0), 1.0  # as src/units.rs computes it

def main(argv=None) -> int:
    import argparse
    import sys

    ap = argparse.ArgumentParser(prog=".venv/bin/python -m electricship.trials", 
        description="The ready-made input table of the paper's maneuver for the example vessel (CSV, any "
                    "master): printed to stdout, or written with --write.",
        formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    ap.add_argument("--write", nargs="?", const=PAPER_TABLE_CSV, default=None, metavar="PATH",
                    help=f"write the table to PATH (without PATH: the tracked {os.path.relpath(PAPER_TABLE_CSV, REPO)}) "
                         "instead of printing it")
    args = ap.parse_args(argv)
    table = paper_maneuver_table(EXAMPLE_L, EXAMPLE_V0, EXAMPLE_PD_MAX)
    if args.write:
        write_table(args.write, table)
        print(f"wrote {args.write}")
    else:
        write_rows(sys.stdout, table)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
