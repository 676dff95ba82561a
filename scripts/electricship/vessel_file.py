"""Vessel files (docs/vessel-file.md): one SSP 1.0 parameter set (.ssv) per ship, loaded and
validated against the FMU's modelDescription.

    vessel = vessel_file.load("vessels/kvlcc2.ssv", fmu)   # raises VesselFileError
    vessel.name       # "kvlcc2": the file's stem, used in the names of the output files
    vessel.preset     # its vessel.preset
    vessel.values     # {parameter name: value}, vessel.preset first, in the file's order

A vessel file lists vessel.preset and every other parameter of the FMU but the integrator's
(solver.*), each by its modelDescription name as <ssv:Real value=".." unit=".."/>,
<ssv:Integer value=".."/> or <ssv:Boolean value=".."/>. On load every problem is reported at
once, each naming the file, the line and the parameter: malformed XML, an unknown name (with the
closest known names), an output, input or calculated parameter, a run setting (solver.*), an
entry given twice, the wrong type, a value that is not a number or not finite, a value outside
the declared min/max, a missing or different unit (values are in the FMU's SI units, no unit is
converted), a unit not defined in the file's ssv:Units, a parameter missing from the file, and
an entry the FMU would read differently depending on whether a host writes vessel.preset before
or after it (docs/vessel-file.md §2).
"""
from __future__ import annotations

import difflib
import math
import os
import zipfile
from dataclasses import dataclass, field
from xml.etree import ElementTree as ET
from xml.parsers import expat

from electricship.paths import ROOT

if __name__ == "__main__":
    from electricship import venv_python

    venv_python.library_module(__doc__)

VESSELS_DIR = os.path.join(ROOT, "vessels")
SSV_NS = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
SSC_NS = "http://ssp-standard.org/SSP1/SystemStructureCommon"
PRESET = "vessel.preset"
# the shipped files of the presets (written by `cargo run --bin write-vessel-files`)
PRESET_FILES = {0: "arcticaborg.ssv", 1: "kvlcc2.ssv", 2: "dp_vessel.ssv"}
# a run setting, not the ship's: the integrator (src/fmi/vessel_file.rs, is_run_setting)
RUN_SETTING_PREFIXES = ("solver.",)
TYPES = ("Real", "Integer", "Boolean")
MAX_LISTED_MISSING = 8


class VesselFileError(ValueError):
    """A vessel file that cannot be used: `problems` lists each (file:line: parameter: reason)."""

    def __init__(self, path: str, problems: list[str]):
        self.path, self.problems = path, problems
        super().__init__(f"{path}: {len(problems)} problem(s) in the vessel file:\n  " + "\n  ".join(problems))


@dataclass
class Variable:
    """A variable of the modelDescription as the checks need it."""
    name: str
    kind: str
    causality: str
    unit: str | None
    min: float | None
    max: float | None
    start: str | None


@dataclass
class Vessel:
    """A validated vessel file."""
    path: str
    name: str
    preset: int
    description: str
    values: dict = field(default_factory=dict)


def model_variables(fmu: str) -> dict[str, Variable]:
    """The variables of `fmu` (an .fmu archive or a modelDescription.xml) by name."""
    if fmu.endswith(".fmu"):
        with zipfile.ZipFile(fmu) as zf:
            root = ET.fromstring(zf.read("modelDescription.xml"))
    else:
        root = ET.parse(fmu).getroot()
    out = {}
    for sv in root.iter("ScalarVariable"):
        t = next((c for c in sv if c.tag in TYPES + ("String", "Enumeration")), None)
        if t is None:
            continue
        num = (lambda a: float(t.get(a)) if t.get(a) is not None else None)
        out[sv.get("name")] = Variable(sv.get("name"), t.tag, sv.get("causality", "local"), t.get("unit"),
                                       num("min"), num("max"), t.get("start"))
    return out


def is_run_setting(name: str) -> bool:
    return name.startswith(RUN_SETTING_PREFIXES)


def vessel_parameters(variables: dict[str, Variable]) -> list[str]:
    """The names a complete vessel file lists: every parameter but the run settings."""
    return [n for n, v in variables.items() if v.causality == "parameter" and not is_run_setting(n)]


@dataclass
class _Entry:
    name: str | None
    line: int
    kind: str | None = None
    value: str | None = None
    unit: str | None = None
    value_line: int = 0
    count: int = 0


