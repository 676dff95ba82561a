"""The standard trials (scripts/run-trial, scripts/electricship/standard_trials.py) through fmpy: every maneuver
runs to its end; port mirrors starboard; the FMU's indicators (located inside the integrator step)
match those measured from the sampled track within the sampling error; the zig-zag executed by the
FMU gives the same overshoots at communication steps of 0.05 s and 1 s; --json prints exactly the
agreed keys; the crash stop (four-quadrant propeller) brings the ship to rest and reverses the motors
without a trip and without reverse power on the bus, within the braking resistor's rating; an
undeclared vessel is refused with its reason."""
from __future__ import annotations

import json
import os
import math
import subprocess

import fmpy
import numpy as np
import pytest

from conftest import ROOT

from electricship import run_trial  # noqa: E402
from electricship import standard_trials as st  # noqa: E402

JSON_KEYS = ["advance_L", "transfer_L", "tactical_diameter_L", "turning_diameter_L", "overshoot1_deg",
             "overshoot2_deg", "head_reach_L", "lateral_deviation_L", "stop_time_s"]


def simulate(fmu_path, md, maneuver, interval=0.5, starts=None, **kw):
    """Runs one trial (`starts`: start values on top of the trial's); returns (trial, result, L, v0)."""
    length, v0, pd = (float(next(v.start for v in md.modelVariables if v.name == n))
                      for n in ("ship.L", "ship.v0", "bowThruster.pd_max"))
    trial = st.build(maneuver, length=length, v0=v0, pd_max=pd, **kw)
    outputs = run_trial.SHIP + run_trial.MAN + ["protection.tripped", "pms.blackout", "quality.P_min_pu",
                                                "propulsion[1].omega_pu", "propulsion[2].omega_pu",
                                                "propulsion[1].P_brake", "propulsion[2].P_brake", "maneuver.P_brake_max"]
    res = fmpy.simulate_fmu(str(fmu_path), stop_time=trial.stop, step_size=interval, output_interval=interval,
                            start_values={**trial.starts, **(starts or {})}, input=trial.table, output=outputs,
                            validate=False)
    return trial, res, length, v0


# short runs: the turning circle, zig-zag and crash stop start in the steady operating point of their
# telegraph (init.steady), so a 30 s approach is steady (before the steady start they ran up from rest
# and needed ~150 s to settle within 0.5 % of v0)
SHORT = {"turning": dict(approach_s=30.0, duration_s=200.0), "zigzag": dict(approach_s=30.0, duration_s=120.0),
         "thruster-turn": dict(duration_s=250.0), "sway": dict(duration_s=150.0), "paper": {},
         "crash-stop": dict(approach_s=30.0, duration_s=60.0)}


@pytest.fixture(scope="module")
def runs(fmu_path, md):
    out = {}
    for m, kw in SHORT.items():
        out[(m, "starboard")] = simulate(fmu_path, md, m, side="starboard", **kw)
    return out


@pytest.mark.parametrize("maneuver", list(SHORT))
def test_every_maneuver_runs_to_its_end_without_a_trip(runs, maneuver):
    trial, res, _, _ = runs[(maneuver, "starboard")]
    assert abs(res["time"][-1] - trial.stop) < 1e-6
    assert not res["protection.tripped"].any() and not res["pms.blackout"].any()
    assert np.all(np.isfinite(res["ship.x"]))


def test_turning_reaches_its_indicators_and_the_thruster_turn_turns(runs):
    last = runs[("turning", "starboard")][1][-1]
    assert last["maneuver.time_180"] > last["maneuver.time_90"] > 0
    assert last["maneuver.tactical_diameter"] > 0 and last["maneuver.turning_diameter"] > 0
    tt = runs[("thruster-turn", "starboard")][1]
    assert tt["maneuver.time_90"][-1] > 0  # the bow thruster alone turns the ship from rest through 90 deg
    sw = runs[("sway", "starboard")][1]
    assert sw["ship.y"][-1] > 0.5 * 65.1 > abs(sw["ship.x"][-1])  # moved to starboard more than ahead


# the mirror test's runs: tight enough that the two runs' integration errors are far below its bound
MIRROR_TOL = {"solver.rtol": 1e-8, "solver.atol": 1e-10}


