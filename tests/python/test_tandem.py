"""KVLCC2's tandem drive with one motor off, through fmpy (docs/mmg.md section 3): with
propulsion[1].alpha_set = 1 and propulsion[2].alpha_set = 0 the two motors still turn the one
shaft at one speed; the idle drive's inverter is blocked (no torque, no current, no power) and its
converter frequency follows the rotor; the running motor carries the whole propeller, held at its
power limit (converter.P_lim = 1, band 5 %), so the ship runs slower than at its 15.5 kn (it
starts in that operating point, init.steady).
Before the fix the integrator gave up at t = 0.096 s (fmi2Discard after solver.max_steps)."""
from __future__ import annotations

import pytest
from fmpy import simulate_fmu

P = ("propulsion[1].", "propulsion[2].")
OUT = [p + v for p in P for v in ("omega_pu", "M_pu", "M_prop_pu", "I_pu", "alpha_pu", "gamma_pu", "P_in",
                                  "P_shaft", "I_max_pu")] + ["ship.u"]
STOP = 60.0


def run(fmu_path, alpha2: float):
    start = {"vessel.preset": 1, "propulsion[1].alpha_set": 1.0, "propulsion[2].alpha_set": alpha2}
    return simulate_fmu(str(fmu_path), stop_time=STOP, output_interval=5.0, start_values=start, output=OUT)


@pytest.fixture(scope="module")
def one_off(fmu_path):
    return run(fmu_path, 0.0)


@pytest.fixture(scope="module")
def both_on(fmu_path):
    return run(fmu_path, 1.0)


def test_one_motor_off_runs_to_the_end_on_one_shaft(one_off):
    r = one_off
    assert r["time"][-1] == pytest.approx(STOP)
    # one rigid shaft: the two speed outputs are the same numbers
    assert list(r[P[0] + "omega_pu"]) == list(r[P[1] + "omega_pu"])
    # the idle drive: blocked, dragged
    for v in ("M_pu", "I_pu", "gamma_pu", "P_in", "P_shaft"):
        assert max(abs(r[P[1] + v])) == 0.0, v
    assert r[P[1] + "I_max_pu"][-1] == 0.0


def test_the_running_motor_carries_the_propeller_within_its_limits(one_off, both_on):
    r, e = one_off, both_on
    last = -1
    # the motor's torque is both motors' shares of the propeller torque (quasi-steady shaft)
    m, m_share = r[P[0] + "M_pu"][last], r[P[0] + "M_prop_pu"][last]
    assert m == pytest.approx(2.0 * m_share, rel=0.01)
    # held at its power limit: the ramp holds in the band P_lim (1, 1 + 0.05) and backs off
    # above it, so the shaft power M omega (on the rated power) settles at the band's top
    p_pu = m * r[P[0] + "omega_pu"][last]
    assert p_pu == pytest.approx(1.05, rel=1e-3)
    # current within I_lim (1 + band) = 1.26 at every accepted step (the FMU's own extreme)
    assert r[P[0] + "I_max_pu"][last] <= 1.2 * 1.05
    # slower shaft and ship than with both drives on. Both runs start in their operating points
    # (init.steady, docs/model.md section 16c): the speed is constant from t = 0, and the speeds'
    # ratio is the cube root of the shaft powers' (P ~ n^3, T ~ n^2 ~ R ~ u^2 at one advance
    # ratio): 7.364 / 7.976 m/s = 0.923 (before the steady start the one-motor run began at the
    # both-motor speed and had slowed to 0.97 of it after 60 s)
    assert r[P[0] + "omega_pu"][last] < e[P[0] + "omega_pu"][last] - 0.03
    for run in (r, e):
        assert run["ship.u"][last] == pytest.approx(run["ship.u"][0], rel=1e-6)
    p_both = sum(e[q + "M_pu"][last] * e[q + "omega_pu"][last] for q in P)
    assert r["ship.u"][last] / e["ship.u"][last] == pytest.approx((p_pu / p_both) ** (1 / 3), rel=0.01)
    # and the running drive's input power is its shaft power plus the losses
    assert r[P[0] + "P_in"][last] > r[P[0] + "P_shaft"][last] > 0.0