def _parse(path: str, text: bytes) -> tuple[dict, list[_Entry], set[str], list[str]]:
    """(root attributes, entries, units defined, problems) of the parameter set in `text`."""
    entries: list[_Entry] = []
    units: set[str] = set()
    problems: list[str] = []
    root: dict = {}
    stack: list[str] = []
    p = expat.ParserCreate(namespace_separator=" ")

    def start(tag, attrs):
        line = p.CurrentLineNumber
        ns, _, local = tag.rpartition(" ")
        if not stack:
            root.update(attrs, _tag=(ns, local))
        elif ns == SSV_NS and local == "Parameter" and stack[-1] == f"{SSV_NS} Parameters":
            entries.append(_Entry(attrs.get("name"), line))
        elif stack[-1] == f"{SSV_NS} Parameter" and entries:
            e = entries[-1]
            e.count += 1
            e.kind = local if ns == SSV_NS else f"{{{ns}}}{local}"
            e.value, e.unit, e.value_line = attrs.get("value"), attrs.get("unit"), line
        elif ns == SSC_NS and local == "Unit" and stack[-1] == f"{SSV_NS} Units":
            units.add(attrs.get("name", ""))
        stack.append(tag)

    p.StartElementHandler = start
    p.EndElementHandler = lambda tag: stack.pop()
    try:
        p.Parse(text, True)
    except expat.ExpatError as exc:
        problems.append(f"{path}:{exc.lineno}: not well-formed XML: {expat.errors.messages[exc.code]}")
    return root, entries, units, problems


def _value(e: _Entry, var: Variable):
    """(value, reason): the entry's value as the FMU's type, or the reason it is none."""
    if e.kind not in TYPES:
        return None, f"<ssv:{e.kind}> is not a type a vessel file uses (ssv:Real, ssv:Integer, ssv:Boolean)"
    if e.kind != var.kind:
        return None, f"wrong type: the FMU's {e.name} is {var.kind}, the file gives ssv:{e.kind}"
    if e.value is None:
        return None, f"<ssv:{e.kind}> has no value attribute"
    if e.kind == "Boolean":
        if e.value not in ("true", "false", "1", "0"):
            return None, f"value {e.value!r} is not a Boolean (true or false)"
        return e.value in ("true", "1"), None
    try:
        x = int(e.value) if e.kind == "Integer" else float(e.value)
    except ValueError:
        return None, f"value {e.value!r} is not {'an integer' if e.kind == 'Integer' else 'a number'}"
    if not math.isfinite(x):
        return None, f"value {e.value} is not finite"
    if var.min is not None and x < var.min:
        return None, f"value {x:g} is below the declared min = {var.min:g}"
    if var.max is not None and x > var.max:
        return None, f"value {x:g} is above the declared max = {var.max:g}"
    return x, None


def _unit_problem(e: _Entry, var: Variable, units: set[str]) -> str | None:
    if e.kind != "Real" or var.kind != "Real":
        return None
    if var.unit is not None and e.unit is None:
        return f"no unit: the FMU's unit is {var.unit!r} (write unit=\"{var.unit}\"; values are in the FMU's SI units)"
    if e.unit is not None and e.unit != var.unit:
        return (f"unit {e.unit!r} differs from the FMU's {var.unit!r} (values are in the FMU's SI units; "
                "no unit is converted)")
    if e.unit is not None and e.unit not in units:
        return f"unit {e.unit!r} is not defined in the file's <ssv:Units> (SSP 1.0 requires it)"
    return None


def closest(name: str, names: list[str], n: int = 3) -> list[str]:
    """Up to `n` known names nearest to `name`: those it begins (genset.P: genset.P_rated), then
    the closest by difflib's ratio."""
    first = [k for k in names if k.startswith(name) and k != name]
    more = difflib.get_close_matches(name, names, n=n, cutoff=0.6)
    return list(dict.fromkeys(first + more))[:n]


def _entry_problem(e: _Entry, variables: dict[str, Variable], seen: dict[str, int]) -> str | None:
    """Why the entry's name cannot be set from a vessel file (None: it can)."""
    if not e.name:
        return "<ssv:Parameter> without a name"
    var = variables.get(e.name)
    if var is None:
        close = closest(e.name, vessel_parameters(variables))
        hint = f"; the closest known names: {', '.join(close)}" if close else ""
        return f"unknown parameter (not a variable of the FMU){hint}"
    if var.causality != "parameter":
        return (f"is {'a calculated parameter' if var.causality == 'calculatedParameter' else 'an ' + var.causality}"
                ", not a parameter: the FMU computes it (a vessel file sets parameters only)")
    if is_run_setting(e.name):
        return "is a run setting (solver.*), not the ship's: give it to the run (the master or the script)"
    if e.name in seen:
        return f"given twice (first at line {seen[e.name]})"
    if e.count != 1:
        return "needs exactly one value element (<ssv:Real/>, <ssv:Integer/> or <ssv:Boolean/>)"
    return None


