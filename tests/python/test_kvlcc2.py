"""KVLCC2 (vessel.preset = 1, MMG standard method) through fmpy and scripts/run-trial's code
(scripts/electricship/run_trial.py: the one way to run a trial): 35 deg turning both sides by the rudder and
the 10/10, 20/20 zig-zag executed inside the FMU (maneuver.kind = 1, the rudder commanded by the
model, its reversals located by the integrator), the indicators the FMU's own located ones, against

* an independent integration of the published MMG model (tests/python/mmg_reference.py:
  Yasukawa & Yoshimura 2015, KVLCC2 coefficients, propeller speed held), which shares no code
  with the FMU. Tolerances: 2 % on the turning lengths, 0.5 deg on the overshoots. Why not
  closer: the FMU's screw is driven by the electrical plant, a V/f drive whose slip at part
  load lets it turn 0.2-0.4 % faster than the held self-propulsion rpm, its rudder servo
  follows the set-point with a 0.5 s lag inside the 2.32 deg/s rate limit, and its turning
  diameter is the least-squares circle of the last 40 % of the run (the reference: 2U/|r| over
  540-720 deg); the reference switches its zig-zag at its 0.25 s steps;
* the published results (scripts/electricship/kvlcc2_published.py, docs/mmg.md section 6.1): Yasukawa &
  Yoshimura 2015's MMG simulation (its Tables 4-5, as quoted in two independent transcriptions)
  and the free-running tests of the SIMMAN 2008 workshop, 35 deg turning and 10/10, 20/20 zig-zag
  by MARIN and 10/10 by HSVA, measured from their data files (scripts/electricship/simman_indicators.py);
* the IMO manoeuvring standards (Resolution MSC.137(76), 2002): advance <= 4.5 L, tactical
  diameter <= 5 L, 10/10 first overshoot <= 20 deg and second <= 40 deg (L/V = 40 s >= 30 s),
  20/20 first overshoot <= 25 deg.
"""
from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest

from conftest import package_env
from electricship import kvlcc2_published as pub  # noqa: E402
import mmg_reference as ref  # noqa: E402
from electricship import run_trial  # noqa: E402

SIDES = ("starboard", "port")


def trial(fmu_path, maneuver: str, angle: float, side: str):
    """scripts/run-trial --vessel kvlcc2 --maneuver M --angle A --side S, as the tests run it."""
    return run_trial.indicators(["--vessel", "kvlcc2", "--maneuver", maneuver, "--angle", f"{angle:g}",
                                 "--side", side, "--fmu", str(fmu_path)])


@pytest.fixture(scope="module")
def turning(fmu_path):
    return {side: trial(fmu_path, "turning", 35.0, side) for side in SIDES}


@pytest.fixture(scope="module")
def zigzag(fmu_path):
    return {(a, side): trial(fmu_path, "zigzag", a, side)[0] for a in (10.0, 20.0) for side in SIDES}


@pytest.mark.parametrize("side", SIDES)
def test_turning_35_matches_the_published_mmg_model(turning, side):
    want = ref.turning(35.0, side)
    got = turning[side][0]
    for key in ("advance_L", "transfer_L", "tactical_diameter_L", "turning_diameter_L"):
        assert got[key] == pytest.approx(want[key], rel=0.02), (key, got[key], want[key])


@pytest.mark.parametrize("angle", (10.0, 20.0))
@pytest.mark.parametrize("side", SIDES)
def test_zigzag_matches_the_published_mmg_model(zigzag, angle, side):
    want = ref.zigzag(angle, side)
    got = zigzag[(angle, side)]
    for key in ("overshoot1_deg", "overshoot2_deg"):
        assert got[key] == pytest.approx(want[key], abs=0.5), (key, got[key], want[key])


@pytest.mark.parametrize("side", SIDES)
def test_turning_35_against_the_published_simulation_and_free_running_tests(turning, side):
    """scripts/electricship/kvlcc2_published.py: Yasukawa & Yoshimura 2015's MMG simulation (quoted) and MARIN's
    free-running tests (SIMMAN 2008 data files); 10 % (its docstring says why). Measured: starboard
    -7.0 / -7.4 % (MMG), -0.7 / -6.6 % (MARIN); port -5.2 / -5.0 %, +2.0 / +1.2 %."""
    got = turning[side][0]
    for name, fmu, mmg, free, tol in pub.turning_rows(side, got["advance_L"], got["tactical_diameter_L"]):
        assert fmu == pytest.approx(mmg, rel=tol), (name, fmu, mmg)
        assert fmu == pytest.approx(free, rel=tol), (name, fmu, free)


