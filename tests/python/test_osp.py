"""The OSP Interface Specification file and an OSP system structure in libcosim.

* target/fmu/ElectricShip_OspModelDescription.xml (scripts/build-fmu, from the variable table)
  is valid against the OSP-IS schema, version 1.0.1 (tests/data/osp/, from the Open
  Simulation Platform's osp-validator; MPL-2.0, see tests/data/osp/README.md), names only
  variables of the FMU with their units, and has the port kinds the issue asks for;
* every port of it obeys the OSP-IS causality rules (checked port by port against the FMU's
  causalities; issue 16: one file for the closed ship and the external hull);
* examples/osp/OspSystemStructure.xml (valid against OspSystemStructure.xsd) connects the FMU
  to a second FMU, a pythonfmu bridge telegraph, by variable groups; libcosim runs it
  (examples/libcosim_osp.py), and the ship ends exactly where fmpy's FMU2Slave ends with the
  same set-points, while the telegraph has received pod 1's shaft torque and speed.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
import xmlschema

ROOT = Path(__file__).resolve().parents[2]
SCHEMAS = ROOT / "tests" / "data" / "osp"
OSP_MD = ROOT / "target" / "fmu" / "ElectricShip_OspModelDescription.xml"
NS = "{https://open-simulation-platform.com/OspModelDescription/1.0.1}"
H, N = 0.5, 40


@pytest.fixture(scope="module")
def md_schema():
    return xmlschema.XMLSchema(str(SCHEMAS / "OspModelDescription-1.0.1.xsd"))


def test_the_osp_model_description_is_valid_against_the_osp_is_schema(fmu_path, md_schema):
    assert OSP_MD.is_file(), "scripts/build-fmu writes it beside the FMU"
    md_schema.validate(str(OSP_MD))
    md_schema.validate(str(ROOT / "examples" / "osp" / "Telegraph_OspModelDescription.xml"))


def test_the_schema_check_rejects_a_misordered_file(md_schema, tmp_path):
    """A port whose two groups are swapped is refused: the validation above does check."""
    text = OSP_MD.read_text()
    start, end = text.index("<Force name=\"pod1_force\">"), text.index("</LinearVelocity>") + len("</LinearVelocity>")
    force_end = text.index("</Force>", start) + len("</Force>")
    swapped = text[:start] + text[force_end:end].strip() + text[start:force_end] + text[end:]
    bad = tmp_path / "bad.xml"
    bad.write_text(swapped)
    assert not md_schema.is_valid(str(bad))


PORTS = {"LinearMechanicalPort": ("Force", "LinearVelocity"), "AngularMechanicalPort": ("Torque", "AngularVelocity")}


def port_violations(root, variables):
    """The OSP-IS causality rules (the XSD's documentation of LinearMechanicalPortType and
    AngularMechanicalPortType; the osp-validator's VE_LinearMechanicalPort_1 and
    VE_AngularMechanicalPort_1), checked on a parsed file with the causalities of the FMU's
    modelDescription: every group's own variables have one causality; a port holds exactly
    its effort group then its flow group, of opposite causalities. Returns the violations."""
    bad = []

    def own(group):
        return {variables[v.get("ref")].causality for v in group.findall(NS + "Variable")}

    for group in root.iter():
        kind = group.tag.removeprefix(NS)
        if group.get("name") is None:
            continue
        if len(own(group)) > 1:
            bad.append(f"{kind} {group.get('name')}: mixed causalities {own(group)}")
        if kind in PORTS:
            children = [c for c in group if c.tag.startswith(NS)]
            kinds = tuple(c.tag.removeprefix(NS) for c in children)
            if kinds != PORTS[kind]:
                bad.append(f"{kind} {group.get('name')}: holds {kinds}")
                continue
            a, b = own(children[0]), own(children[1])
            if not ({*a, *b} == {"input", "output"} and len(a) == len(b) == 1):
                bad.append(f"{kind} {group.get('name')}: causalities {a} / {b}, not opposite")
    return bad


def test_every_port_obeys_the_osp_is_causality_rules(variables):
    """Port by port on the generated file (one file for both modes: the causalities are the
    modelDescription's, which hull.external does not change)."""
    import xml.etree.ElementTree as ET
    root = ET.parse(OSP_MD).getroot()
    assert port_violations(root, variables) == []
    ports = [g.get("name") for g in root.find(NS + "VariableGroups") if g.tag.removeprefix(NS) in PORTS]
    assert ports == ["vessel", "pod1", "pod2", "bowThruster", "sternThruster"]
    # the check does catch the file as it was before issue 16: a shaft port of two outputs
    # and a group of outputs and inputs
    old = ET.fromstring(
        f'<OspModelDescription xmlns="{NS[1:-1]}" version="1.0"><VariableGroups>'
        '<Generic name="mixed"><Variable ref="ship.u"/><Variable ref="vessel.u"/></Generic>'
        '<AngularMechanicalPort name="pod1_shaft"><Torque name="t"><Variable ref="propulsion[1].M_pu"/></Torque>'
        '<AngularVelocity name="w"><Variable ref="propulsion[1].omega_pu"/></AngularVelocity></AngularMechanicalPort>'
        '</VariableGroups></OspModelDescription>')
    found = port_violations(old, variables)
    assert len(found) == 2 and "mixed" in found[0] and "pod1_shaft" in found[1], found


def test_groups_name_fmu_variables_with_their_units(md, variables):
    import xml.etree.ElementTree as ET
    root = ET.parse(OSP_MD).getroot()
    refs = list(root.iter(NS + "Variable"))
    assert len(refs) >= 30
    for ref in refs:
        var = variables.get(ref.get("ref"))
        assert var is not None, ref.get("ref")
        assert ref.get("unit") == (var.unit or None) or (ref.get("unit") is None and var.type != "Real")
    groups = {}
    for child in root.find(NS + "VariableGroups"):
        groups.setdefault(child.tag.removeprefix(NS), []).append(child.get("name"))
    assert "AngularMechanicalPort" not in groups  # the FMU integrates its shafts in both modes
    assert groups["LinearMechanicalPort"] == ["vessel", "pod1", "pod2", "bowThruster", "sternThruster"]
    assert {"pod1_shaft", "ship_motion", "actuators_moment", "vessel_heading"} <= set(groups["Generic"])
    assert groups["BusFeedback"] == ["bus"]
    assert "pod1_setpoints" in groups["Generic"] and "external_grid" in groups["Generic"]
    assert {"thrust_setpoints", "thrust_available"} <= set(groups["Generic"])


def test_the_system_structure_is_valid():
    xmlschema.XMLSchema(str(SCHEMAS / "OspSystemStructure.xsd")).validate(
        str(ROOT / "examples" / "osp" / "OspSystemStructure.xml"))


def fmpy_run(new_sim, steps):
    sim = new_sim()
    sim.initialize(values={"propulsion[1].alpha_set": 0.3, "propulsion[2].alpha_set": 0.3})
    for _ in range(steps):
        sim.step(H)
    return {n: sim.get(n) for n in ("ship.u", "propulsion[1].M_pu", "propulsion[1].omega_pu")}


def test_libcosim_runs_the_osp_system_structure(fmu_path, new_sim):
    proc = subprocess.run([sys.executable, str(ROOT / "examples" / "libcosim_osp.py"), "--json"],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-4000:]
    result = json.loads(proc.stdout.strip().splitlines()[-1])
    assert result["ok"] and result["time"] == pytest.approx(N * H, rel=1e-12)
    ship, telegraph = result["ship"], result["telegraph"]
    assert ship["propulsion[1].alpha_set"] == 0.3 == telegraph["pod1_alpha"]
    end = fmpy_run(new_sim, N)
    assert {k: ship[k] for k in end} == end  # to the bit
    # the telegraph got pod 1's shaft port over the connection (values of the previous
    # communication point: the master transfers outputs before each step)
    before = fmpy_run(new_sim, N - 1)
    assert telegraph["pod1_torque"] == before["propulsion[1].M_pu"]
    assert telegraph["pod1_speed"] == before["propulsion[1].omega_pu"]
    assert telegraph["pod1_power"] == telegraph["pod1_torque"] * telegraph["pod1_speed"] > 0.0
