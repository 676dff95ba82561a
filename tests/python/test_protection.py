"""Protection, power management and quality of supply (docs/model.md §15) through the built FMU with fmpy:
the scenarios of scripts/electricship/scenarios.py (class load tests on one set, the paper's maneuver on two sets
and on one, a set trip in the turn with and without the power management, a blocked thruster start
released by the standby set), the trip-time independence of the communication step, the event log,
and the FMU state across a trip."""
from __future__ import annotations


import numpy as np
import pytest

from electricship import scenarios as S  # noqa: E402
from electricship import trials  # noqa: E402

import fmpy  # noqa: E402  (a missing fmpy is an error, never a silent skip)

P_R = S.P_SET  # a set's rated power, protection.P_rated (W)


@pytest.fixture(scope="module")
def fmu(fmu_path):
    return str(fmu_path)


@pytest.fixture(scope="module")
def runs(fmu):
    """Every scenario once (the runs are shared by the tests)."""
    return {name: (make(), S.run(make(), fmu)) for name, make in S.SCENARIOS.items()}


def at(res, t):
    return res[int(np.searchsorted(res["time"], t - 1e-9))]


def first_and_last_outside(res, name, centre, band, after):
    t = res["time"]
    out = (np.abs(res[name] - centre) > band) & (t >= after)
    idx = np.nonzero(out)[0]
    return (float(t[idx[0]]), float(t[idx[-1]])) if len(idx) else (None, None)


# ------------------------------------------------------------------ a. class load tests on one set

def test_class_voltage_dip_on_one_set(runs, md):
    """50 % of rated kVA at pf 0.4 onto the unloaded set: dip <= 15 %, back within ±3 % in 1.5 s."""
    sc, r = runs["a1"]
    assert np.all(r["pms.n_online"] == 1) and not np.any(r["protection.tripped"])
    last = r[-1]
    dip = 1.0 - float(last["quality.U_min_pu"])
    # the instantaneous dip behind X'_d alone, E'_q = 1 at no load: 1/|1 + j X'_d Y|, from the
    # scenario's load and the FMU's own X'_d and kVA rating (per unit on S_G)
    start = {v.name: v.start for v in md.modelVariables}
    s_gen, x_dp = float(start["genset.S_rated"]), float(start["genset.X_dp"])
    y = complex(sc.starts["plant.P_hotel"], -sc.starts["plant.Q_hotel"]) / s_gen
    u0 = 1.0 / abs(1 + 1j * x_dp * y)
    # E'_q can only sag further before the exciter acts: the dip is at least the instantaneous one
    assert 1.0 - u0 <= dip <= 0.15, dip
    # the FMU's extreme is at least the host's sampled one (it is located between the FMU's own
    # samples, docs/model.md §16b), deeper only by the valley's curvature between the 0.01 s
    # output samples (≈ ½|U''|Δ², measured 7.4e-6), never by an invented peak at the step
    dip_sampled = 1.0 - float(np.min(r["bus.U_pu"]))
    assert dip_sampled - 1e-9 <= dip <= dip_sampled + 1e-4, (dip, dip_sampled)
    # recovery from the step (t = 1 s) to the last sample outside ±3 %
    _, last_out = first_and_last_outside(r, "bus.U_pu", 1.0, 0.03, 1.0)
    assert last_out is not None and last_out - 1.0 <= 1.5, last_out
    # the FMU's recovery time (time outside the band) agrees with the samples to the output interval
    assert abs(float(last["quality.U_recovery_time"]) - (last_out - 1.0)) < 0.02
    assert float(last["quality.U_recovery_time"]) <= 1.5 and bool(last["quality.within_limits"])


