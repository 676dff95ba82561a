"""The CSV form of a recorded maneuver (a sea trial or a model test) that scripts/identify reads
and writes (docs/mmg.md section 8, "Identification from a sea trial").

One file per maneuver. Lines that start with '#' are comments. The first other line is the header:
`time` first, then any of the FMU's inputs (the commands) and of its measured outputs, each named
as the FMU names it, optionally followed by a unit in brackets: `rudder.angle_set [deg]`. Without
a unit a column is in the FMU's own (SI) unit. Every later line is one sample, times strictly
increasing. Commands are held from their sample to the next (the FMU's input between
communication points); measured values are compared at the samples.

Plain numpy; used by electricship.identify (scripts/identify) and its test.
"""
from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass, field

if __name__ == "__main__":
    from electricship import venv_python

    venv_python.library_module(__doc__)

import numpy as np

# The inputs a record may command (the FMU's input names, their SI unit). At least one steering
# command and one telegraph are required; an input not given keeps the FMU's start value.
STEERING = ("rudder.angle_set", "propulsion[1].azimuth_set", "propulsion[2].azimuth_set")
COMMANDS = {
    "rudder.angle_set": "rad", "propulsion[1].azimuth_set": "rad", "propulsion[2].azimuth_set": "rad",
    "propulsion[1].alpha_set": "1", "propulsion[2].alpha_set": "1",
    "bowThruster.gamma_set": "1", "bowThruster.pitch_set": "1",
    "sternThruster.gamma_set": "1", "sternThruster.pitch_set": "1",
}
# The measured motion (the FMU's outputs): earth frame x north, y east, heading + to starboard.
# At least one of ship.psi and ship.r is required.
MEASURED = {"ship.u": "m/s", "ship.v": "m/s", "ship.speed": "m/s", "ship.psi": "rad", "ship.r": "rad/s",
            "ship.x": "m", "ship.y": "m"}
# unit written -> (SI unit, factor to SI)
UNITS = {"s": ("s", 1.0), "rad": ("rad", 1.0), "deg": ("rad", math.pi / 180.0), "rad/s": ("rad/s", 1.0),
         "deg/s": ("rad/s", math.pi / 180.0), "m/s": ("m/s", 1.0), "kn": ("m/s", 1852.0 / 3600.0),
         "m": ("m", 1.0), "1": ("1", 1.0)}
# the units the written files use (the ones a trial log usually has)
WRITE_UNITS = {"rad": "deg", "rad/s": "deg/s"}
HEADER = re.compile(r"^\s*([A-Za-z_][\w.\[\]]*)\s*(?:\[\s*([^\]]+?)\s*\])?\s*$")


class TrialFormatError(ValueError):
    """A file that is not in the documented form; the message names the file, line and column."""


@dataclass
class Record:
    """One maneuver: sample times (s), commands and measured channels, all in SI units."""

    name: str
    time: np.ndarray
    commands: dict = field(default_factory=dict)
    measured: dict = field(default_factory=dict)

    def steering(self) -> str:
        return next(n for n in STEERING if n in self.commands)


def _column(path: str, token: str, col: int) -> tuple[str, float]:
    m = HEADER.match(token)
    if not m:
        raise TrialFormatError(f"{path}: header column {col + 1} {token!r} is not NAME or NAME [unit]")
    name, unit = m.group(1), m.group(2)
    si = "s" if name == "time" else COMMANDS.get(name) or MEASURED.get(name)
    if si is None:
        raise TrialFormatError(
            f"{path}: header column {col + 1} {name!r} is neither time, a command ({', '.join(COMMANDS)}) nor a "
            f"measured channel ({', '.join(MEASURED)})")
    if unit is None:
        return name, 1.0
    if unit not in UNITS or UNITS[unit][0] != si:
        ok = [u for u, (s, _) in UNITS.items() if s == si]
        raise TrialFormatError(f"{path}: column {name!r}: unit [{unit}] is not one of [{'], ['.join(ok)}]")
    return name, UNITS[unit][1]


