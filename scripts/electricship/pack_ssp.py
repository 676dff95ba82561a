#!/usr/bin/env python3
"""Usage: scripts/pack-ssp [FMU] [OUTPUT]   (defaults: target/fmu/ElectricShip.fmu,
                                          target/fmu/ElectricShip.ssp)

Packs the SSP 1.0 package of ElectricShip: target/fmu/ElectricShip.ssp.

    SystemStructure.ssd          the example vessel: one component "ship" (the FMU), its
                                 inputs and outputs as connectors, parameters from
                                 resources/ExampleVessel.ssv
    KTR025.ssd                   the same system with resources/KTR025.ssv: the alternative
                                 configuration, a bow thruster of power share K_TR = 0.25
    resources/ElectricShip.fmu   the FMU (scripts/build-fmu builds it first)
    resources/ExampleVessel.ssv  every parameter of the FMU at its start value (the example
                                 vessel "Arcticaborg", docs/parameters.md)
    resources/KTR025.ssv         the example vessel's parameters with plant.K_TR = 0.25
    KVLCC2.ssd                   the KVLCC2 tanker (L = 320 m, MMG hull, one screw and rudder)
    resources/KVLCC2.ssv         vessel.preset = 1 and nothing else

The parameter sets set parameters by name, read from the FMU's modelDescription.xml (which is
generated from the variable table). Each .ssd carries one ParameterBinding, so every SSP tool
(those that apply all bindings in order and those that take the first) reads the same values.

A set of the example vessel lists every parameter (its start value, or the override). A preset
set (KVLCC2) lists vessel.preset and only the values that must differ from the preset's: the
FMU counts a parameter whose value differs from the current preset's as set by the user and
keeps it whatever the order of the writes (docs/mmg.md §4), so listing the example vessel's
start values beside vessel.preset = 1 would override the tanker with the example vessel. To
change a KVLCC2 parameter, add it to the preset's overrides in CONFIGURATIONS; a value equal to
the example vessel's start value cannot be told from "not set" and is replaced by the preset's.
The DefaultExperiment is the FMU's, with the OSP annotation of its communication step.

The archive is deterministic (fixed time stamps, fixed order).
"""

from __future__ import annotations

import argparse
import sys
import zipfile
import xml.etree.ElementTree as ET
from pathlib import Path
from xml.sax.saxutils import quoteattr

ROOT = Path(__file__).resolve().parents[2]
SSD_NS = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSC_NS = "http://ssp-standard.org/SSP1/SystemStructureCommon"
SSV_NS = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
OSP_ANNOTATION = "com.opensimulationplatform"
OSP_NS = "http://opensimulationplatform.com/SSP/OSPAnnotations"

# name of the parameter set -> (ssd file, overrides, description, every parameter listed?):
# a full set lists every parameter at its start value or the override; a preset set lists only
# its overrides (vessel.preset and what must differ from the preset's values).
CONFIGURATIONS = {
    "ExampleVessel": ("SystemStructure.ssd", {}, "the example vessel (Arcticaborg), default parameters", True),
    "KTR025": ("KTR025.ssd", {"plant.K_TR": "0.25"},
               "the example vessel with a bow thruster of power share K_TR = 0.25", True),
    "KVLCC2": ("KVLCC2.ssd", {"vessel.preset": "1"},
               "the KVLCC2 tanker at full scale (vessel.preset = 1: MMG hull, one screw and rudder)", False),
}
TYPES = ("Real", "Integer", "Boolean", "String")


def read_model_description(fmu: Path):
    with zipfile.ZipFile(fmu) as zf:
        root = ET.fromstring(zf.read("modelDescription.xml"))
    variables = []
    for sv in root.iter("ScalarVariable"):
        kind = next(c for c in sv if c.tag in TYPES or c.tag == "Enumeration")
        variables.append((sv.get("name"), sv.get("causality", "local"), kind.tag, kind.get("start")))
    exp = root.find("DefaultExperiment")
    return variables, exp


def ssv(name: str, params: list[tuple[str, str, str]]) -> str:
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f'<ssv:ParameterSet xmlns:ssv="{SSV_NS}" version="1.0" name="{name}">',
             "  <ssv:Parameters>"]
    for pname, kind, value in params:
        lines.append(f"    <ssv:Parameter name={quoteattr(pname)}><ssv:{kind} value={quoteattr(value)}/></ssv:Parameter>")
    lines += ["  </ssv:Parameters>", "</ssv:ParameterSet>", ""]
    return "\n".join(lines)