def test_class_frequency_dip_on_one_set(runs):
    """50 % of the set's rated power at pf 1 onto the unloaded set: dip <= 10 %, back within ±1 % in 5 s."""
    sc, r = runs["a2"]
    last = r[-1]
    f_dev = float(last["quality.f_dev_max"])
    assert 0.03 < f_dev <= 0.10, f_dev
    assert abs(float(last["quality.f_min"]) - 50.0 * (1 - f_dev)) < 1e-9
    # bound from the first instants: the shaft cannot slow faster than with the rack at its
    # no-load position, d omega/dt >= -M_G / T_j with M_G = 0.5 (975 kW / 1950 kW at rated speed)
    # and T_j = 2 H S_G / P_D = 2 * 1.8 * 2250 / 1950 s
    t_j = 2 * 1.8 * 2250 / 1950
    assert float(at(r, 1.1)["bus.f"]) >= 50.0 * (1 - 0.1 * 0.5 / t_j) - 1e-6
    first_out, last_out = first_and_last_outside(r, "bus.f", 50.0, 0.5, 1.0)
    assert last_out - 1.0 <= 5.0, last_out
    assert abs(float(last["quality.f_recovery_time"]) - (last_out - first_out)) < 0.02
    assert bool(last["quality.within_limits"]) and not bool(last["protection.tripped"])
    # isochronous governor: back at rated
    assert abs(float(last["bus.f"]) - 50.0) < 0.05


# ------------------------------------------------------------------ b. the paper's maneuver

def test_paper_maneuver_is_carried_on_two_sets_and_on_one(runs, md):
    reports = {}
    for name in ("b2", "b1"):
        sc, r = runs[name]
        v = S.verdict(r, md, sc.starts)
        assert v["carried"], (name, v["why"])
        assert not np.any(r["protection.tripped"]) and not np.any(r["pms.blackout"])
        assert not np.any(r["bowThruster.start_blocked"])
        reports[name] = (r[-1], v)
        assert np.max(r["bowThruster.gamma"]) > 0.99  # the thruster really ran
    two, one = reports["b2"][0], reports["b1"][0]
    # one set carries the whole load: twice the current of each of two sets
    assert abs(float(one["quality.I_max_pu"]) / float(two["quality.I_max_pu"]) - 2.0) < 0.05
    assert float(one["quality.f_min"]) < float(two["quality.f_min"])
    # the closest limit is named with its margin (a relay or a class limit, not crossed)
    for _, v in reports.values():
        name, margin, text, _ = v["closest"]
        assert 0.0 <= margin < 1.0 and name in {r[0] for r in S.margins(two, S.settings(md, {}))}
    # D_C at K_TR = 0.15 with the protection and the PMS on: 4.0 L ± 5 %
    sc, r = runs["b2"]
    ind = trials.indicators(r["time"], r["ship.x"], r["ship.y"], r["ship.psi"], S.L, S.V0).in_lengths(S.L)
    assert abs(ind.turning_diameter - 4.0) <= 0.05 * 4.0, ind.turning_diameter


# ------------------------------------------------------------------ c. a set trips in the turn

def test_set_trip_in_the_turn_with_pms_the_bus_survives_and_the_ship_keeps_turning(runs, md):
    sc, r = runs["c-pms"]
    before = at(r, S.T_TRIP_C - 0.02)
    assert 0.75 < (before["genset[1].P"] + before["genset[2].P"]) / (2 * P_R) < 0.85  # about 80 % load
    last = r[-1]
    assert not np.any(r["pms.blackout"])
    assert (int(last["protection.n_trips"]), int(last["protection.trip_code"])) == (1, 210)
    assert float(last["protection.first_trip_time"]) == S.T_TRIP_C
    assert bool(last["genset[1].online"]) and not bool(last["genset[2].online"]) and bool(last["genset[2].tripped"])
    after = r["time"] > S.T_TRIP_C
    # fast load reduction: the set's load is back below P_limit + band = 1.05 P_r between
    # pms.T_detect (0.1 s) and 0.2 s after the trip, and stays there
    over = after & (r["genset[1].P"] > 1.05 * P_R)
    t_red = float(r["time"][np.nonzero(over)[0][-1]]) - S.T_TRIP_C + sc.interval
    assert 0.1 - 1e-9 <= t_red <= 0.2, t_red
    assert np.all(r["genset[1].P"][r["time"] > S.T_TRIP_C + 0.2] <= 1.05 * P_R)
    # at the limit at the end; how closely the limit is held: test_pms_holds_the_power_limit_to_its_tracking_excess
    assert bool(last["pms.limiting"])
    # the thruster keeps its power, the ship keeps turning
    assert float(last["bowThruster.P_in"]) > 0.9 * float(before["bowThruster.P_in"])
    assert np.all(r["ship.r"][after] > 0.5 * float(before["ship.r"]))
    assert float(last["ship.psi"]) - float(before["ship.psi"]) > 1.0  # > 57 deg more after the trip
    assert float(last["quality.f_min"]) > 45.0 and bool(last["quality.within_limits"])
    assert S.verdict(r, md, sc.starts)["carried"]


