"""A hull from the particulars (hull.estimate = true, docs/mmg.md section 5) through fmpy.

KVLCC2's preset (vessel.preset = 1, MMG hull) with every hull coefficient estimated from its
particulars (Clarke et al. 1983 linear; nonlinear: the default hull.estimate_nonlinear = 3, per term
the regression nearest to KVLCC2's and KCS's captive values, docs/mmg.md section 5b) runs a 35 deg starboard turning circle, and so does a smaller full-form ship of which
only the particulars are set. Checked: the values in use are readable as the calculated
parameters effective.*, an explicit coefficient wins over its estimate, one log line per
coefficient, and the tactical diameter (tracked inside the FMU, maneuver.tactical_diameter)
is plausible. Measured figures are in docs/mmg.md section 5.
"""
from __future__ import annotations

import math

import pytest
from conftest import LogRecorder

KN = 1852.0 / 3600.0
STEP_S = 2.0


def turn(sim, values: dict, rudder_deg: float = 35.0, t_max: float = 4000.0) -> dict:
    """Approach 60 s at 15.5 kn (self-propulsion rpm held), rudder to starboard with
    maneuver.start, until 200 deg of heading change; the FMU's own indicators."""
    start = {"vessel.preset": 1, "hull.estimate": True, "vessel.u_start": 15.5 * KN,
             "propulsion[1].alpha_set": 1.0, "propulsion[2].alpha_set": 1.0, **values}
    sim.initialize(values=start)
    sim.advance_to(60.0, STEP_S)
    psi0 = sim.get("ship.psi")
    sim.set("maneuver.start", True)
    sim.set("rudder.angle_set", math.radians(rudder_deg))
    while sim.get("ship.psi") - psi0 < math.radians(200.0):
        assert sim.time < t_max, "the ship never turned 200 deg"
        sim.advance_to(sim.time + 20.0, STEP_S)
    return {k: sim.get(f"maneuver.{k}") for k in ("advance", "tactical_diameter")}


def test_kvlcc2_from_its_particulars_turns_like_its_captive_model_hull(new_sim):
    captive = turn(new_sim("captive"), {"hull.estimate": False})
    est_sim = new_sim("estimate")
    est = turn(est_sim, {})
    L = 320.0
    # the regression's own value is in use, readable after initialization: Yoshimura & Masumoto's
    # Y'_vvv as the third transcription reads it (docs/mmg.md section 5b)
    assert est_sim.get("effective.mmg.Y_vvv") == pytest.approx(-(0.185 * 320.0 / 58.0 + 0.48), rel=1e-3)
    assert est_sim.get("mmg.Y_vvv") == pytest.approx(-1.607)  # the parameter itself unchanged
    # IMO MSC.137(76) tactical diameter <= 5 L; and within 25 % of the captive-model hull's
    # (measured: docs/mmg.md section 5)
    assert est["tactical_diameter"] / L <= 5.0
    assert est["tactical_diameter"] == pytest.approx(captive["tactical_diameter"], rel=0.25), (est, captive)
    assert est["advance"] == pytest.approx(captive["advance"], rel=0.25), (est, captive)


def test_a_user_value_wins_and_every_coefficient_is_logged(new_sim):
    log = LogRecorder()
    sim = new_sim("logged", callbacks=log.callbacks, logging_on=True)
    sim.initialize(values={"vessel.preset": 1, "hull.estimate": True, "mmg.Y_vvv": -1.0})
    assert sim.get("effective.mmg.Y_vvv") == -1.0
    assert sim.get("effective.mmg.Y_vrr") != sim.get("mmg.Y_vrr")  # estimated
    lines = [r[3] for r in log.records if r[3].startswith("hull.estimate: ") and "readable as effective." in r[3]]
    assert len(lines) == 38, lines
    yvvv = [m for m in lines if m.startswith("hull.estimate: mmg.Y_vvv =")]
    assert len(yvvv) == 1 and "kept" in yvvv[0], yvvv
    # KVLCC2 is inside the ranges: the only warning is the summary
    warnings = [r[3] for r in log.records if r[1] == 1]  # fmi2Warning
    assert not any("outside" in w for w in warnings), warnings


def test_only_the_particulars_set_gives_a_consistent_ship(new_sim):
    # KVLCC2 in a lighter loading condition: draft 16 m instead of 20.8 m, C_B 0.78 (inside
    # every range); only the particulars set, the ship's own rudder, screw and drive kept.
    # (hull.estimate estimates the hull only: on another ship the rudder, the screw and the
    # drive must be the user's too. Measured: a 200 m hull with KVLCC2's rudder, screw and
    # drive turns with a tactical diameter of 0.90 L, its R'_0 coming from KVLCC2's force base.)
    L, B, T, cb = 320.0, 58.0, 16.0, 0.78
    sim = new_sim("light")
    r = turn(sim, {"ship.draft": T, "ship.displacement": 1025.0 * cb * L * B * T})
    # Lee et al.'s N'_vrr (the default family 3 takes it)
    assert sim.get("effective.mmg.N_vrr") == pytest.approx((-0.0005 + 0.00594 * cb * T / B) * L / T, rel=1e-3)
    assert sim.get("effective.mmg.m_y") != sim.get("mmg.m_y")
    # plausible: IMO's tactical diameter <= 5 L, advance <= 4.5 L; and not a spin
    assert 2.0 <= r["tactical_diameter"] / L <= 5.0, r
    assert 2.0 <= r["advance"] / L <= 4.5, r
