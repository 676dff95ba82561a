"""The FMU's FMI cross-check files (docs/cross-check/, written by `scripts/cross-check --write`)
are reproduced by a fresh fmpy run of the built FMU: the cross-check's band check (at most 10 %
of a signal's samples outside the band, the convention's "passed") and every sample within 1 %
of each signal's range (scripts/cross-check TOLERANCE)."""

from __future__ import annotations

import importlib
import shutil
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def load_cross_check():
    return importlib.import_module("electricship.cross_check")


cc = load_cross_check()


@pytest.mark.parametrize("experiment", ["default", "paper-maneuver"])
def test_the_fmu_reproduces_its_cross_check_reference(fmu_path, experiment):
    for name in ("ElectricShip_in.csv", "ElectricShip_ref.csv", "ElectricShip_ref.opt"):
        assert (cc.OUT / experiment / name).is_file(), name
    assert cc.compare(experiment) == []


def test_a_wrong_reference_is_caught(fmu_path, tmp_path, monkeypatch):
    """The comparison can fail: the maneuver's reference with the bow thruster's thrust
    halved is rejected, by name."""
    import fmpy.util
    shutil.copytree(cc.OUT / "paper-maneuver", tmp_path / "paper-maneuver")
    ref_csv = tmp_path / "paper-maneuver" / "ElectricShip_ref.csv"
    ref = fmpy.util.read_csv(ref_csv)
    ref["bowThruster.thrust"] *= 0.5
    fmpy.util.write_csv(ref_csv, ref)
    monkeypatch.setattr(cc, "OUT", tmp_path)
    failures = cc.compare("paper-maneuver")
    assert any("bowThruster.thrust" in f for f in failures), failures