def test_set_trip_in_the_turn_with_pms_reports_the_limits_exceeded_not_within(runs, md):
    """Issue 20, item 1/2: carried, but set 1 went over its I> and P> settings (its relays picked up
    without operating): the verdict says so with the FMU's figures, never "within the limits"."""
    sc, r = runs["c-pms"]
    last = r[-1]
    s = S.settings(md, sc.starts)
    assert float(last["quality.I_max_pu"]) > s["protection.I1_pu"]  # the FMU's own extreme
    assert float(last["quality.P_max_pu"]) > s["protection.P_over_pu"]
    lines = S.electrical_report(r, md, sc.starts, "c")
    verdict = [ln for ln in lines if "verdict:" in ln]
    assert len(verdict) == 1, lines
    v = verdict[0]
    assert "within the limits" not in v and "CARRIED, but limits exceeded:" in v, v
    assert f"I_max {float(last['quality.I_max_pu']):.3f} I_r vs {s['protection.I1_pu']:.2f}) picked up" in v, v
    assert f"P_max {float(last['quality.P_max_pu']):.3f} P_r vs {s['protection.P_over_pu']:.2f}) picked up" in v, v
    assert "relays picked up without tripping" in v


# the PMS's back-off in motor::alpha_rate_pms (docs/model.md §15, "Tracking accuracy of the power
# limit"): proportional in the excess x from 1 to PMS_FAST_FROM, faded out below |beta| = PMS_BETA_FADE
PMS_FAST_FROM = 1.5
PMS_BETA_FADE = 2e-3
TRACKING_RTOL = 1e-10  # the run's tolerance (atol = rtol / 100)


