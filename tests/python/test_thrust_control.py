"""Thrust control (plant.thrust_control, docs/model.md §12a) through the built FMU (fmpy):
step responses of the pods' speed controllers and the tunnel thruster's pitch controller
against the bounds the design predicts, thrust_available under the PMS, the clamp and the
refusal of bad set-points, and the default (frequency set-points) untouched.

The example vessel (vessel.preset 0). The pods' step is taken with the pods athwartships and
opposed (azimuth +90 deg and -90 deg): their forces cancel, the ship stays at rest, so the
step is the drive's own (no advance builds up).
"""

from __future__ import annotations

import math

import pytest

from conftest import ERROR, OK, WARNING, LogRecorder, status_of

H = 0.05  # communication step (s)


def thrust_mode(new_sim, values=None, callbacks=None, logging_on=False):
    sim = new_sim(callbacks=callbacks, logging_on=logging_on)
    sim.initialize(values={"plant.thrust_control": True, **(values or {})})
    return sim


def record(sim, duration, names):
    """Steps of H for `duration` s; rows (t since the start of the record, values...)."""
    t0 = sim.time
    rows = []
    k = 0
    while sim.time < t0 + duration - 1e-9:
        k += 1
        t_next = t0 + k * H
        sim.slave.doStep(sim.time, t_next - sim.time)
        sim.time = t_next
        rows.append((sim.time - t0,) + tuple(sim.get(n) for n in names))
    return rows


def step_figures(t, y, y0, target):
    """Rise time 10-90 %, overshoot (of the step), 2 % settling time, final value."""
    dy = target - y0
    t10 = next(a for a, b in zip(t, y) if (b - y0) / dy >= 0.1)
    t90 = next(a for a, b in zip(t, y) if (b - y0) / dy >= 0.9)
    over = max((b - target) / dy for b in y)
    outside = [a for a, b in zip(t, y) if abs(b - target) > 0.02 * abs(dy)]
    return t90 - t10, over, (max(outside) if outside else 0.0), y[-1]


def do_step_status(sim):
    """One step of H; the FMI status it returned (fmpy raises only above fmi2Warning)."""
    status = sim.slave.fmi2DoStep(sim.slave.component, sim.time, H, 1)
    sim.time += H
    return status


def pods_athwart(sim):
    sim.set("propulsion[1].azimuth_set", math.pi / 2)
    sim.set("propulsion[2].azimuth_set", -math.pi / 2)
    record(sim, 40.0, [])
    assert abs(sim.get("propulsion[1].azimuth") - math.pi / 2) < 1e-3


def predicted_pod_step(sim, frac):
    """The design's step from rest to `frac` of the rated thrust: the speed reference
    w = sqrt(T / (a_T K_P F_b)), the converter's frequency rises at alpha_rate to within
    alpha_rate tau_alpha of it, then approaches it with tau_alpha; the shaft follows the
    frequency (slip compensated) and the bollard thrust is a_T w^2. Returns t10, t90 and the
    2 % settling time of the thrust."""
    a_t, k_p, f_b = sim.get("propeller.a_T"), sim.get("propeller.K_P"), sim.get("ship.F_b")
    r, tau = sim.get("converter.alpha_rate"), sim.get("converter.tau_alpha")
    w_ref = math.sqrt(frac * sim.get("propulsion.thrust_rated") / (a_t * k_p * f_b))
    t1 = (w_ref - r * tau) / r  # end of the ramp

    def t_of(w):  # time at which the speed reaches w
        if w <= r * t1:
            return w / r
        return t1 + tau * math.log(r * tau / (w_ref - w))

    # thrust ∝ w²: 10 % and 90 % at w = sqrt(0.1) w_ref, sqrt(0.9) w_ref; within 2 % once
    # w > sqrt(0.98) w_ref
    return t_of(math.sqrt(0.1) * w_ref), t_of(math.sqrt(0.9) * w_ref), t_of(math.sqrt(0.98) * w_ref)