@pytest.mark.parametrize("maneuver", ["turning", "zigzag", "thruster-turn", "sway"])
def test_port_mirrors_starboard(fmu_path, md, maneuver):
    """Port is starboard mirrored, far closer than a wrong sign convention would give (the whole
    turn). The two runs are mirror images to rounding only while they take the same steps: in the
    zig-zag, rounding-level differences (1e-14 rad in psi from t = 155 s) make the step
    sequences part, and from then on the runs differ by their own integration errors. At the
    default rtol 1e-6 these exceed this test's bound of 1e-6 L in the zig-zag (the runs against
    one at rtol 1e-10: up to 1.2e-4 m in y and 1.7e-6 rad in psi with PI step control, 2.1e-5 m
    and 1.5e-7 rad with the I law), so the runs here are at rtol 1e-8, atol 1e-10 (port against
    starboard in the zig-zag: 4.1e-7 m and 4e-9 rad with PI, 1.0e-6 m and 1e-8 rad with the I law)."""
    kw = {**SHORT[maneuver], "starts": MIRROR_TOL}
    _, a, length, _ = simulate(fmu_path, md, maneuver, side="starboard", **kw)
    _, b, _, _ = simulate(fmu_path, md, maneuver, side="port", **kw)
    assert np.allclose(a["ship.x"], b["ship.x"], rtol=0, atol=1e-6 * length)
    assert np.allclose(a["ship.y"], -b["ship.y"], rtol=0, atol=1e-6 * length)
    assert np.allclose(a["ship.psi"], -b["ship.psi"], rtol=0, atol=1e-6)
    for n in ("maneuver.advance", "maneuver.transfer", "maneuver.tactical_diameter", "maneuver.overshoot1",
              "maneuver.overshoot2", "maneuver.time_90", "maneuver.time_overshoot1"):
        assert abs(a[n][-1] - b[n][-1]) <= 1e-6 * max(1.0, abs(a[n][-1])), n


def test_turning_indicators_match_the_track(runs):
    trial, res, length, v0 = runs[("turning", "starboard")]
    tr = st.track_indicators(res, trial.t_start, length)
    last = res[-1]
    # sampling error: the distance sailed in one output interval (0.5 s), the interval itself in time
    dx, dt = float(np.max(res["ship.speed"])) * 0.5, 0.5
    for k in ("advance", "transfer", "tactical_diameter"):
        assert tr[k] is not None and abs(last[f"maneuver.{k}"] - tr[k]) <= dx, (k, last[f"maneuver.{k}"], tr[k])
    for k in ("time_90", "time_180"):
        assert abs(last[f"maneuver.{k}"] - tr[k]) <= dt, k
    assert last["maneuver.time_to_stop"] == -1.0 and last["maneuver.head_reach"] == 0.0


def test_zigzag_overshoots_match_the_track(runs):
    trial, res, _, _ = runs[("zigzag", "starboard")]
    z = st.zigzag_from_track(res, trial.t_start, math.radians(10.0), 1.0)
    last = res[-1]
    # sampling error of an extreme: the heading change over one output interval at the largest yaw rate
    tol = float(np.max(np.abs(res["ship.r"]))) * 0.5
    assert last["maneuver.zigzag_switches"] >= 2
    assert 0 < last["maneuver.overshoot1"] and abs(last["maneuver.overshoot1"] - z["overshoot1"]) <= tol
    assert 0 < last["maneuver.overshoot2"] and abs(last["maneuver.overshoot2"] - z["overshoot2"]) <= tol
    assert abs(last["maneuver.time_overshoot1"] - z["time_overshoot1"]) <= 0.5
    # the FMU commands the pods: the azimuth set-point in force is +/-10 deg after the start
    i = np.searchsorted(res["time"], trial.t_start + 1.0)
    assert set(np.round(np.degrees(res["maneuver.azimuth_cmd"][i:]), 9)) == {10.0, -10.0}


def test_zigzag_indicators_do_not_depend_on_the_communication_step(fmu_path, md):
    kw = dict(approach_s=150.0, duration_s=100.0)
    a = simulate(fmu_path, md, "zigzag", interval=0.05, **kw)[1][-1]
    b = simulate(fmu_path, md, "zigzag", interval=1.0, **kw)[1][-1]
    assert a["maneuver.overshoot1"] > 0 and a["maneuver.overshoot2"] > 0
    for n in ("maneuver.overshoot1", "maneuver.overshoot2"):
        assert abs(math.degrees(a[n] - b[n])) <= 1e-3, (n, math.degrees(a[n]), math.degrees(b[n]))
    assert abs(a["maneuver.time_overshoot1"] - b["maneuver.time_overshoot1"]) <= 1e-3
    assert a["maneuver.zigzag_switches"] == b["maneuver.zigzag_switches"]


