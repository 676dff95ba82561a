"""The FMU as a file: archive layout, modelDescription.xml against the FMI 2.0 schema and rules
(fmpy's validator and fmu-manipulation-toolbox's checker), and the names, causalities, types,
units and capability flags that docs/variables.md promises."""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest
from fmpy.validation import validate_fmu

# Knots and nautical miles are exact: 1 kn = 1852 m / 3600 s.
KNOT = 1852.0 / 3600.0

# name: (causality, type, unit or None when docs/variables.md names none)
INPUTS = {
    "propulsion[1].alpha_set": ("input", "Real", None),
    "propulsion[2].alpha_set": ("input", "Real", None),
    "propulsion[1].azimuth_set": ("input", "Real", "rad"),
    "propulsion[2].azimuth_set": ("input", "Real", "rad"),
    "rudder.angle_set": ("input", "Real", "rad"),
    "bowThruster.gamma_set": ("input", "Real", None),
    "sternThruster.gamma_set": ("input", "Real", None),
    "bowThruster.pitch_set": ("input", "Real", None),
    "sternThruster.pitch_set": ("input", "Real", None),
    "plant.n_online": ("input", "Integer", None),
    "maneuver.start": ("input", "Boolean", None),
    "grid.U_pu": ("input", "Real", None),
    "grid.f_pu": ("input", "Real", None),
}

OUTPUTS = {
    "ship.x": ("output", "Real", "m"),
    "ship.y": ("output", "Real", "m"),
    "ship.psi": ("output", "Real", "rad"),
    "ship.u": ("output", "Real", "m/s"),
    "ship.v": ("output", "Real", "m/s"),
    "ship.r": ("output", "Real", "rad/s"),
    "ship.speed": ("output", "Real", "m/s"),
    "ship.drift": ("output", "Real", "rad"),
    "ship.T": ("output", "Real", None),
    "bus.U_pu": ("output", "Real", None),
    "bus.f": ("output", "Real", "Hz"),
    "protection.tripped": ("output", "Boolean", None),
    "pms.blackout": ("output", "Boolean", None),
    "maneuver.advance": ("output", "Real", "m"),
    "maneuver.transfer": ("output", "Real", "m"),
    "maneuver.tactical_diameter": ("output", "Real", "m"),
    "maneuver.turning_diameter": ("output", "Real", "m"),
    "grid.P": ("output", "Real", "W"),
    "grid.Q": ("output", "Real", "var"),
}
for k in (1, 2):  # the example vessel has two generator sets
    OUTPUTS.update({
        f"genset[{k}].omega_pu": ("output", "Real", None),
        f"genset[{k}].M_D_pu": ("output", "Real", None),
        f"genset[{k}].M_G_pu": ("output", "Real", None),
        f"genset[{k}].I_pu": ("output", "Real", None),
        f"genset[{k}].P": ("output", "Real", "W"),
    })
for j in (1, 2):
    OUTPUTS.update({
        f"propulsion[{j}].omega_pu": ("output", "Real", None),
        f"propulsion[{j}].M_pu": ("output", "Real", None),
        f"propulsion[{j}].I_pu": ("output", "Real", None),
        f"propulsion[{j}].thrust": ("output", "Real", "N"),
    })
for thr in ("bowThruster", "sternThruster"):
    OUTPUTS.update({
        f"{thr}.omega_pu": ("output", "Real", None),
        f"{thr}.M_pu": ("output", "Real", None),
        f"{thr}.I_pu": ("output", "Real", None),
        f"{thr}.thrust": ("output", "Real", "N"),
        f"{thr}.side_force": ("output", "Real", "N"),
        f"{thr}.yaw_moment": ("output", "Real", None),  # N·m, spelt as the FMU likes
    })

PARAMETERS = {
    "grid.external": ("parameter", "Boolean", None),
    "ship.L": ("parameter", "Real", "m"),
    "ship.v0": ("parameter", "Real", "m/s"),
    "plant.K_TR": ("parameter", "Real", None),
    "solver.rtol": ("parameter", "Real", None),
    "solver.atol": ("parameter", "Real", None),
}

INTERFACE = {**INPUTS, **OUTPUTS, **PARAMETERS}


def test_archive_layout(fmu_path):
    with zipfile.ZipFile(fmu_path) as zf:
        names = zf.namelist()
        assert zf.testzip() is None
    assert names[0] == "modelDescription.xml"
    assert "binaries/linux64/ElectricShip.so" in names
    assert all(n == "modelDescription.xml" or n.startswith(("binaries/", "resources/", "documentation/"))
               for n in names), names