@pytest.mark.parametrize("angle", (10, 20))
@pytest.mark.parametrize("side", SIDES)
def test_zigzag_against_the_published_simulation_and_free_running_tests(zigzag, angle, side):
    """Overshoots within 2.5 deg of the published MMG simulation, and no farther from the
    free-running tests (MARIN; HSVA's 10/10) than that simulation is (+ 2.5 deg). Measured: within
    1.83 deg of the simulation (10/10 starboard, second overshoot: 13.97 vs 15.8); from HSVA's 10/10
    second overshoots 6.53 deg (starboard, 13.97 vs 20.5; allowed 7.2) and 8.82 deg (port; 10.1)."""
    got = zigzag[(float(angle), side)]
    for name, fmu, mmg, free, tol_mmg, tol_free in pub.zigzag_rows(angle, side, got["overshoot1_deg"], got["overshoot2_deg"]):
        assert abs(fmu - mmg) <= tol_mmg, (name, fmu, mmg)
        assert abs(fmu - free) <= tol_free, (name, fmu, free)
    for name, fmu, hsva, tol in pub.hsva_rows(angle, side, got["overshoot1_deg"], got["overshoot2_deg"]):
        assert abs(fmu - hsva) <= tol, (name, fmu, hsva)


def test_the_zigzag_steers_by_the_rudder_inside_the_fmu(fmu_path):
    """maneuver.kind = 1 on KVLCC2 commands the rudder (not the pods): the rudder set-point in
    force alternates between +-10 deg, the pods' stays 0, and the switches are counted."""
    _, tr, res = trial(fmu_path, "zigzag", 10.0, "starboard")
    after = res["time"] > tr.t_start + 1.0
    assert bool(res["maneuver.zigzag_by_rudder"][-1])
    assert set(np.round(np.degrees(res["maneuver.rudder_cmd"][after]), 9)) == {10.0, -10.0}
    assert np.all(res["maneuver.azimuth_cmd"] == 0.0)
    assert int(res["maneuver.zigzag_switches"][-1]) >= 3
    assert np.max(np.abs(np.degrees(res["rudder.angle"]))) <= 10.0 + 1e-6


def test_the_rudder_zigzag_does_not_depend_on_the_communication_step(fmu_path, zigzag):
    """The reversals and extremes are located inside the integrator: 0.05 s and 1 s steps give
    the same overshoots (measured: 5e-8 deg apart; issue 8 asks <= 1e-3 deg)."""
    for dt in ("0.05", "1"):
        got = run_trial.indicators(["--vessel", "kvlcc2", "--maneuver", "zigzag", "--angle", "10",
                                    "--interval", dt, "--fmu", str(fmu_path)])[0]
        for key in ("overshoot1_deg", "overshoot2_deg"):
            assert got[key] == pytest.approx(zigzag[(10.0, "starboard")][key], abs=1e-3), (dt, key)


def test_imo_manoeuvring_standards_are_met(turning, zigzag):
    from electricship import standard_trials as st

    lim = st.imo_limits(320.0, 15.5 * 1852 / 3600)
    assert st.in_scope(320.0) and lim["L_over_V_s"] >= 30.0  # the >= 30 s rows of MSC.137(76)
    for side in SIDES:
        assert turning[side][0]["advance_L"] <= lim["advance_L"]
        assert turning[side][0]["tactical_diameter_L"] <= lim["tactical_diameter_L"]
        assert zigzag[(10.0, side)]["overshoot1_deg"] <= lim["overshoot1_10_deg"] == 20.0
        assert zigzag[(10.0, side)]["overshoot2_deg"] <= lim["overshoot2_10_deg"] == 40.0
        assert zigzag[(20.0, side)]["overshoot1_deg"] <= lim["overshoot1_20_deg"] == 25.0


def test_the_drive_holds_the_self_propulsion_rpm_through_the_turn(turning):
    # the free-running tests hold the rpm at the self-propulsion point of the 15.5 kn approach;
    # the V/f drive's slip lets it move with the load: within 0.5 % while the speed drops to
    # ~38 % of the approach
    n_sp = 60.0 * ref.self_propulsion_rps()
    for side in SIDES:
        _, tr, res = turning[side]
        rpm = res["propulsion[1].omega_pu"] * float(res["propulsionMotor.omega_rated"][-1]) * 30.0 / math.pi
        i0 = int(np.searchsorted(res["time"], tr.t_start))
        assert rpm[i0] == pytest.approx(n_sp, rel=0.002), rpm[i0]
        assert rpm[i0:].min() >= 0.995 * n_sp and rpm[i0:].max() <= 1.005 * n_sp
        assert res["ship.speed"][-1] / res["ship.speed"][i0] < 0.6