def test_json_prints_the_agreed_keys_the_imo_verdicts_and_the_files_it_wrote(fmu_path, tmp_path, capsys):
    rc = run_trial.main(["--maneuver", "zigzag", "--json", "--approach", "150", "--duration", "100",
                         "--no-plots", "--out", str(tmp_path), "--fmu", str(fmu_path)])
    assert rc == 0
    d = json.loads(capsys.readouterr().out)
    assert list(d) == JSON_KEYS + ["imo", "files"]
    assert d["overshoot1_deg"] > 0 and d["advance_L"] is None and d["stop_time_s"] is None
    # the 10/10 criteria, informative for the 65.1 m vessel, with the verdict of each
    assert d["imo"]["in_scope"] is False
    crit = {c["criterion"]: c for c in d["imo"]["criteria"]}
    assert list(crit) == ["10/10 first overshoot", "10/10 second overshoot"]
    first = crit["10/10 first overshoot"]
    assert first["value"] == d["overshoot1_deg"]
    assert first["verdict"] == ("meets" if first["value"] <= first["limit"] else "exceeds")
    csv = tmp_path / "trial_example_zigzag_10_starboard.csv"
    assert d["files"] == [os.path.relpath(csv)] and csv.read_text().startswith("time,")
    rc = run_trial.main(["--maneuver", "crash-stop", "--json", "--approach", "150", "--duration", "60",
                         "--no-plots", "--out", str(tmp_path), "--fmu", str(fmu_path)])
    d = json.loads(capsys.readouterr().out)
    assert list(d)[:len(JSON_KEYS)] == JSON_KEYS and d["head_reach_L"] > 0 and d["stop_time_s"] > 0 and d["overshoot1_deg"] is None
    assert [c["criterion"] for c in d["imo"]["criteria"]] == ["head reach"]
    assert d["files"] == [os.path.relpath(tmp_path / "trial_example_crash-stop.csv")]


def test_every_run_writes_its_own_files_and_says_which(fmu_path, tmp_path, capsys):
    """The 10/10 and the 20/20 zig-zag (and a one-set run) no longer share out/trial_zigzag.*; a
    rerun of the same run says that it replaced its file."""
    short = ["--maneuver", "zigzag", "--approach", "30", "--duration", "40", "--out", str(tmp_path),
             "--fmu", str(fmu_path)]
    for extra in ([], ["--angle", "20", "--side", "port"], ["--n-online", "1", "--alpha", "0.5", "--ktr", "0.2"]):
        assert run_trial.main(short + extra + (["--no-plots"] if extra else [])) == 0
    text = capsys.readouterr().out
    names = ["trial_example_zigzag_10_starboard", "trial_example_zigzag_20_port",
             "trial_example_zigzag_10_starboard_ktr0.2_sets1_alpha0.5"]
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(
        [n + ".csv" for n in names] + [names[0] + "_track.png", names[0] + "_time.png"])
    for n in names:
        assert f"CSV -> {os.path.relpath(tmp_path / (n + '.csv'))}\n" in text, n
    png = tmp_path / (names[0] + "_track.png")
    assert f"PNG -> {os.path.relpath(png)}" in text and png.read_bytes()[:4] == b"\x89PNG"
    assert "replaced" not in text
    assert run_trial.main(short + ["--no-plots"]) == 0
    assert "(replaced the earlier file of this run)" in capsys.readouterr().out


def test_the_paper_maneuver_runs_at_the_main_jobs_k_tr(fmu_path, tmp_path, capsys):
    """--maneuver paper at K_TR = 0.15 as scripts/run-maneuver (the FMU's own default is 0.046), to
    T = 65: D_C the calibrated 4.0 L and the indicators of the main job, and its files named by it."""
    assert run_trial.main(["--maneuver", "paper", "--json", "--no-plots", "--out", str(tmp_path),
                           "--fmu", str(fmu_path)]) == 0
    d = json.loads(capsys.readouterr().out)
    assert abs(d["turning_diameter_L"] - 4.0) < 0.05, d
    # run on to T = 65 as the main job's continued run: its tactical diameter, advance and transfer
    from electricship import maneuver

    res, length, _ = maneuver.run(str(fmu_path), 0.15, stop_T=65.0)
    for key, n in (("tactical_diameter_L", "maneuver.tactical_diameter"), ("advance_L", "maneuver.advance"),
                   ("transfer_L", "maneuver.transfer")):
        assert abs(d[key] - float(res[n][-1]) / length) < 1e-6, (key, d[key])
    assert d["files"] == [os.path.relpath(tmp_path / "trial_example_paper_starboard_ktr0.15.csv")]
    _, trial, _ = run_trial.indicators(["--maneuver", "paper", "--ktr", "0.2", "--fmu", str(fmu_path)])
    assert trial.starts["plant.K_TR"] == 0.2