def test_pod_thrust_step_from_rest(new_sim):
    sim = thrust_mode(new_sim)
    rated = sim.get("propulsion.thrust_rated")
    # the rated thrust is the bollard thrust at the power limit: a_T (P_lim/a_Q)^(2/3) K_P F_b
    a_t, a_q = sim.get("propeller.a_T"), sim.get("propeller.a_Q")
    expect = a_t * (sim.get("converter.P_lim") / a_q) ** (2 / 3) * sim.get("propeller.K_P") * sim.get("ship.F_b")
    assert rated == pytest.approx(expect, rel=1e-9)
    pods_athwart(sim)
    target = 0.5 * rated
    sim.set("propulsion[1].thrust_set", target)
    sim.set("propulsion[2].thrust_set", target)
    rows = record(sim, 15.0, ["propulsion[1].thrust", "propulsion[2].thrust", "ship.u", "ship.v"])
    t = [r[0] for r in rows]
    t10, t90, t_s = predicted_pod_step(sim, 0.5)
    for col in (1, 2):
        rise, over, settle, final = step_figures(t, [r[col] for r in rows], 0.0, target)
        print(f"pod {col}: rise {rise:.2f} s (predicted {t90 - t10:.2f}), overshoot {100 * over:.2f} %, "
              f"settling {settle:.2f} s (predicted {t_s:.2f}), final {final:.0f} N of {target:.0f} N")
        assert rise == pytest.approx(t90 - t10, rel=0.10)
        assert over <= 0.01, "the ramp and the first-order approach do not overshoot"
        assert settle <= t_s + 0.5
        assert final == pytest.approx(target, rel=0.01), "slip compensated: no steady error"
    assert max(abs(r[3]) + abs(r[4]) for r in rows) < 1e-3, "the opposed pods keep the ship at rest"


def test_pod_clamp_ahead_and_astern(new_sim):
    rec = LogRecorder()
    sim = thrust_mode(new_sim, callbacks=rec.callbacks, logging_on=True)
    rated, astern = sim.get("propulsion.thrust_rated"), sim.get("propulsion.thrust_rated_astern")
    pods_athwart(sim)
    for j in (1, 2):
        sim.set(f"propulsion[{j}].thrust_set", 3.0 * rated)
    assert do_step_status(sim) == WARNING, "the step that applies a clamp warns"
    warned = [r[3] for r in rec.with_status(WARNING)]
    assert all(any(f"propulsion[{j}].thrust_set" in m and f"clamped to {rated:.1f} N" in m for m in warned) for j in (1, 2)), warned
    n = len(warned)
    assert do_step_status(sim) == OK, "warned once per value"
    assert len(rec.with_status(WARNING)) == n
    record(sim, 15.0, [])
    p_lim = sim.get("converter.P_lim") * sim.get("propulsionMotor.P_rated")
    for j in (1, 2):
        assert sim.get(f"propulsion[{j}].thrust") == pytest.approx(rated, rel=0.01)
        assert sim.get(f"propulsion[{j}].P_shaft") <= 1.01 * p_lim, "the motors run at their power limit"
    for j in (1, 2):
        sim.set(f"propulsion[{j}].thrust_set", -3.0 * astern)
    assert do_step_status(sim) == WARNING
    assert any(f"clamped to {-astern:.1f} N" in r[3] for r in rec.with_status(WARNING))
    record(sim, 25.0, [])
    for j in (1, 2):
        assert sim.get(f"propulsion[{j}].thrust") == pytest.approx(-astern, rel=0.01)
        assert sim.get(f"propulsion[{j}].P_shaft") <= 1.01 * p_lim


@pytest.mark.parametrize("name", ["propulsion[1].thrust_set", "propulsion[2].thrust_set",
                                  "bowThruster.thrust_set", "sternThruster.thrust_set"])
def test_nan_set_point_is_refused(new_sim, name):
    rec = LogRecorder()
    sim = thrust_mode(new_sim, callbacks=rec.callbacks, logging_on=True)
    assert status_of(sim.slave.setReal, [sim.vr(name)], [float("nan")]) == ERROR
    assert any(name in r[3] and "not a finite number" in r[3] for r in rec.with_status(ERROR)), rec.records
    assert sim.get(name) == 0.0, "the refused value is not written"


def bow_pitch_prediction(sim, t, frac):
    """The design's thrust of a running bow thruster after a step of its set-point from 0 to
    `frac` of its rated thrust: the pitch servo (rate thruster.pitch_rate, time constant
    pitch_tau) moves the pitch to the set-point of the thrust-vs-pitch characteristic (P11)
    with its blend at the bollard advance (P9), (P10), (P14); thrust ∝ k_p(P/D) at constant
    speed. Returns the thrust as a fraction of the set-point at the times `t`."""
    zeta, blend, pd_max = sim.get("bowThruster.zeta_k"), sim.get("bowThruster.pd_blend"), sim.get("bowThruster.pd_max")
    rate, tau = sim.get("bowThruster.pitch_rate"), sim.get("bowThruster.pitch_tau")

    def fit(x, lam):
        return 0.0314 * x * x + 0.3417 * x - 0.0706 + 0.05 * lam

    def kp(x):
        lam = -0.3015 * x * math.sqrt(zeta)
        if x >= blend:
            return fit(x, lam)
        f, df = fit(blend, lam), 0.0628 * blend + 0.3417
        c2, c1 = (df * blend - f) / blend ** 2, (2 * f - df * blend) / blend
        return x * (c1 + c2 * x)

    target = frac * kp(pd_max)
    lo, hi = 0.0, pd_max
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if kp(mid) < target else (lo, mid)
    x_ref = lo
    t1 = max(x_ref - rate * tau, 0.0) / rate

    def pitch(s):
        return rate * s if s <= t1 else x_ref - rate * tau * math.exp(-(s - t1) / tau)

    return [kp(pitch(s)) / target for s in t]


