#!/usr/bin/env python3
"""Turning and zig-zag indicators of free-running model tests in the SIMMAN 2008 file format
(docs/mmg.md §6.1: where the free-running KVLCC2 figures of scripts/electricship/kvlcc2_published.py come from).

Reads the text files the SIMMAN 2008 workshop distributed (not part of this repository: give
their paths), measures the indicators with the same functions as scripts/run-trial
(scripts/electricship/standard_trials.py) and prints one line per file, or one JSON object with --json.
Writes nothing.

Formats, told apart by the first line:
* MARIN ("MARIN(Maritime Research Institute Netherlands)"): 2 header lines, tab-separated
  columns time (s), x, y (m, earth-fixed), phi, psi (deg, + = heading to starboard), u, v (m/s,
  earth-fixed), p, r (deg/s), delta (deg, + = rudder to port), n (rpm), already converted to
  full scale (KVLCC2: L = 320 m);
* HSVA ("HSVA, experimental data CPMC"): 4 header lines, columns time (s), x, y (m), psi (deg),
  u, v (m/s), p, r, delta (deg, + = to port), n (rps), thrust (N), torque (N m), at model scale
  (KVLCC2 L7: L = 7.0 m).
The column meaning and sign conventions are those of HSVA's SIMMAN model test report (its
"OUTPUT DATA" table, thirteen channels at full scale); the MARIN files carry the first eleven of
them. HSVA's CPMC files are at model scale without the roll channel: their order above is read
from the data (the heading column swings past the check angles, n is the report's 614 rpm).

Definitions (IMO MSC.137(76), ITTC 7.5-04-02-01): the rudder execute is the first sample whose
rudder angle differs from the first sample's by more than 0.1 deg. Turning: advance and transfer
at 90 deg of heading change, tactical diameter at 180 deg, positions of the file's reference
point (midship), measured from the execute along and across the heading at execute, in ship
lengths; also the advance from the start of the record (the convention of one published table
that quotes these files, docs/mmg.md §6.1). Zig-zag: check angle = the largest rudder angle
rounded to a multiple of 5 deg (or --check), first and second overshoot angle in deg, the heading change
measured from heading 0, the course the tests' check angles refer to (--from-execute: from the
heading at the execute instead).

Example:
  .venv/bin/python -m electricship.simman_indicators MARIN_FREE_KVLCC2_tc_-35_m.dat MARIN_FREE_KVLCC2_zz_10_m.dat
"""
from __future__ import annotations

import argparse
import json
import math
import os
import sys

if __name__ == "__main__":
    from electricship import venv_python

    venv_python.help_first(__doc__)

import numpy as np

from electricship import standard_trials as st

FORMATS = {  # first-line marker: (header lines, ship length in m, rpm per unit of the n column)
    "MARIN": (2, 320.0, 1.0),
    "HSVA": (4, 7.0, 60.0),
}


class FormatError(ValueError):
    """A file that is not one of the SIMMAN 2008 free-running formats above."""


def load(path: str) -> dict:
    """The record of one file: time, x, y (m), psi (rad, + starboard), delta (deg, + port),
    n (rpm), speed (m/s), the ship length (m) and the format's name."""
    with open(path, encoding="cp1252") as fh:
        first = fh.readline()
    fmt = next((k for k in FORMATS if first.strip().startswith(k)), None)
    if fmt is None:
        raise FormatError(f"{path}: first line {first.strip()!r} is neither a MARIN nor an HSVA SIMMAN 2008 file")
    skip, length, rpm = FORMATS[fmt]
    d = np.loadtxt(path, skiprows=skip, encoding="cp1252")
    if d.ndim != 2 or d.shape[1] < 10:
        raise FormatError(f"{path}: expected at least 10 columns, found {d.shape}")
    t, keep = np.unique(d[:, 0], return_index=True)  # repeated time stamps: the first sample
    d = d[keep]
    if fmt == "MARIN":
        psi, u, v, delta, n = d[:, 4], d[:, 5], d[:, 6], d[:, 9], d[:, 10]
    else:
        psi, u, v, delta, n = d[:, 3], d[:, 4], d[:, 5], d[:, 8], d[:, 9]
    return {"format": fmt, "length": length, "time": t, "x": d[:, 1], "y": d[:, 2], "psi": np.radians(psi),
            "delta": delta, "rpm": n * rpm, "speed": np.hypot(u, v)}