def test_pms_holds_the_power_limit_to_its_tracking_excess(fmu, md):
    """Scenario c with the PMS at tight tolerance: at the end of the run the remaining set carries
    its limit P_limit P_r plus the tracking excess of the PMS's proportional back-off, no more.

    Between x = 1 and PMS_FAST_FROM = 1.5 the drive's converter frequency backs off at
    dalpha/dt = -(x - 1)/(PMS_FAST_FROM - 1) * r * fade (r = converter.alpha_rate, fade =
    clamp(|beta| / PMS_BETA_FADE, 0, 1); the ramp toward alpha_set is held), so a load that is
    rising at a fixed converter frequency (at the end the ship slows in the turn, 4e-4 m/s^2,
    so the propellers' advance falls, and the bow thruster takes 120 W/s more) is shed only
    while the load stands above the limit by

        P / (n_on P_r) - P_limit = band * (x - 1) = band (PMS_FAST_FROM - 1) |dalpha/dt| / (r fade),

    |dalpha/dt| the rate at which the drives must back off to follow the rising load, measured
    here from propulsion[1].alpha_pu over the last 0.1 s (the default settings: 0.05 * 0.5 *
    |dalpha/dt| / (0.1 /s) = 0.25 s * |dalpha/dt|: 2.238e-6 for the 8.95e-6 /s at the end).
    Integration error: a relative error rtol of alpha and of the rotor speed omega (what the
    error test allows per step) moves the motors' input power by (alpha + (1 - s_r) omega)/beta
    * rtol of itself, i.e. e_P = P_prop/P_r * (alpha + (1 - s_r) omega)/beta * rtol (171 rtol
    here, beta = 0.0047: 1.7e-8 at the run's rtol 1e-10, 0.8 % of the excess), and the
    difference quotient of alpha by 2 rtol alpha / |delta alpha| (1.5e-4 of it).
    Measured (rtol 1e-9 and 1e-10, atol rtol/100, either step law): P/P_r - 1 = 2.2345e-6 +- 2e-9,
    0.998-0.999 of the derived excess. The test fails when the back-off is weaker than designed
    (checked with the back-off of alpha_rate_pms scaled by 0.98: 2.2804e-6 against the bound
    2.2555e-6; by 0.9: 2.4847e-6). At the default rtol 1e-6 the same estimate gives e_P = 1.7e-4,
    76 times the excess (measured there: +-2e-5 about it with PI, -3.4e-5 off it with the I
    law): at that tolerance the figure is integration error, hence the tight run."""
    sc = S.trip_in_turn(True)
    sc.starts = {**sc.starts, "solver.rtol": TRACKING_RTOL, "solver.atol": TRACKING_RTOL / 100}
    r = S.run(sc, fmu, extra_outputs=["propulsion[1].alpha_pu", "propulsion[1].omega_pu", "pms.limiting"])
    start = {v.name: float(v.start) for v in md.modelVariables if v.name in (
        "converter.alpha_rate", "pms.band", "pms.P_limit", "propulsionMotor.s_r")}
    rate, band, s_r = start["converter.alpha_rate"], start["pms.band"], start["propulsionMotor.s_r"]
    last, t = r[-1], r["time"]
    assert bool(last["pms.limiting"]) and int(last["pms.n_online"]) == 1
    excess = float(last["genset[1].P"]) / P_R - start["pms.P_limit"]
    alpha, omega = float(last["propulsion[1].alpha_pu"]), float(last["propulsion[1].omega_pu"])
    beta = alpha - (1 - s_r) * omega  # the motor's slip frequency (per unit), docs/model.md §7.1
    fade = min(abs(beta) / PMS_BETA_FADE, 1.0)
    back = int(np.searchsorted(t, t[-1] - 0.1 - 1e-9))
    d_alpha = float(r["propulsion[1].alpha_pu"][back]) - alpha
    assert d_alpha > 0 and alpha < S.ALPHA_C and beta > 0  # backing off a motoring drive, ramp held
    alpha_rate = (d_alpha + 2 * TRACKING_RTOL * alpha) / (t[-1] - t[back])
    derived = band * (PMS_FAST_FROM - 1) * alpha_rate / (rate * fade)
    p_prop = (float(last["propulsion[1].P_in"]) + float(last["propulsion[2].P_in"])) / P_R
    e_p = p_prop * (alpha + (1 - s_r) * omega) / beta * TRACKING_RTOL
    print(f"P/P_r - 1 = {excess:.5e}, derived excess {derived:.5e} (dalpha/dt = {-d_alpha / (t[-1] - t[back]):.4e} /s, beta {beta:.5f},"
          f" fade {fade:.3f}), integration allowance {e_p:.2e}")
    assert 0 < excess < (PMS_FAST_FROM - 1) * band  # in the proportional back-off: 1 < x < 1.5
    assert excess <= derived + e_p, (excess, derived, e_p)


def test_set_trip_in_the_turn_without_pms_the_remaining_set_trips_and_the_bus_blacks_out(runs, md):
    sc, r = runs["c-nopms"]
    last = r[-1]
    assert int(last["protection.trip_code"]) == 210 and float(last["protection.first_trip_time"]) == S.T_TRIP_C
    # set 1's own under-frequency relay: picks up below 45 Hz, operates 2 s later
    assert int(last["protection.last_trip_code"]) == 105
    t_uf = float(last["protection.last_trip_time"])
    below = r["time"][(r["bus.f"] < 45.0) & (r["time"] > S.T_TRIP_C)]
    assert abs(t_uf - (float(below[0]) + 2.0)) < sc.interval + 1e-9, (t_uf, below[0])
    assert bool(last["pms.blackout"]) and bool(last["genset[1].tripped"]) and bool(last["genset[2].tripped"])
    dead = r["time"] > t_uf + 1e-9
    assert np.all(r["bus.U_pu"][dead] == 0.0) and np.all(r["bowThruster.gamma"][dead] == 0.0)
    assert np.all(r["bowThruster.P_in"][dead] == 0.0) and np.all(r["propulsion[1].P_in"][dead] == 0.0)
    # the hull coasts: slower and slower
    v = r["ship.speed"][dead]
    assert np.all(np.diff(v) < 0) and v[-1] < 0.8 * float(at(r, S.T_TRIP_C)["ship.speed"])
    v_ = S.verdict(r, md, sc.starts)
    assert not v_["carried"] and any("blackout" in w for w in v_["why"])