def test_bow_thruster_step(new_sim):
    sim = thrust_mode(new_sim)
    rated = sim.get("bowThruster.thrust_rated")
    # running idle: started by gamma_set, no thrust asked, pitch 0
    sim.set("bowThruster.gamma_set", 1.0)
    rows = record(sim, 20.0, ["bowThruster.thrust_available", "bowThruster.omega_pu"])
    assert rows[0][1] == 0.0, "nothing available before the motor is up"
    assert rows[-1][1] == pytest.approx(rated, rel=1e-9), "the rated thrust once up to speed"
    assert abs(sim.get("bowThruster.thrust")) < 1.0
    target = 0.5 * rated
    sim.set("bowThruster.thrust_set", target)
    rows = record(sim, 12.0, ["bowThruster.thrust", "bowThruster.side_force"])
    t, y = [r[0] for r in rows], [r[1] for r in rows]
    pred = bow_pitch_prediction(sim, t, 0.5)
    p_rise, p_over, p_settle, _ = step_figures(t, pred, 0.0, 1.0)
    rise, over, settle, final = step_figures(t, y, 0.0, target)
    print(f"bow thruster: rise {rise:.2f} s (predicted {p_rise:.2f}), overshoot {100 * over:.2f} %, "
          f"settling {settle:.2f} s (predicted {p_settle:.2f}), final {final:.0f} N of {target:.0f} N")
    assert rise == pytest.approx(p_rise, rel=0.10)
    assert over <= 0.02, "the servo does not overshoot; the 2 % is the sway's inflow (P11's lambda term)"
    assert settle <= p_settle + 0.5
    assert final == pytest.approx(target, rel=0.02)
    # a side-force step the other way, beyond the rating: clamped to -rated
    sim.set("bowThruster.thrust_set", -5.0 * rated)
    record(sim, 20.0, [])
    assert sim.get("bowThruster.thrust") == pytest.approx(-rated, rel=0.02)
    assert sim.get("bowThruster.pitch") >= -sim.get("bowThruster.pd_max")


def test_thrust_set_point_starts_the_thruster_and_a_blocked_start_shows(new_sim):
    sim = thrust_mode(new_sim)
    rated = sim.get("bowThruster.thrust_rated")
    sim.set("bowThruster.thrust_set", 0.3 * rated)
    rows = record(sim, 25.0, ["bowThruster.omega_pu", "bowThruster.thrust_available", "bowThruster.thrust"])
    assert rows[-1][1] > 0.95 and rows[-1][2] == pytest.approx(rated, rel=1e-9)
    assert rows[-1][3] == pytest.approx(0.3 * rated, rel=0.03)
    # the PMS lets the sets carry 10 % of 2 x 1950 kW = 390 kW: 300 kW hotel leave 90 kW, less
    # than the 165 kW a 150 kW thruster's start needs: blocked, nothing available
    sim = thrust_mode(new_sim, values={"pms.P_limit": 0.1})
    sim.set("bowThruster.thrust_set", 0.3 * rated)
    rows = record(sim, 20.0, ["bowThruster.omega_pu", "bowThruster.thrust_available"])
    assert sim.get("bowThruster.start_blocked") and sim.get("pms.thruster_blocked")
    assert max(r[1] for r in rows) < 1e-3 and max(r[2] for r in rows) == 0.0


def test_thrust_available_follows_the_pms(new_sim):
    sim = thrust_mode(new_sim)
    rated = sim.get("propulsion.thrust_rated")
    pods_athwart(sim)
    for j in (1, 2):
        sim.set(f"propulsion[{j}].thrust_set", 0.5 * rated)
    record(sim, 15.0, [])
    assert sim.get("propulsion[1].thrust_available") == pytest.approx(rated, rel=1e-6), "two sets: the motor limits"
    sim.set("genset[2].trip_cmd", True)
    record(sim, 5.0, [])
    assert sim.get("pms.n_online") == 1
    # the pod's power limit is its shaft power plus half the spare power (times eta); the
    # bollard thrust at a power limit p is rated * (p / P_lim)^(2/3)
    p_r, eta = sim.get("propulsionMotor.P_rated"), sim.get("converter.eta")
    budget = sim.get("propulsion[1].P_shaft") + eta * sim.get("pms.spare_power") / 2
    expect = rated * (min(budget / p_r, sim.get("converter.P_lim")) / sim.get("converter.P_lim")) ** (2 / 3)
    got = sim.get("propulsion[1].thrust_available")
    print(f"one set tripped: thrust_available {got:.0f} N (rated {rated:.0f} N), spare {sim.get('pms.spare_power'):.0f} W")
    assert got < 0.8 * rated
    assert got == pytest.approx(expect, rel=1e-3)