def test_run_trial_prints_the_kvlcc2_indicators_as_json(fmu_path, tmp_path):
    """--json keeps the IMO verdicts (in scope for the 320 m tanker) and the published-results
    comparison, and names the CSV it wrote."""
    out = subprocess.run([sys.executable, "-m", "electricship.run_trial", "--vessel", "kvlcc2", "--maneuver", "zigzag", "--angle", "10",
                          "--json", "--no-plots", "--out", str(tmp_path), "--fmu", str(fmu_path)],
                         capture_output=True, text=True, check=True, cwd=str(tmp_path), env=package_env()).stdout
    r = json.loads(out)
    assert list(r) == list(run_trial.JSON_KEYS) + ["imo", "published", "files"]
    assert math.isfinite(r["overshoot2_deg"]) and r["advance_L"] is None
    assert r["imo"]["in_scope"] is True
    assert [(c["criterion"], c["value"]) for c in r["imo"]["criteria"]] == [
        ("10/10 first overshoot", r["overshoot1_deg"]), ("10/10 second overshoot", r["overshoot2_deg"])]
    assert all(c["verdict"] in ("meets", "exceeds") for c in r["imo"]["criteria"])
    assert r["published"][0].startswith("published KVLCC2 results")
    assert any(ln.startswith("overshoot2_deg") and "MMG" in ln for ln in r["published"]), r["published"]
    assert r["files"] == ["trial_kvlcc2_zigzag_10_starboard.csv"]
    assert (tmp_path / "trial_kvlcc2_zigzag_10_starboard.csv").is_file()
    bad = subprocess.run([sys.executable, "-m", "electricship.run_trial", "--vessel", "kvlcc2", "--maneuver", "crash-stop",
                          "--json", "--fmu", str(fmu_path)], capture_output=True, text=True, env=package_env())
    assert bad.returncode != 0 and "turning and zigzag only" in bad.stderr


def test_user_values_win_over_the_preset_and_survive_a_serialized_state(new_sim):
    """rudder.rate_max set before vessel.preset keeps its value; the saved FMU state restores
    preset and user value in a fresh instance and continues bit-identically."""
    values = {"rudder.rate_max": 0.05, "vessel.preset": 1, "vessel.u_start": 7.9738,
              "propulsion[1].alpha_set": 1.0, "propulsion[2].alpha_set": 1.0}
    sim = new_sim(name="a")
    sim.initialize(values=values)
    assert (sim.get("ship.L"), sim.get("rudder.rate_max"), sim.get("hull.model")) == (320.0, 0.05, 1)
    sim.set("rudder.angle_set", 0.3)
    sim.advance_to(20.0, 1.0)
    blob = sim.slave.serializeFMUstate(sim.slave.getFMUstate())
    sim.advance_to(40.0, 1.0)
    after = sim.everything()

    other = new_sim(name="b")
    other.initialize()
    other.slave.setFMUstate(other.slave.deSerializeFMUstate(blob))
    other.time = 20.0
    assert (other.get("ship.L"), other.get("rudder.rate_max"), other.get("vessel.preset")) == (320.0, 0.05, 1)
    other.advance_to(40.0, 1.0)
    assert other.everything() == after


def test_hull_estimate_logs_the_particulars_outside_the_regressions_range(new_sim):
    from conftest import WARNING, LogRecorder

    rec = LogRecorder()
    sim = new_sim(callbacks=rec.callbacks, logging_on=True)
    sim.initialize(values={"hull.estimate": True})
    warnings = [r[3] for r in rec.with_status(WARNING)]
    # the example vessel: B/T = 5.66 and L/B = 3.97 lie outside Clarke et al.'s validated 2.78 ... 2.99 and 5.51 ... 7.15
    assert any("B/T" in w for w in warnings) and any("L/B" in w for w in warnings), warnings
    assert any("C66" in w for w in warnings), warnings


def test_the_hull_comparison_of_docs_mmg_md(fmu_path):
    """docs/mmg.md section 7: the paper's maneuver at K_TR = 0.15 with either hull (regression
    pins of the documented D_C, 2 %): the MMG hull turns 1.9 times tighter (re-pinned after the suction model
    changed to the momentum jet speed: 1.764 -> 2.125)."""
    from electricship import compare_hulls as ch

    runs = ch.run_all(str(fmu_path), [0.15])
    rows = {name: ind for name, _, ind, *_ in runs}
    assert rows["paper"].turning_diameter == pytest.approx(4.000, rel=0.02)
    assert rows["mmg"].turning_diameter == pytest.approx(2.125, rel=0.02)
    # issue 20, item 1: an indicator not reached is printed as such with the heading turned, never nan
    text = ch.table(runs)
    assert not any("nan" in ln for ln in text), text
    paper = next(ln for ln in text if ln.startswith("paper "))
    assert math.isnan(rows["paper"].tactical_diameter)  # 180 deg not reached by T = 40 at K_TR = 0.15
    assert paper.split()[3:5] == ["not", "reached"], paper
    note = next(ln for ln in text if ln.startswith("  paper hull, K_TR = 0.15: "))
    turned = float(note.split("heading turned only ")[1].split()[0])
    assert 90.0 < turned < 180.0 and "tactical diameter" in note and "by T = 40" in note, note
