"""The SSP 1.0 package target/fmu/ElectricShip.ssp (scripts/build-fmu → scripts/pack-ssp).

Its .ssd and .ssv files are valid against the SSP 1.0 schemas (those that FMPy ships); the
example vessel's parameter sets set every parameter of the FMU by name, the KVLCC2 set only
vessel.preset = 1 (scripts/pack-ssp says why); libcosim (libcosimpy) and Ecos (ecospy) load and
run the three configurations (examples/ssp_run.py), and both end exactly, to the bit, where
fmpy's FMU2Slave ends when given the .ssv's values and the same inputs at the same moment:
libcosim sets the inputs' initial values before initialization, Ecos's set_real comes after it
(for KVLCC2, which starts under way at vessel.u_start with its drives at their alpha_set, the
two differ; for the example vessel, which starts at rest, they do not)."""

from __future__ import annotations

import json
import subprocess
import sys
import zipfile
import xml.etree.ElementTree as ET
from pathlib import Path

import fmpy
import pytest
import xmlschema

ROOT = Path(__file__).resolve().parents[2]
SSP = ROOT / "target" / "fmu" / "ElectricShip.ssp"
SSP_SCHEMAS = Path(fmpy.__file__).parent / "ssp" / "schema"
SSV_NS = "{http://ssp-standard.org/SSP1/SystemStructureParameterValues}"

def load_example(name: str):
    """examples/NAME.py imported by its file (the examples are scripts, not a package)."""
    import importlib.util

    spec = importlib.util.spec_from_file_location(name, ROOT / "examples" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


ssp_run = load_example("ssp_run")


@pytest.fixture(scope="module")
def package(fmu_path, tmp_path_factory) -> Path:
    assert SSP.is_file(), "scripts/build-fmu builds target/fmu/ElectricShip.ssp"
    d = tmp_path_factory.mktemp("ssp")
    zipfile.ZipFile(SSP).extractall(d)
    return d


def parameter_set(package: Path, name: str) -> dict:
    root = ET.parse(package / "resources" / f"{name}.ssv").getroot()
    assert root.get("name") == name
    out = {}
    for p in root.iter(SSV_NS + "Parameter"):
        (value,) = list(p)
        kind = value.tag.removeprefix(SSV_NS)
        raw = value.get("value")
        out[p.get("name")] = {"Real": float, "Integer": int, "Boolean": lambda s: s == "true"}[kind](raw)
    return out


def test_the_package_is_valid_ssp_1_0(package):
    ssd_schema = xmlschema.XMLSchema(str(SSP_SCHEMAS / "SystemStructureDescription.xsd"))
    ssv_schema = xmlschema.XMLSchema(str(SSP_SCHEMAS / "SystemStructureParameterValues.xsd"))
    names = sorted(p.relative_to(package).as_posix() for p in package.rglob("*") if p.is_file())
    assert names == ["KTR025.ssd", "KVLCC2.ssd", "SystemStructure.ssd", "resources/ElectricShip.fmu",
                     "resources/ExampleVessel.ssv", "resources/KTR025.ssv", "resources/KVLCC2.ssv"]
    for ssd in ("SystemStructure.ssd", "KTR025.ssd", "KVLCC2.ssd"):
        ssd_schema.validate(str(package / ssd))
    for ssv in ("ExampleVessel", "KTR025", "KVLCC2"):
        ssv_schema.validate(str(package / "resources" / f"{ssv}.ssv"))
    assert (package / "resources" / "ElectricShip.fmu").read_bytes() == (ROOT / "target/fmu/ElectricShip.fmu").read_bytes()


def test_the_parameter_sets_cover_every_parameter(package, variables):
    example, alternative = parameter_set(package, "ExampleVessel"), parameter_set(package, "KTR025")
    params = {n for n, v in variables.items() if v.causality == "parameter"}
    assert set(example) == set(alternative) == params
    for name in (n for n in params if variables[n].type == "Real"):
        assert example[name] == float(variables[name].start), name
    assert {n for n in params if example[n] != alternative[n]} == {"plant.K_TR"}
    assert alternative["plant.K_TR"] == 0.25
    # the preset's set lists the preset alone: the example vessel's values would override it
    assert parameter_set(package, "KVLCC2") == {"vessel.preset": 1}


def fmpy_run(new_sim, params: dict, inputs: dict, inputs_before_init: bool) -> dict:
    sim = new_sim()
    sim.initialize(values={**params, **inputs} if inputs_before_init else params)
    for name, value in ({} if inputs_before_init else inputs).items():
        sim.set(name, value)
    for _ in range(ssp_run.N):
        sim.step(ssp_run.H)
    return {name: sim.get(name) for name in ssp_run.WATCHED}


def test_libcosim_and_ecos_run_the_three_configurations_as_fmpy_does(package, new_sim):
    proc = subprocess.run([sys.executable, str(ROOT / "examples" / "ssp_run.py"), "--json"],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-4000:]
    results = json.loads(proc.stdout.strip().splitlines()[-1])
    assert set(results) == {f"{m}:{c}" for m in ("libcosim", "ecos") for c in ssp_run.CONFIGS}
    for config, (_, inputs) in ssp_run.CONFIGS.items():
        params = parameter_set(package, config)
        assert results[f"libcosim:{config}"] == fmpy_run(new_sim, params, inputs, True), config
        assert results[f"ecos:{config}"] == fmpy_run(new_sim, params, inputs, False), config
    # the KVLCC2 set is the tanker: its length, no tunnel thruster, in its steady 35 deg turn from
    # t = 0 (init.steady: the rudder is an initial input; the turn's speed loss from 7.97 m/s)
    kvlcc2 = results["libcosim:KVLCC2"]
    assert kvlcc2["ship.L"] == 320.0 and kvlcc2["plant.K_TR"] == 0.0 and kvlcc2["bowThruster.thrust"] == 0.0
    assert 2.0 < kvlcc2["ship.u"] < 4.0 and kvlcc2["ship.r"] > 0   # m/s; rudder to starboard turns it to starboard
    # the alternative configuration is another ship: a bigger bow thruster pushes harder
    assert results["libcosim:KTR025"]["bowThruster.thrust"] > 3 * results["libcosim:ExampleVessel"]["bowThruster.thrust"]