def read(path: str) -> Record:
    """Reads and checks one record; TrialFormatError names what is wrong."""
    try:
        with open(path, encoding="utf-8") as fh:
            lines = [(i + 1, ln.strip()) for i, ln in enumerate(fh) if ln.strip() and not ln.lstrip().startswith("#")]
    except (OSError, UnicodeDecodeError) as exc:
        raise TrialFormatError(f"{path}: cannot be read: {exc}") from exc
    if not lines:
        raise TrialFormatError(f"{path}: no header line")
    tokens = [t.strip() for t in lines[0][1].split(",")]
    cols = [_column(path, t, i) for i, t in enumerate(tokens)]
    names = [n for n, _ in cols]
    if names[0] != "time":
        raise TrialFormatError(f"{path}: the first column must be time (s), not {names[0]!r}")
    dup = {n for n in names if names.count(n) > 1}
    if dup:
        raise TrialFormatError(f"{path}: column {sorted(dup)[0]!r} appears twice")
    if not any(n in STEERING for n in names):
        raise TrialFormatError(f"{path}: no steering command: one of the columns {', '.join(STEERING)} is required")
    if not any(n in ("propulsion[1].alpha_set", "propulsion[2].alpha_set") for n in names):
        raise TrialFormatError(f"{path}: no telegraph: propulsion[1].alpha_set or propulsion[2].alpha_set is required "
                               "(a command not given keeps the FMU's start value, alpha_set = 0: the drive stopped)")
    if not any(n in ("ship.psi", "ship.r") for n in names):
        raise TrialFormatError(f"{path}: no heading: one of the columns ship.psi, ship.r is required")
    rows = []
    for lineno, text in lines[1:]:
        cells = text.split(",")
        if len(cells) != len(names):
            raise TrialFormatError(f"{path}: line {lineno}: {len(cells)} values for {len(names)} columns")
        try:
            rows.append([float(c) for c in cells])
        except ValueError:
            bad = next(i for i, c in enumerate(cells) if not _is_float(c))
            raise TrialFormatError(f"{path}: line {lineno}, column {names[bad]!r}: {cells[bad].strip()!r} is not a number") from None
    if len(rows) < 3:
        raise TrialFormatError(f"{path}: {len(rows)} samples; at least 3 are needed")
    data = np.array(rows)
    for j, n in enumerate(names):
        if not np.all(np.isfinite(data[:, j])):
            i = int(np.nonzero(~np.isfinite(data[:, j]))[0][0])
            raise TrialFormatError(f"{path}: sample {i + 1}, column {n!r}: not a finite number")
    t = data[:, 0] * cols[0][1]
    if np.any(np.diff(t) <= 0):
        i = int(np.nonzero(np.diff(t) <= 0)[0][0])
        raise TrialFormatError(f"{path}: column 'time': sample {i + 2} ({t[i + 1]:g} s) does not follow {t[i]:g} s")
    rec = Record(os.path.splitext(os.path.basename(path))[0], t)
    for j, (n, f) in enumerate(cols[1:], start=1):
        (rec.commands if n in COMMANDS else rec.measured)[n] = data[:, j] * f
    if "ship.psi" in rec.measured:
        rec.measured["ship.psi"] = np.unwrap(rec.measured["ship.psi"])
    return rec


def _is_float(s: str) -> bool:
    try:
        float(s)
        return True
    except ValueError:
        return False


def write(path: str, rec: Record, comments: list[str] | None = None) -> None:
    """Writes a record in the form read() reads: angles in deg, rates in deg/s."""
    names = list(rec.commands) + list(rec.measured)
    units = [COMMANDS.get(n) or MEASURED[n] for n in names]
    shown = [WRITE_UNITS.get(u, u) for u in units]
    cols = [rec.time] + [(rec.commands.get(n) if n in rec.commands else rec.measured[n]) / UNITS[s][1]
                         for n, s in zip(names, shown)]
    with open(path, "w", encoding="utf-8") as fh:
        for c in comments or []:
            fh.write(f"# {c}\n")
        fh.write(",".join(["time [s]"] + [f"{n} [{s}]" for n, s in zip(names, shown)]) + "\n")
        for row in np.column_stack(cols):
            fh.write(",".join(f"{v:.10g}" for v in row) + "\n")


def resample(rec: Record, interval: float) -> Record:
    """The record on the grid t0, t0 + interval, ...: commands as held (the sample at or before
    each grid time), measured channels linearly interpolated."""
    t = np.arange(rec.time[0], rec.time[-1] + 1e-9 * interval, interval)
    held = np.searchsorted(rec.time, t + 1e-9 * interval, side="right") - 1
    out = Record(rec.name, t)
    out.commands = {n: v[held] for n, v in rec.commands.items()}
    out.measured = {n: np.interp(t, rec.time, v) for n, v in rec.measured.items()}
    return out


def truncate(rec: Record, duration: float) -> Record:
    """The record's first `duration` seconds."""
    keep = rec.time <= rec.time[0] + duration + 1e-9
    out = Record(rec.name, rec.time[keep])
    out.commands = {n: v[keep] for n, v in rec.commands.items()}
    out.measured = {n: v[keep] for n, v in rec.measured.items()}
    return out