def test_trip_time_does_not_depend_on_the_communication_step(fmu):
    """The remaining set's under-frequency trip is located inside the integrator's step: the same
    time with 0.01 s and 0.5 s communication steps. Both runs at solver.rtol = 1e-8, so that the
    integration error does not mask the location: at the default 1e-6 the two trajectories differ
    by their integration errors, which move the trip by 1.25e-6 s here (4.8e-7 s before the
    suction model's momentum jet speed changed the turn); at 1e-8 by 1.9e-7 s, inside the
    bisection bracket 1e-9 |t| = 2.4e-7 s (docs/model.md §16.5)."""
    sc = S.trip_in_turn(False)
    sc.stop = S.T_TRIP_C + 6.0
    sc.starts = {**sc.starts, "solver.rtol": 1e-8}
    times = {}
    for h in (0.01, 0.5):
        r = S.run(sc, fmu, interval=h)
        times[h] = float(r[-1]["protection.last_trip_time"])
        assert int(r[-1]["protection.last_trip_code"]) == 105
    assert abs(times[0.01] - times[0.5]) < 1e-6, times


# ------------------------------------------------------------------ d. blocked thruster start

def test_blocked_thruster_start_goes_ahead_once_the_standby_set_is_on_the_bus(runs):
    sc, r = runs["d"]
    t = r["time"]
    delay = 30.0  # pms.start_delay
    waiting = (t > S.T_START_D + 1e-9) & (t < S.T_START_D + delay - 1e-9)
    assert np.all(r["bowThruster.start_blocked"][waiting]) and np.all(r["pms.thruster_blocked"][waiting])
    assert np.all(r["bowThruster.gamma"][waiting] == 0.0)
    assert np.all(r["pms.standby_starting"][waiting]) and not np.any(r["genset[2].online"][t < S.T_START_D + delay - 1e-9])
    # the spare power was short: below the thruster's rating plus 10 %
    thr_rated = 0.15 * 2 * 1620e3
    assert np.all(r["pms.spare_power"][waiting] < 1.1 * thr_rated)
    on = t > S.T_START_D + delay + 1e-9
    assert np.all(r["genset[2].online"][on]) and np.all(r["pms.n_online"][on] == 2)
    assert not np.any(r["bowThruster.start_blocked"][on])
    # the soft starter ramps at 1/8 per second from the connection
    g = r["bowThruster.gamma"]
    k = int(np.searchsorted(t, S.T_START_D + delay + 4.0 - 1e-9))
    assert abs(float(g[k]) - 4.0 / 8.0) < 0.01, g[k]
    assert np.max(g) > 0.99 and not np.any(r["protection.tripped"])


def test_without_auto_start_the_start_stays_blocked(fmu):
    sc = S.blocked_start(auto_start=False)
    r = S.run(sc, fmu, interval=0.5)
    later = r["time"] > S.T_START_D
    assert np.all(r["bowThruster.start_blocked"][later]) and np.all(r["bowThruster.gamma"] == 0.0)
    assert not np.any(r["genset[2].online"]) and not np.any(r["pms.standby_starting"])


# ------------------------------------------------------------------ events in the log, FMU state

def drive(sim, sc, h, t_end):
    """Steps an FMU2Slave instance through a scenario's input table (values of the last row at or
    before each communication point)."""
    names = [n for n in sc.table.dtype.names if n != "time"]
    t0 = sim.time
    k = 0
    while sim.time < t_end - 1e-9:
        rows = sc.table[sc.table["time"] <= sim.time + 1e-9]
        row = rows[-1]
        for n in names:
            sim.set(n, row[n].item())
        k += 1
        sim.slave.doStep(sim.time, min(t0 + k * h, t_end) - sim.time)
        sim.time = min(t0 + k * h, t_end)