def test_archive_is_reproducible(fmu_path, tmp_path):
    """scripts/build-fmu packs with fixed time stamps and order: the archive's entries carry no
    build date."""
    with zipfile.ZipFile(fmu_path) as zf:
        assert {i.date_time for i in zf.infolist()} == {(1980, 1, 1, 0, 0, 0)}


def test_fmpy_validate_fmu_finds_no_problem(fmu_path):
    assert validate_fmu(str(fmu_path)) == []


def fmutool_executable() -> str:
    candidate = Path(sys.executable).with_name("fmutool")
    if candidate.exists():
        return str(candidate)
    found = shutil.which("fmutool")
    assert found, "fmutool (fmu-manipulation-toolbox) is not installed"
    return found


def test_fmutool_check_passes(fmu_path):
    proc = subprocess.run([fmutool_executable(), "-input", str(fmu_path), "-check"],
                          capture_output=True, text=True, timeout=120)
    output = proc.stdout + proc.stderr
    assert proc.returncode == 0, output
    errors = [line for line in output.splitlines()
              if re.match(r"\s*(ERROR|FATAL|CRITICAL)\b", line)]
    assert errors == [], output
    assert "compliant with FMI-2.0" in output, output


def test_fmi_version_and_identifiers(md):
    assert md.fmiVersion == "2.0"
    assert md.modelName == "ElectricShip"
    assert md.coSimulation is not None and md.coSimulation.modelIdentifier == "ElectricShip"
    # Model Exchange from the same binary (docs/fmi-reference.md, "Model Exchange")
    assert md.modelExchange is not None and md.modelExchange.modelIdentifier == "ElectricShip"
    assert md.variableNamingConvention == "structured"
    assert re.fullmatch(r"\{?[0-9a-fA-F]{8}-[0-9a-fA-F]{4}-[0-9a-fA-F]{4}-[0-9a-fA-F]{4}-"
                        r"[0-9a-fA-F]{12}\}?", md.guid), md.guid


@pytest.mark.parametrize("name", sorted(INTERFACE))
def test_interface_variable(variables, name):
    causality, type_, unit = INTERFACE[name]
    assert name in variables, f"{name} (docs/variables.md) is missing"
    v = variables[name]
    assert v.causality == causality, name
    assert v.type == type_, name
    if unit is not None:
        assert v.unit == unit, name
    if causality == "input":
        assert v.start is not None, f"input {name} needs a start value"
    if name.endswith("_pu"):
        assert v.description and re.search(r"per.unit|rated|rating|nominal", v.description), \
            f"{name}: a per-unit quantity's description names its base"


def test_outputs_listed_in_model_structure(md, variables):
    listed = {u.variable.name for u in md.outputs}
    declared = {name for name, v in variables.items() if v.causality == "output"}
    assert listed == declared


def test_value_references_unique_per_type(variables):
    seen = {}
    for v in variables.values():
        key = (v.type, v.valueReference)
        assert key not in seen, f"{v.name} and {seen[key]} share a value reference"
        seen[key] = v.name


def test_example_vessel_start_values(variables):
    assert float(variables["ship.L"].start) == pytest.approx(65.1, rel=1e-12)
    assert float(variables["ship.v0"].start) == pytest.approx(13 * KNOT, rel=1e-9)
    # 150 kW / 3240 kW as built (Table 1 rounds it to 0.05)
    assert float(variables["plant.K_TR"].start) == pytest.approx(150.0 / 3240.0, rel=1e-12)


def test_default_experiment_is_the_papers_maneuver(md, variables):
    """stopTime = 40·L/v0: T runs to 40 (docs/model.md §16a); 40 · 65.1 m / (13 kn) = 389.37 s."""
    L = float(variables["ship.L"].start)
    v0 = float(variables["ship.v0"].start)
    de = md.defaultExperiment
    assert de is not None
    assert float(de.startTime or 0.0) == 0.0
    assert float(de.stopTime) == pytest.approx(40 * L / v0, rel=1e-6)
    assert float(de.stopTime) == pytest.approx(389.37, abs=0.01)


def test_capability_flags(md):
    cs = md.coSimulation
    # implemented and tested (tests/python/test_state.py, test_simulate.py)
    assert cs.canHandleVariableCommunicationStepSize is True
    assert cs.canGetAndSetFMUstate is True
    assert cs.canSerializeFMUstate is True
    # the FMU allocates with Rust's allocator and never calls the host's memory callbacks
    assert cs.canNotUseMemoryManagementFunctions is True
    # not implemented: must be false
    assert cs.canInterpolateInputs is False
    assert cs.maxOutputDerivativeOrder == 0
    assert cs.canRunAsynchronuously is False
    assert cs.providesDirectionalDerivative is False
    assert cs.needsExecutionTool is False
    assert cs.canBeInstantiatedOnlyOncePerProcess is False
