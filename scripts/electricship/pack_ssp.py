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
    resources/ExampleVessel.ssv  the vessel file vessels/arcticaborg.ssv (the example vessel
                                 "Arcticaborg": vessel.preset = 0 and every parameter but solver.*)
    resources/KTR025.ssv         the same with plant.K_TR = 0.25
    KVLCC2.ssd                   the KVLCC2 tanker (L = 320 m, MMG hull, one screw and rudder)
    resources/KVLCC2.ssv         the vessel file vessels/kvlcc2.ssv (vessel.preset = 1 and every
                                 parameter at the preset's value)

The parameter sets are the vessel files of vessels/ (docs/vessel-file.md), checked against the
FMU's modelDescription.xml by electricship/vessel_file.py before packing (a problem stops the
packing), with a configuration's overrides written into its copy. Each .ssd carries one
ParameterBinding, so every SSP tool (those that apply all bindings in order and those that
take the first) reads the same values. A vessel file lists every value at its preset's, so the
FMU's preset rule (docs/mmg.md §4) gives the same parameters whether a tool writes
vessel.preset first or last (tests/vessel_files.rs). The DefaultExperiment is the FMU's, with
the OSP annotation of its communication step.

The archive is deterministic (fixed time stamps, fixed order).
"""

from __future__ import annotations

import argparse
import re
import sys
import tempfile
import zipfile
import xml.etree.ElementTree as ET
from pathlib import Path
from xml.sax.saxutils import quoteattr

from electricship import vessel_file

ROOT = Path(__file__).resolve().parents[2]
VESSELS = ROOT / "vessels"
SSD_NS = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSC_NS = "http://ssp-standard.org/SSP1/SystemStructureCommon"
SSV_NS = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
OSP_ANNOTATION = "com.opensimulationplatform"
OSP_NS = "http://opensimulationplatform.com/SSP/OSPAnnotations"

# name of the parameter set -> (ssd file, vessel file under vessels/, overrides, description)
CONFIGURATIONS = {
    "ExampleVessel": ("SystemStructure.ssd", "arcticaborg.ssv", {}, "the example vessel (Arcticaborg), default parameters"),
    "KTR025": ("KTR025.ssd", "arcticaborg.ssv", {"plant.K_TR": "0.25"},
               "the example vessel with a bow thruster of power share K_TR = 0.25"),
    "KVLCC2": ("KVLCC2.ssd", "kvlcc2.ssv", {},
               "the KVLCC2 tanker at full scale (vessel.preset = 1: MMG hull, one screw and rudder)"),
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


def ssv(name: str, vessel: str, overrides: dict[str, str]) -> str:
    """The vessel file vessels/`vessel` as parameter set `name`, each override's value written
    into its entry (one entry a line, as write-vessel-files writes them)."""
    text = (VESSELS / vessel).read_text(encoding="utf-8")
    text, n = re.subn(r'(<ssv:ParameterSet [^>]*?name=)"[^"]*"', lambda m: f'{m.group(1)}{quoteattr(name)}', text, count=1)
    if n != 1:
        raise ValueError(f"vessels/{vessel}: no <ssv:ParameterSet name=...>")
    for pname, value in overrides.items():
        pattern = r'(<ssv:Parameter name=' + re.escape(quoteattr(pname)) + r'[^>]*><ssv:\w+ value=)"[^"]*"'
        text, n = re.subn(pattern, lambda m: f"{m.group(1)}{quoteattr(value)}", text)
        if n != 1:
            raise ValueError(f"vessels/{vessel}: {pname} is not one entry of the file")
    return text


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
    connectors = [(n, c, k) for n, c, k, _ in variables if c in ("input", "output") and k in TYPES]
    entries = []
    for set_name, (ssd_name, vessel, overrides, description) in CONFIGURATIONS.items():
        try:
            text = ssv(set_name, vessel, overrides)
            with tempfile.TemporaryDirectory() as d:  # the set as packed, checked as a vessel file
                (Path(d) / f"{set_name}.ssv").write_text(text, encoding="utf-8")
                checked = vessel_file.load(str(Path(d) / f"{set_name}.ssv"), str(fmu))
        except (ValueError, OSError) as exc:
            print(f"[pack-ssp] error: {set_name}: {exc}", file=sys.stderr)
            return 1
        entries.append((ssd_name, ssd(set_name, description, connectors, exp).encode()))
        entries.append((f"resources/{set_name}.ssv", text.encode()))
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
          f"({len(entries)} files; {len(checked.values)} parameters in a vessel file)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