def ssd(set_name: str, description: str, connectors, exp) -> str:
    start, stop = exp.get("startTime", "0"), exp.get("stopTime")
    step = exp.get("stepSize")
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f'<ssd:SystemStructureDescription xmlns:ssd="{SSD_NS}" xmlns:ssc="{SSC_NS}" xmlns:osp="{OSP_NS}"',
             f'    name="ElectricShip-{set_name}" version="1.0">',
             f'  <ssd:System name="ElectricShip" description={quoteattr(description)}>',
             "    <ssd:Elements>",
             '      <ssd:Component name="ship" type="application/x-fmu-sharedlibrary" source="resources/ElectricShip.fmu">',
             "        <ssd:Connectors>"]
    for name, causality, kind in connectors:
        lines.append(f"          <ssd:Connector name={quoteattr(name)} kind=\"{causality}\"><ssc:{kind}/></ssd:Connector>")
    lines += ["        </ssd:Connectors>",
              "        <ssd:ParameterBindings>",
              f'          <ssd:ParameterBinding source="resources/{set_name}.ssv"/>',
              "        </ssd:ParameterBindings>",
              "      </ssd:Component>",
              "    </ssd:Elements>",
              "  </ssd:System>",
              f'  <ssd:DefaultExperiment startTime="{start}" stopTime="{stop}">',
              "    <ssd:Annotations>",
              f'      <ssc:Annotation type="{OSP_ANNOTATION}">',
              f'        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="{step}"/></osp:Algorithm>',
              "      </ssc:Annotation>",
              "    </ssd:Annotations>",
              "  </ssd:DefaultExperiment>",
              "</ssd:SystemStructureDescription>", ""]
    return "\n".join(lines)


def doc_body() -> str:
    """The docstring without its Usage paragraph: argparse writes the usage line."""
    return __doc__.split("\n\n", 1)[1].strip()


def parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="scripts/pack-ssp", description=doc_body(),
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("fmu", nargs="?", type=Path, default=ROOT / "target" / "fmu" / "ElectricShip.fmu",
                    help="the FMU to pack (default target/fmu/ElectricShip.fmu)")
    ap.add_argument("out", nargs="?", type=Path, default=ROOT / "target" / "fmu" / "ElectricShip.ssp",
                    help="the SSP package to write (default target/fmu/ElectricShip.ssp)")
    return ap


def main(argv: list[str]) -> int:
    args = parser().parse_args(argv)
    fmu, out = args.fmu, args.out
    if not fmu.is_file():
        print(f"[pack-ssp] error: {fmu} is missing: run scripts/build-fmu", file=sys.stderr)
        return 1
    variables, exp = read_model_description(fmu)
    if exp is None or exp.get("stopTime") is None or exp.get("stepSize") is None:
        print("[pack-ssp] error: modelDescription.xml has no complete DefaultExperiment", file=sys.stderr)
        return 1
    params = [(n, k, s) for n, c, k, s in variables if c == "parameter" and s is not None]
    connectors = [(n, c, k) for n, c, k, _ in variables if c in ("input", "output") and k in TYPES]
    known = {n for n, _, _ in params}
    entries = []
    for set_name, (ssd_name, overrides, description, full) in CONFIGURATIONS.items():
        unknown = set(overrides) - known
        if unknown:
            print(f"[pack-ssp] error: {set_name} sets unknown parameters {sorted(unknown)}", file=sys.stderr)
            return 1
        values = [(n, k, overrides.get(n, s)) for n, k, s in params if full or n in overrides]
        entries.append((ssd_name, ssd(set_name, description, connectors, exp).encode()))
        entries.append((f"resources/{set_name}.ssv", ssv(set_name, values).encode()))
    entries.sort(key=lambda e: (e[0] != "SystemStructure.ssd", e[0]))
    entries.insert(1, ("resources/ElectricShip.fmu", fmu.read_bytes()))
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_suffix(".ssp.part")
    with zipfile.ZipFile(tmp, "w", compression=zipfile.ZIP_DEFLATED, compresslevel=9) as zf:
        for arcname, data in entries:
            info = zipfile.ZipInfo(arcname, date_time=(1980, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = (0o100644) << 16
            info.create_system = 3
            zf.writestr(info, data)
    tmp.replace(out)
    print(f"[pack-ssp] wrote {out.relative_to(ROOT) if out.is_relative_to(ROOT) else out} "
          f"({len(entries)} files; {len(params)} parameters in a full set)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