def test_thrust_available_at_the_pms_limit(new_sim):
    # the sets may carry 40 % of 2 x 1950 kW = 1560 kW: both pods asking 80 % of their rated
    # thrust (about 1.15 MW each) are held by the PMS's power limit
    sim = thrust_mode(new_sim, values={"pms.P_limit": 0.4})
    rated = sim.get("propulsion.thrust_rated")
    pods_athwart(sim)
    for j in (1, 2):
        sim.set(f"propulsion[{j}].thrust_set", 0.8 * rated)
    record(sim, 20.0, [])
    assert sim.get("pms.limiting")
    load, cap = sim.get("grid.P"), sim.get("pms.available_power")
    assert 1.0 - sim.get("pms.band") / sim.get("pms.P_limit") <= load / cap <= 1.01, "held at the PMS's limit"
    thrust, avail = sim.get("propulsion[1].thrust"), sim.get("propulsion[1].thrust_available")
    print(f"PMS limit: thrust {thrust:.0f} N, available {avail:.0f} N, asked {0.8 * rated:.0f} N")
    assert avail < 0.8 * rated
    # held between (P_limit - band) and P_limit of the capacity: thrust ∝ P^(2/3)
    assert 0.95 * avail <= thrust <= 1.005 * avail


def test_frequency_mode_ignores_thrust_set_points(new_sim):
    """plant.thrust_control = false (default): the thrust inputs change nothing."""
    runs = []
    for thrust in (0.0, 1e5):
        sim = new_sim()
        sim.initialize()
        sim.set("propulsion[1].alpha_set", 0.5)
        sim.set("bowThruster.gamma_set", 1.0)
        sim.set("bowThruster.pitch_set", 0.5)
        sim.set("propulsion[1].thrust_set", thrust)
        sim.set("bowThruster.thrust_set", -thrust)
        record(sim, 12.0, [])
        runs.append(sim.outputs())
        assert sim.get("propulsion[1].thrust_available") == 0.0
    assert runs[0] == runs[1]


def test_refused_with_the_hull_models_own_screw(new_sim):
    """KVLCC2 (vessel.preset 1) is driven through the MMG hull's own screw (mmg.D_P > 0): the
    pods' thrust controllers have nothing to drive, so the parameter set is refused."""
    rec = LogRecorder()
    sim = new_sim(callbacks=rec.callbacks, logging_on=True)
    sim.slave.setupExperiment(startTime=0.0)
    sim.slave.enterInitializationMode()
    sim.set("vessel.preset", 1)
    assert sim.get("mmg.D_P") > 0.0
    sim.set("plant.thrust_control", True)
    assert status_of(sim.slave.exitInitializationMode) == ERROR
    assert any("plant.thrust_control" in r[3] and "mmg.D_P" in r[3] for r in rec.with_status(ERROR)), rec.records


def test_stern_thruster_when_fitted(new_sim):
    """A stern thruster (plant.K_TR_stern = 0.05, 162 kW) is run the same way; with none fitted
    (the default) its rating is 0 and a set-point is clamped to 0."""
    sim = thrust_mode(new_sim)
    assert sim.get("sternThruster.thrust_rated") == 0.0
    sim = thrust_mode(new_sim, values={"plant.K_TR_stern": 0.05})
    rated = sim.get("sternThruster.thrust_rated")
    # thrust ∝ power at constant tip speed (docs/model.md §11.6): 162 kW / 150 kW of the bow's
    assert rated == pytest.approx(sim.get("bowThruster.thrust_rated") * 0.05 / sim.get("plant.K_TR"), rel=1e-9)
    sim.set("sternThruster.thrust_set", -0.4 * rated)
    record(sim, 30.0, [])
    assert sim.get("sternThruster.thrust") == pytest.approx(-0.4 * rated, rel=0.02)
    assert sim.get("sternThruster.thrust_available") == pytest.approx(rated, rel=1e-9)
    assert sim.get("sternThruster.pitch") < 0.0
