"""The steady 35 deg turn's kinematics (electricship.turn_kinematics, docs/mmg.md section 7a; issue 17
item 3): drift angle and pivot point from the FMU's own steady-turn outputs ship.u, ship.v, ship.r.

* Settled: the turning diameter of the kinematics, 2 U/r, equals the FMU's own circle fit of the
  track over the same window (maneuver.turning_diameter) within 1 %.
* A real ship's pivot point in a steady turn lies on the hull between the centre of gravity and
  the bow (IHO S-32, "pivot point"; SNAME PNA Vol. III: about 1/4 to 1/3 L from the bow): so it is
  with the MMG hull on the example vessel and with KVLCC2's captive-model hull.
* The paper's hull with its calibrated C66 puts the pivot AHEAD of the bow (0.60 L from G): no
  ship turns so; the docs and scripts/run-trial say so. Should a change of that hull bring the
  pivot onto the hull, this test fails and docs/mmg.md section 7a must be rewritten.
"""
from __future__ import annotations

import pytest

from electricship import turn_kinematics as tk


@pytest.fixture(scope="module")
def kin(fmu_path):
    return tk.measure(str(fmu_path), list(tk.RUNS))


@pytest.mark.parametrize("run", list(tk.RUNS))
def test_the_turn_has_settled_its_kinematic_diameter_is_the_fmus_circle_fit(kin, run):
    r = kin[run]
    assert 2.0 * r["radius_L"] == pytest.approx(r["turning_diameter_fit_L"], rel=0.01), r


@pytest.mark.parametrize("run", ["mmg", "kvlcc2"])
def test_with_the_mmg_hull_the_pivot_point_lies_on_the_hull_between_g_and_the_bow(kin, run):
    r = kin[run]
    assert 0.0 < r["pivot_L"] < 0.5, r
    assert 0.0 < r["drift_deg"] < 25.0, r  # the ship slips outward, bow in
    assert r["speed_ratio"] < 1.0, r


def test_with_the_paper_hull_the_pivot_point_lies_ahead_of_the_bow(kin):
    r = kin["paper"]
    assert r["pivot_L"] > 0.5, r  # measured 0.601 L (docs/mmg.md section 7a)
    # and it drifts more than either MMG hull in its turn (measured 29.0 deg against 21.7 and 19.1 deg)
    assert r["drift_deg"] > max(kin["mmg"]["drift_deg"], kin["kvlcc2"]["drift_deg"]), kin
