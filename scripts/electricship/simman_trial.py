#!/usr/bin/env python3
"""Converts SIMMAN 2008 free-running records (MARIN's full-scale KVLCC2 files) into the CSV form
of scripts/identify (docs/mmg.md section 8).

Usage: .venv/bin/python -m electricship.simman_trial --out DIR FILE ...

The files are not part of this repository (docs/mmg.md section 6.1 says where they are public;
no licence is stated there, so they are read from wherever you keep them). Per MARIN file
(columns time, x, y, phi, psi, u, v, p, r, delta, n; scripts/simman_indicators.py): the
rudder command rudder.angle_set = -(delta - delta at the first sample) (SIMMAN's delta is
+ to port, the FMU's + to starboard; the neutral angle the test ran straight at, -0.8 ... -1.2
deg, is removed because the FMU's screw turns no ship at 0 deg); both telegraphs held at --alpha
(default 1: the FMU's 15.5 kn self-propulsion point, 105 rpm; the test held its 91.7 rpm); ship.u, ship.v the earth-fixed
velocities turned into the body frame; ship.psi, ship.r as measured; ship.x, ship.y the midship
position moved to G (--x-G, KVLCC2's 11.2 m forward). Writes DIR/<file stem>.csv.
"""
from __future__ import annotations

import argparse
import os
import sys

if __name__ == "__main__":
    from electricship import venv_python

    venv_python.help_first(__doc__)

import numpy as np

from electricship import simman_indicators
from electricship import trial_csv


def record(path: str, x_g: float, alpha: float = 1.0) -> trial_csv.Record:
    """One MARIN SIMMAN 2008 file as a record (SI, the FMU's conventions)."""
    with open(path, encoding="cp1252") as fh:
        first = fh.readline().strip()
    if not first.startswith("MARIN"):
        raise simman_indicators.FormatError(f"{path}: only MARIN's full-scale files are read here (first line {first!r})")
    d = np.genfromtxt(path, skip_header=2, encoding="cp1252", invalid_raise=False)
    d = d[np.all(np.isfinite(d[:, :11]), axis=1)] if d.ndim == 2 and d.shape[1] >= 11 else None
    if d is None or len(d) < 3:
        raise simman_indicators.FormatError(f"{path}: expected 11 numeric columns")
    _, keep = np.unique(d[:, 0], return_index=True)  # repeated time stamps: the first sample
    d = d[keep]
    t, x, y, psi_deg, ue, ve, r_deg, delta = d[:, 0], d[:, 1], d[:, 2], d[:, 4], d[:, 5], d[:, 6], d[:, 8], d[:, 9]
    psi = np.unwrap(np.radians(psi_deg))
    c, s = np.cos(psi), np.sin(psi)
    rec = trial_csv.Record(os.path.splitext(os.path.basename(path))[0], t - t[0])
    rec.commands = {"rudder.angle_set": -np.radians(delta - delta[0]),
                    "propulsion[1].alpha_set": np.full_like(t, alpha), "propulsion[2].alpha_set": np.full_like(t, alpha)}
    rec.measured = {"ship.u": ue * c + ve * s, "ship.v": -ue * s + ve * c, "ship.psi": psi, "ship.r": np.radians(r_deg),
                    "ship.x": x + x_g * c, "ship.y": y + x_g * s}
    rec.neutral_deg = float(delta[0])  # SIMMAN's sign
    return rec


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m electricship.simman_trial", description=__doc__.split("\n\n")[0],
                                 epilog=__doc__.split("\n\n", 2)[2], formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("files", nargs="+", help="MARIN SIMMAN 2008 free-running files (MARIN_FREE_KVLCC2_*.dat)")
    ap.add_argument("--out", required=True, help="directory of the CSV files")
    ap.add_argument("--alpha", type=float, default=1.0,
                    help="telegraph written for both drives (default 1: the FMU's KVLCC2 self-propulsion point, 105 rpm; "
                         "0.873 gives the tests' 91.7 rpm, the speed then set by mmg.R0)")
    ap.add_argument("--x-G", type=float, default=11.2, dest="x_g",
                    help="position of G forward of midship (m; default 11.2, KVLCC2's)")
    args = ap.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    for path in args.files:
        try:
            rec = record(path, args.x_g, args.alpha)
        except (OSError, ValueError) as exc:
            print(f"simman_trial: {exc}", file=sys.stderr)
            return 2
        out = os.path.join(args.out, rec.name + ".csv")
        trial_csv.write(out, rec, [f"converted by electricship.simman_trial from {os.path.basename(path)} (MARIN, SIMMAN 2008, "
                                   f"full scale); its neutral rudder angle {rec.neutral_deg:g} deg (+ to port) removed"])
        print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