def test_model_events_are_logged_with_status_ok(new_sim):
    from conftest import LogRecorder

    rec = LogRecorder()
    sim = new_sim(callbacks=rec.callbacks, logging_on=True)
    sc = S.blocked_start()
    sim.initialize(values=sc.starts)
    drive(sim, sc, 0.5, 95.0)  # fmpy raises on any status above fmi2Warning
    ev = [m for (_, status, cat, m) in rec.records if "model event" in m]
    assert all(st == 0 and cat == "logEvents" for (_, st, cat, m) in rec.records if "model event" in m)
    blocked = [m for m in ev if "bow thruster start blocked" in m]
    assert len(blocked) == 1 and "t = 60.000000 s" in blocked[0], ev
    assert any("starts standby generator set 2" in m and "t = 60.000000 s" in m for m in ev)
    assert any("generator set 2 connected" in m and "t = 90.000000 s" in m for m in ev)
    assert any("bow thruster start released" in m for m in ev)
    assert not rec.with_status(1) and not rec.with_status(3)


def test_trip_log_and_fmu_state_across_a_pending_trip(new_sim):
    """Saved while the under-frequency relay is timing (after set 2's trip, before set 1's), the
    FMU state continues to the same trip at the same time, also through serialization."""
    from conftest import LogRecorder

    rec = LogRecorder()
    sc = S.trip_in_turn(False)
    a = new_sim("a", callbacks=rec.callbacks, logging_on=True)
    a.initialize(values=sc.starts)
    drive(a, sc, 0.5, S.T_TRIP_C + 1.0)
    assert a.get("protection.n_trips") == 1 and not a.get("pms.blackout")
    state = a.slave.getFMUstate()
    blob = a.slave.serializeFMUstate(state)
    t_save = a.time
    drive(a, sc, 0.5, S.T_TRIP_C + 5.0)
    t_trip = a.get("protection.last_trip_time")
    assert a.get("protection.last_trip_code") == 105 and a.get("pms.blackout")
    trips = [m for (_, st, cat, m) in rec.records if "trip 105" in m]
    assert len(trips) == 1 and "under-frequency" in trips[0]
    # restore in place and in a second instance
    a.slave.setFMUstate(state)
    a.time = t_save
    drive(a, sc, 0.5, S.T_TRIP_C + 5.0)
    assert a.get("protection.last_trip_time") == t_trip
    b = new_sim("b")
    b.initialize(values=sc.starts)
    b.slave.setFMUstate(b.slave.deSerializeFMUstate(blob))
    b.time = t_save
    drive(b, sc, 0.5, S.T_TRIP_C + 5.0)
    assert b.get("protection.last_trip_time") == t_trip and b.get("pms.blackout")
    a.slave.freeFMUstate(state)


# ------------------------------------------------------------------ item 5: the main job's report

def test_main_job_prints_the_electrical_section(fmu, tmp_path, capsys):
    from electricship import maneuver

    assert maneuver.main(["--ktr", "0.15", "--no-plots", "--out", str(tmp_path), "--fmu", fmu]) == 0
    text = capsys.readouterr().out
    section = text[text.index("Electrical report"):]
    assert "electrical report: K_TR = 0.15" in section
    assert "since maneuver.start (t = 146.0 s), tracked in the FMU at every step: highest currents" in section
    assert "bus voltage" in section and "frequency" in section
    assert "trips: none" in section
    verdict = [ln for ln in section.splitlines() if "verdict:" in ln]
    assert len(verdict) == 1 and "CARRIED, within the limits; closest limit:" in verdict[0]
    # the CSV carries the electrical outputs
    header = (tmp_path / "maneuver_KTR_0.15.csv").read_text().splitlines()[0].split(",")
    assert "quality.U_min_pu" in header and "protection.trip_code" in header and "bowThruster.I_max_pu" in header
