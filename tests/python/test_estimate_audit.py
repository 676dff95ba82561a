"""The audited estimate (hull.estimate_nonlinear = 3, docs/mmg.md section 5b) and its out-of-sample
validation on the S-175 through `scripts/validate-estimate --json` (issue 17, item 1).

* The FMU's nonlinear derivatives with family 3 are, on every published hull, the formulas that
  electricship.estimate_audit chose (an independent Python evaluation of the same published forms).
* The choice is out of sample: it does not move when the S-175's captive values change.
* The issue's target, fixed there and not widened: from the particulars alone the S-175's 35 deg
  turn advance and tactical diameter within 15 % of its captive-coefficient hull's, its 10/10
  overshoots within 3 deg. Where the honest estimate misses, the case is a strict xfail with the
  measured figure.
"""
from __future__ import annotations

import copy
import json
import subprocess
import sys

import pytest

from conftest import ROOT, package_env

from electricship import estimate_audit, published_hulls
from electricship import validate_estimate as ve

TARGET_REL_PCT = 15.0  # issue 17: advance and tactical diameter
TARGET_DEG = 3.0  # issue 17: 10/10 first and second overshoots
S175_MISSES = {
    "tactical_diameter_L": "measured: the S-175's tactical diameter from its particulars 3.00 L against 3.91 L with its "
                           "captive coefficients (-23.5 %): its nonlinear yaw damping in the drifting turn is too weak (N'_vvr -0.634 against -0.873, N'_vvv -0.272 against +0.031; docs/mmg.md section 5b)",
}


@pytest.fixture(scope="module")
def validation(fmu_path):
    """`scripts/validate-estimate --json` as its entry point runs it (python -m electricship.validate_estimate, the
    FMU given): stdout must be one JSON object."""
    out = subprocess.run([sys.executable, "-m", "electricship.validate_estimate", "--json", "--fmu", str(fmu_path),
                          "--hull", "kvlcc2", "kcs", "s175"], capture_output=True, text=True, check=True, cwd=ROOT,
                         env=package_env())
    return json.loads(out.stdout)


def test_the_fmus_audited_family_is_the_audits_choice_on_every_hull(validation):
    for hull in ("kvlcc2", "kcs", "s175"):
        assert validation[hull]["family"] == "audited" == ve.DEFAULT_FAMILY
        used = validation[hull]["estimate"]["coeffs"]
        want = estimate_audit.chosen_values(hull)
        for term, value in want.items():
            assert used[term] == pytest.approx(value, rel=1e-6, abs=1e-9), (hull, term, used[term], value)


def test_the_choice_does_not_look_at_the_s175(monkeypatch):
    chosen = {t: a["chosen"] for t, a in estimate_audit.audit().items()}
    scrambled = copy.deepcopy(published_hulls.HULLS)
    for term in estimate_audit.TERMS:
        scrambled["s175"]["hull"][term] = -10.0 * scrambled["s175"]["hull"][term] + 3.0
    monkeypatch.setattr(published_hulls, "HULLS", scrambled)
    assert {t: a["chosen"] for t, a in estimate_audit.audit().items()} == chosen


def test_the_json_gives_each_indicator_with_its_published_value_and_error(validation):
    for hull, r in validation.items():
        ind = r["indicators"]
        assert set(ind) == {"advance_L", "tactical_diameter_L", "overshoot1_deg", "overshoot2_deg"}, hull
        for key, v in ind.items():
            assert v["published"] == r["published"][key] and v["estimate"] == r["estimate"][key]
            if v["error_unit"] == "%":
                assert v["error"] == pytest.approx(100.0 * (v["estimate"] / v["published"] - 1.0))
            else:
                assert v["error"] == pytest.approx(v["estimate"] - v["published"])


@pytest.mark.parametrize("key", [
    pytest.param(k, marks=pytest.mark.xfail(strict=True, reason=S175_MISSES[k])) if k in S175_MISSES else k
    for k in ("advance_L", "tactical_diameter_L", "overshoot1_deg", "overshoot2_deg")])
def test_the_s175_out_of_sample_meets_the_issues_target(validation, key):
    v = validation["s175"]["indicators"][key]
    assert v["estimate"] is not None and v["published"] is not None, v
    limit = TARGET_REL_PCT if v["error_unit"] == "%" else TARGET_DEG
    assert abs(v["error"]) <= limit, (key, v)
