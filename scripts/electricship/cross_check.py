#!/usr/bin/env python3
"""Usage: scripts/cross-check [--write]     (--write regenerates the committed files)

The FMU's files of the FMI cross-check convention, for two experiments:

    docs/cross-check/default/         the FMU's DefaultExperiment (inputs at their start values)
    docs/cross-check/paper-maneuver/  the paper's maneuver (scripts/paper-maneuver.csv: pods at
                                      alpha 0.3, the bow thruster started at T = 15)

each with ElectricShip_in.csv (inputs, time in s), ElectricShip_ref.csv (reference outputs, one
row per communication point) and ElectricShip_ref.opt (StartTime, StopTime, StepSize, RelTol).
The FMU itself is target/fmu/ElectricShip.fmu (scripts/build-fmu).

Without --write it reruns both experiments with fmpy and compares them with the committed
references: the cross-check's band check (fmpy.util.validate_result: the band is ±10 % of the
signal's range and ±20 of 1000 samples in time; the cross-check calls a result "passed" when at
most 10 % of a signal's samples fall outside it — fmpy's band flags one sample of some signals
even against the reference itself, next to the steps of the inputs, so "no sample outside" is
not reachable) and a stricter one, every sample within 1 % of each signal's range over the
reference run (TOLERANCE; the range is at least 1e-6 of the signal's largest magnitude, so that
a signal constant but for rounding noise is not held to its noise). Exit 1 when a check fails.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from electricship import venv_python  # noqa: E402

if __name__ == "__main__":
    venv_python.help_first(__doc__)
    venv_python.ensure()

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
FMU = ROOT / "target" / "fmu" / "ElectricShip.fmu"
OUT = ROOT / "docs" / "cross-check"
STEP = 0.5          # s, communication step of both experiments
TOLERANCE = 0.01    # of each signal's range over the reference run
BAND_PASS = 0.1     # the cross-check's "passed": at most 10 % of a signal's samples out of the band
OUTPUTS = ["ship.x", "ship.y", "ship.psi", "ship.u", "ship.v", "ship.r", "ship.T",
           "genset[1].omega_pu", "genset[1].P", "genset[1].Q", "genset[1].E_fd_pu", "bus.U_pu", "bus.f",
           "propulsion[1].omega_pu", "propulsion[1].M_pu", "propulsion[1].P_in", "propulsion[1].thrust",
           "propulsion[2].omega_pu", "propulsion[2].thrust",
           "bowThruster.omega_pu", "bowThruster.I_pu", "bowThruster.thrust", "bowThruster.side_force",
           "grid.P", "grid.Q", "quality.f_min", "quality.U_min_pu", "maneuver.turning_diameter"]


def experiments(md):
    """name -> (input table, stop time)."""
    from electricship import trials
    inputs = [v for v in md.modelVariables if v.causality == "input"]
    stop = float(md.defaultExperiment.stopTime)

    def start(v):
        return float(v.start == "true") if v.type == "Boolean" else float(v.start)
    dtype = [("time", np.float64)] + [(v.name, np.float64) for v in inputs]
    default = np.array([(0.0, *(start(v) for v in inputs)), (stop, *(start(v) for v in inputs))], dtype=dtype)
    raw = trials.read_table(trials.PAPER_TABLE_CSV)
    # every column as float (Booleans 0/1, as the cross-check's CSV readers expect)
    paper = np.array([tuple(float(x) for x in row) for row in raw],
                     dtype=[(n, np.float64) for n in raw.dtype.names])
    return {"default": (default, stop), "paper-maneuver": (paper, float(paper["time"][-1]))}


def simulate(table, stop):
    import fmpy
    return fmpy.simulate_fmu(str(FMU), start_time=0.0, stop_time=stop, step_size=STEP,
                             output_interval=STEP, input=table, output=OUTPUTS, validate=False)


def write(name, table, stop, result):
    import fmpy.util
    d = OUT / name
    d.mkdir(parents=True, exist_ok=True)
    fmpy.util.write_csv(d / "ElectricShip_in.csv", table)
    fmpy.util.write_csv(d / "ElectricShip_ref.csv", result)
    (d / "ElectricShip_ref.opt").write_text(f"StartTime, 0.0\nStopTime, {stop!r}\nStepSize, {STEP}\nRelTol, 1e-6\n")
    print(f"[cross-check] wrote {d.relative_to(ROOT)}/ElectricShip_{{in,ref}}.csv, _ref.opt ({len(result)} rows)")


def compare(name) -> list[str]:
    """Reruns one experiment from its committed files; returns the failures (empty = passed)."""
    import fmpy.util
    d = OUT / name
    opts = fmpy.util.read_ref_opt_file(str(d / "ElectricShip_ref.opt"))
    table = fmpy.util.read_csv(d / "ElectricShip_in.csv")
    reference = fmpy.util.read_csv(d / "ElectricShip_ref.csv")
    import fmpy
    result = fmpy.simulate_fmu(str(FMU), start_time=opts["StartTime"], stop_time=opts["StopTime"],
                               step_size=opts["StepSize"], output_interval=opts["StepSize"],
                               relative_tolerance=None, input=table, output=list(reference.dtype.names[1:]),
                               validate=False)
    failures = []
    outliers = fmpy.util.validate_result(result, reference, stop_time=opts["StopTime"])
    if outliers > BAND_PASS:
        failures.append(f"{name}: {outliers:.1%} of a signal's samples outside the cross-check band")
    if len(result) != len(reference) or np.any(result["time"] != reference["time"]):
        failures.append(f"{name}: the output times differ from the reference's")
        return failures
    for col in reference.dtype.names[1:]:
        ref, res = reference[col].astype(float), result[col].astype(float)
        # range of the signal; a signal that stays (numerically) constant is judged on 1e-6 of its size
        scale = max(float(np.ptp(ref)), 1e-6 * float(np.max(np.abs(ref))), 1e-12)
        dev = float(np.max(np.abs(res - ref))) / scale
        if dev > TOLERANCE:
            failures.append(f"{name}: {col} deviates by {dev:.2%} of its range (> {TOLERANCE:.0%})")
    return failures


def doc_body() -> str:
    """The docstring without its Usage paragraph: argparse writes the usage line."""
    return __doc__.split("\n\n", 1)[1].strip()


def parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="scripts/cross-check", description=doc_body(),
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--write", action="store_true",
                    help="regenerate the committed files of docs/cross-check/ instead of comparing with them")
    return ap


def main(argv) -> int:
    args = parser().parse_args(argv)
    if not FMU.is_file():
        print("[cross-check] error: build the FMU first: scripts/build-fmu", file=sys.stderr)
        return 1
    import fmpy
    md = fmpy.read_model_description(str(FMU))
    if args.write:
        for name, (table, stop) in experiments(md).items():
            write(name, table, stop, simulate(table, stop))
        return 0
    failures = [f for name in ("default", "paper-maneuver") for f in compare(name)]
    for f in failures:
        print(f"[cross-check] FAILED {f}", file=sys.stderr)
    if not failures:
        print("[cross-check] both experiments reproduce their references")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