def test_crash_stop_reverses_the_motors_and_stops_the_ship_without_trip_or_reverse_power(runs, md):
    trial, res, length, _ = runs[("crash-stop", "starboard")]
    last = res[-1]
    p_rev = float(next(v.start for v in md.modelVariables if v.name == "protection.P_rev_pu"))
    assert last["maneuver.time_to_stop"] > 0 and last["ship.u"] < 0  # at rest, then going astern
    # reversed: turning astern at more than half speed (still current-limited 60 s after the order)
    assert last["propulsion[1].omega_pu"] < -0.5 and last["propulsion[2].omega_pu"] < -0.5
    assert not res["protection.tripped"].any() and not res["pms.blackout"].any()
    # the diode front ends return nothing: the sets never carry less than the hotel load
    assert last["quality.P_min_pu"] > 0 > -p_rev
    # braking power went to the resistors, within their rating (0.3 of rated motor power each)
    assert 0 < last["maneuver.P_brake_max"] >= float(np.max(res["propulsion[1].P_brake"] + res["propulsion[2].P_brake"]))
    # the stop located by the FMU against the sampled track: within one interval's travel and time
    tr = st.track_indicators(res, trial.t_start, length)
    dx = float(np.max(np.abs(res["ship.u"]))) * 0.5
    assert abs(last["maneuver.head_reach"] - tr["head_reach"]) <= dx
    assert abs(last["maneuver.time_to_stop"] - tr["time_to_stop"]) <= 0.5


def test_the_braking_resistor_limits_the_regenerated_power(fmu_path, md):
    # a small resistor: the drives hold and back off their deceleration instead of regenerating more
    rated = None
    for v in md.modelVariables:
        if v.name == "propulsionMotor.P_rated":
            rated = float(v.start)
    assert rated, "propulsionMotor.P_rated not declared"
    p_br = 0.02
    # (measured: 152 kW peak per resistor and a stop in 45 s with the default 0.3; held at 31 kW and
    # a stop in 66 s with 0.02)
    trial, res, _, _ = simulate(fmu_path, md, "crash-stop", interval=0.1, approach_s=150.0, duration_s=100.0)
    free = float(np.max(res["propulsion[1].P_brake"]))
    starts = dict(trial.starts, **{"converter.P_brake_pu": p_br})
    lim = fmpy.simulate_fmu(str(fmu_path), stop_time=trial.stop, step_size=0.1, output_interval=0.1, start_values=starts,
                            input=trial.table, output=["propulsion[1].P_brake", "maneuver.time_to_stop", "protection.tripped"],
                            validate=False)
    held = float(np.max(lim["propulsion[1].P_brake"]))
    assert free > 2 * p_br * rated  # the default resistor took more than the small one may
    # held within the limit's band (converter.I_band = 5 %) plus the converter's losses
    assert held <= p_br * rated * 1.05, (held, p_br * rated)
    assert lim["maneuver.time_to_stop"][-1] > 0 and not lim["protection.tripped"].any()


def test_an_undeclared_vessel_is_refused_with_its_reason(fmu_path, md):
    if not any(v.name == "vessel.preset" for v in md.modelVariables):
        with pytest.raises(SystemExit, match="vessel.preset"):
            run_trial.main(["--maneuver", "turning", "--vessel", "kvlcc2", "--fmu", str(fmu_path)])


def test_help_answers_at_once_and_lists_every_option():
    p = subprocess.run([str(ROOT / "scripts" / "run-trial"), "--help"], capture_output=True, text=True, timeout=30)
    assert p.returncode == 0
    for opt in ("--maneuver", "--vessel", "--alpha", "--angle", "--side", "--ktr", "--n-online", "--json",
                "crash-stop", "thruster-turn", "sway"):
        assert opt in p.stdout, opt