def execute_index(rec: dict) -> int:
    """The rudder execute: the first sample whose rudder angle left the first sample's by > 0.1 deg."""
    moved = np.nonzero(np.abs(rec["delta"] - rec["delta"][0]) > 0.1)[0]
    if len(moved) == 0:
        raise FormatError("the rudder never moves: neither a turning nor a zig-zag test")
    return int(moved[0])


def _track(rec: dict) -> dict:
    return {"time": rec["time"], "ship.x": rec["x"], "ship.y": rec["y"], "ship.psi": rec["psi"],
            "ship.r": np.gradient(rec["psi"], rec["time"]), "ship.u": rec["speed"]}


def indicators(rec: dict, check_deg: float | None = None, from_execute: bool = False) -> dict:
    """Turning (the heading changes by 180 deg or more) or zig-zag indicators of one record."""
    i0 = execute_index(rec)
    t0, L = float(rec["time"][i0]), rec["length"]
    # SIMMAN: delta > 0 steers to port, so the first turn is to starboard when the rudder goes negative
    sign = -1.0 if rec["delta"][min(i0 + 1, len(rec["delta"]) - 1)] > rec["delta"][0] else 1.0
    out = {"format": rec["format"], "first_side": "starboard" if sign > 0 else "port",
           "execute_s": t0, "approach_speed_m_s": float(rec["speed"][i0]),
           "rpm_mean": float(np.mean(rec["rpm"][i0:]))}
    track = _track(rec)
    if np.max(np.abs(rec["psi"] - rec["psi"][i0])) >= math.pi:
        ind = st.track_indicators(track, t0, L)
        start = st.track_indicators(track, float(rec["time"][0]), L)
        out.update(maneuver="turning", rudder_deg=float(np.max(np.abs(rec["delta"]))),
                   advance_L=ind["advance"] / L, transfer_L=ind["transfer"] / L,
                   tactical_diameter_L=ind["tactical_diameter"] / L,
                   advance_from_record_start_L=start["advance"] / L)
        return out
    check = check_deg if check_deg is not None else 5.0 * round(float(np.max(np.abs(rec["delta"]))) / 5.0)
    z = st.zigzag_from_track(track, t0, math.radians(check), sign, None if from_execute else 0.0)
    deg = lambda a: None if a is None else math.degrees(a)  # noqa: E731
    out.update(maneuver="zigzag", check_deg=check, reference="heading at execute" if from_execute else "heading 0",
               overshoot1_deg=deg(z["overshoot1"]), overshoot2_deg=deg(z["overshoot2"]))
    return out


def line(path: str, ind: dict) -> str:
    head = (f"{os.path.basename(path)}: {ind['format']}, first to {ind['first_side']}, execute at "
            f"{ind['execute_s']:.2f} s, {ind['approach_speed_m_s']:.3f} m/s, {ind['rpm_mean']:.1f} rpm")
    if ind["maneuver"] == "turning":
        return (head + f"; turning {ind['rudder_deg']:.1f} deg: advance {ind['advance_L']:.3f} L, transfer "
                f"{ind['transfer_L']:.3f} L, tactical diameter {ind['tactical_diameter_L']:.3f} L "
                f"(advance from the record's start {ind['advance_from_record_start_L']:.3f} L)")
    fmt = lambda a: "not reached" if a is None else f"{a:.2f} deg"  # noqa: E731
    return (head + f"; zig-zag, check {ind['check_deg']:g} deg from {ind['reference']}: overshoots "
            f"{fmt(ind['overshoot1_deg'])}, {fmt(ind['overshoot2_deg'])}")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog=".venv/bin/python -m electricship.simman_indicators", description=__doc__.split("\n\n")[0],
                                 epilog=__doc__.split("\n\n", 1)[1], formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("files", nargs="+", help="SIMMAN 2008 free-running files (MARIN or HSVA format)")
    ap.add_argument("--check", type=float, default=None,
                    help="zig-zag check angle in deg (default: the largest rudder angle rounded to 5 deg; 10 for HSVA's 20/10)")
    ap.add_argument("--from-execute", action="store_true",
                    help="zig-zag heading change from the heading at the execute (default: from heading 0)")
    ap.add_argument("--json", action="store_true", help="print one JSON object {file: indicators}")
    args = ap.parse_args(argv)
    results = {}
    for path in args.files:
        try:
            results[path] = indicators(load(path), args.check, args.from_execute)
        except (OSError, ValueError) as exc:
            print(f"simman_indicators: {exc}", file=sys.stderr)
            return 2
    if args.json:
        print(json.dumps(results, indent=1))
    else:
        for path, ind in results.items():
            print(line(path, ind))
    return 0


if __name__ == "__main__":
    sys.exit(main())