def read(path: str, variables: dict[str, Variable]) -> Vessel:
    """The vessel file at `path` checked against `variables` (without the order check, which
    needs the presets' files: `load` does both). Raises VesselFileError."""
    try:
        with open(path, "rb") as f:
            text = f.read()
    except OSError as exc:
        raise VesselFileError(path, [f"{path}: cannot be read: {exc.strerror}"]) from None
    root, entries, units, problems = _parse(path, text)
    if problems:  # not well-formed: the entries read so far say nothing
        raise VesselFileError(path, problems)
    if root.get("_tag") != (SSV_NS, "ParameterSet"):
        ns, local = root.get("_tag", ("", "?"))
        raise VesselFileError(path, [f"{path}: the root element is {{{ns}}}{local}, not an SSP 1.0 <ssv:ParameterSet>"])
    values, seen = {}, {}
    for e in entries:
        where = f"{path}:{e.line}: {e.name or '?'}"
        why = _entry_problem(e, variables, seen)
        if why is None:
            seen[e.name] = e.line
            value, why = _value(e, variables[e.name])
            why = why or _unit_problem(e, variables[e.name], units)
            if why is None:
                values[e.name] = value
        if why is not None:
            problems.append(f"{where}: {why}")
    missing = [n for n in vessel_parameters(variables) if n not in seen]
    if missing:
        listed = ", ".join(missing[:MAX_LISTED_MISSING]) + (" …" if len(missing) > MAX_LISTED_MISSING else "")
        problems.append(f"{path}: {len(missing)} parameter(s) missing: {listed} (a vessel file lists every parameter; "
                        "start from one of vessels/*.ssv)")
    if problems:
        raise VesselFileError(path, problems)
    preset = int(values.get(PRESET, 0))
    ordered = {PRESET: preset, **{k: v for k, v in values.items() if k != PRESET}}
    stem = os.path.splitext(os.path.basename(path))[0]
    return Vessel(path, stem, preset, root.get("description", ""), ordered)


def order_problems(vessel: Vessel, variables: dict[str, Variable], preset_values: dict) -> list[str]:
    """The entries the FMU would read differently when a host writes vessel.preset after them:
    a value equal to the example vessel's start value counts as "not set" then and takes preset
    k's value (docs/mmg.md §4). `preset_values`: preset k's parameters (its shipped file)."""
    if vessel.preset == 0:
        return []
    out = []
    for name, value in vessel.values.items():
        var = variables[name]
        if name == PRESET or var.start is None or name not in preset_values:
            continue
        start = _as_type(var.start, var.kind)
        if value == start and value != preset_values[name]:
            out.append(f"{vessel.path}: {name}: value {value} is the example vessel's (preset 0) and differs from preset "
                       f"{vessel.preset}'s {preset_values[name]}: a host that writes vessel.preset after it would replace "
                       f"it by {preset_values[name]} (docs/vessel-file.md §2); give a value that differs in the last "
                       "digit, or base the file on vessel.preset = 0")
    return out


def _as_type(text: str, kind: str):
    if kind == "Boolean":
        return text in ("true", "1")
    return int(text) if kind == "Integer" else float(text)


def load(path: str, fmu: str) -> Vessel:
    """The validated vessel file at `path` for `fmu` (an .fmu or a modelDescription.xml)."""
    variables = model_variables(fmu)
    vessel = read(path, variables)
    if vessel.preset != 0:
        base_path = os.path.join(VESSELS_DIR, PRESET_FILES[vessel.preset])
        base = read(base_path, variables) if os.path.abspath(base_path) != os.path.abspath(path) else vessel
        problems = order_problems(vessel, variables, base.values)
        if problems:
            raise VesselFileError(path, problems)
    return vessel


def load_or_exit(path: str, fmu: str, command: str) -> Vessel:
    """`load` for a command's --vessel option: a file with problems stops `command` with every
    problem named (SystemExit, exit status 1)."""
    try:
        return load(path, fmu)
    except VesselFileError as exc:
        raise SystemExit(f"{command}: --vessel {exc}") from None


def shipped(name: str) -> str | None:
    """The shipped file of a preset by its name (arcticaborg, kvlcc2, dp_vessel), else None."""
    path = os.path.join(VESSELS_DIR, f"{name}.ssv")
    return path if f"{name}.ssv" in PRESET_FILES.values() else None
