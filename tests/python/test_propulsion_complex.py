"""The propulsion complex through fmpy: consistency of the whole model (docs/model.md §1, §16a) and the
paper's maneuver (Fig. 6).

Every run goes through the built FMU (target/fmu/ElectricShip.fmu) with fmpy's simulate_fmu, the
same way a user runs it. The maneuver and D_C are those of scripts/electricship/trials.py (docs/model.md §16a).
"""
from __future__ import annotations

import os

import numpy as np
import pytest

from electricship import maneuver  # noqa: E402
from electricship import trials  # noqa: E402

import fmpy  # noqa: E402  (a missing fmpy is an error, never a silent skip)
FMU = trials.FMU


@pytest.fixture(scope="module")
def md():
    assert os.path.exists(FMU), "build the FMU first: scripts/build-fmu"
    return fmpy.read_model_description(FMU)


def start(md, name):
    return maneuver.start_value(md, name)


def sim(table, stop, outputs, starts=None, interval=0.5):
    return trials.simulate(FMU, table, starts or {}, outputs, stop, interval)


def constant_table(**inputs):
    names = list(inputs)
    dtype = [("time", np.float64)] + [(n, np.float64) for n in names]
    return np.array([(0.0, *inputs.values()), (1e6, *inputs.values())], dtype=dtype)


# ------------------------------------------------------------------ item 3: consistency

def test_nominal_straight_run_settles_at_v0_with_rated_motors(md):
    """docs/model.md §1: both converters at alpha = 1 carry the ship to v0 with both motors at rated
    speed, torque and power, and the generator sets at rated speed."""
    v0 = start(md, "ship.v0")
    out = ["ship.u", "ship.v", "ship.r", "propulsion[1].omega_pu", "propulsion[1].M_pu", "propulsion[2].M_pu",
           "propulsion[1].P_shaft", "propulsion[2].P_shaft", "genset[1].omega_pu", "bus.U_pu", "bus.f"]
    table = constant_table(**{"propulsion[1].alpha_set": 1.0, "propulsion[2].alpha_set": 1.0})
    r = sim(table, 1500.0, out, interval=5.0)
    last = r[-1]
    assert abs(last["ship.u"] / v0 - 1.0) < 1e-3, last["ship.u"] / v0
    assert abs(last["ship.v"]) < 1e-9 and abs(last["ship.r"]) < 1e-12
    assert abs(last["propulsion[1].omega_pu"] - 1.0) < 1e-3
    assert abs(last["propulsion[1].M_pu"] - 1.0) < 2e-3 and abs(last["propulsion[2].M_pu"] - 1.0) < 2e-3
    p_rated = 1620e3
    assert abs(last["propulsion[1].P_shaft"] / p_rated - 1.0) < 3e-3
    assert abs(last["propulsion[2].P_shaft"] / p_rated - 1.0) < 3e-3
    assert abs(last["genset[1].omega_pu"] - 1.0) < 1e-4  # isochronous governor
    assert abs(last["bus.U_pu"] - 1.0) < 1e-4  # PI AVR
    assert abs(last["bus.f"] - 50.0) < 5e-3


def paper_run(md, k_tr, pd_sign=1.0, interval=0.5, stop_T=trials.T_END, extra_out=()):
    length, v0 = start(md, "ship.L"), start(md, "ship.v0")
    table = trials.paper_maneuver_table(length, v0, pd_sign * start(md, "bowThruster.pd_max"))
    out = ["ship.x", "ship.y", "ship.psi", "ship.u", "ship.v", "ship.r", *extra_out]
    return sim(table, stop_T * length / v0, out, {"plant.K_TR": k_tr}, interval), length, v0


def test_port_maneuver_is_the_mirror_of_the_starboard_one(md):
    s, length, _ = paper_run(md, 0.15, +1.0)
    p, _, _ = paper_run(md, 0.15, -1.0)
    assert np.max(np.abs(s["ship.psi"])) > 1.0  # the ship really turned
    scale = length
    assert np.max(np.abs(p["ship.x"] - s["ship.x"])) < 1e-6 * scale
    assert np.max(np.abs(p["ship.y"] + s["ship.y"])) < 1e-6 * scale
    assert np.max(np.abs(p["ship.psi"] + s["ship.psi"])) < 1e-8
    assert np.max(np.abs(p["ship.v"] + s["ship.v"])) < 1e-8
    assert np.max(np.abs(p["ship.r"] + s["ship.r"])) < 1e-10


def test_results_do_not_depend_on_the_communication_step(md):
    """0.01 s and 0.1 s communication steps agree to within the solver tolerance (the pitch
    interlock and the maneuver indicators are updated at accepted integrator steps)."""
    coarse, length, v0 = paper_run(md, 0.15, interval=0.1, stop_T=25.0)
    fine, _, _ = paper_run(md, 0.15, interval=0.01, stop_T=25.0)
    tf = fine["time"]
    for name, scale in [("ship.x", length), ("ship.y", length), ("ship.psi", 1.0), ("ship.u", v0)]:
        f_on_c = np.interp(coarse["time"], tf, fine[name])
        err = np.max(np.abs(f_on_c - coarse[name])) / scale
        assert err < 1e-4, (name, err)


def test_generator_power_equals_the_loads_drawn_at_every_output_point(md):
    """The network solution (the sets' power) against the loads' own accounts: the hotel load,
    the converters' input and the thruster motor's shaft power plus its copper losses."""
    out = ["genset[1].P", "genset[2].P", "hotel.P", "propulsion[1].P_in", "propulsion[2].P_in",
           "bowThruster.P_shaft", "bowThruster.P_loss", "grid.P"]
    r, _, _ = paper_run(md, 0.15, extra_out=out)
    gen = r["genset[1].P"] + r["genset[2].P"]
    loads = (r["hotel.P"] + r["propulsion[1].P_in"] + r["propulsion[2].P_in"]
             + r["bowThruster.P_shaft"] + r["bowThruster.P_loss"])
    assert np.min(gen) > 2e5  # the hotel load at least
    assert np.max(gen) > 5e5  # the thruster really ran
    assert np.max(np.abs(gen - loads) / gen) < 1e-9
    assert np.max(np.abs(r["grid.P"] - gen) / gen) < 1e-9


def t_circuit(md, prefix, alpha, u, omega):
    """An independent implementation of the asynchronous motor's steady T-circuit (docs/model.md §4)
    in complex arithmetic, from the FMU's own parameters: returns (torque per unit, input power
    per unit of the rated-point input power, shaft power per unit of rated power), each
    normalised at the rated point alpha = u = omega = 1 as the model defines its per-unit, and the
    stator plus rotor copper losses per unit of rated shaft power."""
    rs, xls, xm, rr, xlr, sr = (start(md, f"{prefix}.{n}") for n in ("R_s", "X_ls", "X_m", "R_r", "X_lr", "s_r"))

    def raw(a, v, w):
        s = (a - (1 - sr) * w) / a  # slip
        zr = rr / s + 1j * a * xlr
        zm = 1j * a * xm
        z = rs + 1j * a * xls + zm * zr / (zm + zr)
        i = v / z
        ir = i * zm / (zm + zr)
        torque = abs(ir) ** 2 * rr / s / a  # air-gap power / synchronous speed
        p_in = (v * np.conj(i)).real
        copper = abs(i) ** 2 * rs + abs(ir) ** 2 * rr
        return torque, p_in, copper

    m0, p0, _ = raw(1.0, 1.0, 1.0)
    m, p, cu = raw(alpha, u, omega)
    # shaft power m·ω on the rated shaft power m0·(1 − s_r): the copper losses on the same base
    return m / m0, p / p0, m / m0 * omega, cu / (m0 * (1 - sr))


def test_motor_powers_agree_with_an_independent_t_circuit(md):
    """The propulsion motors' torque, input power and shaft power along the paper's maneuver,
    recomputed from (alpha, gamma U_G, omega) by an independent T-circuit in Python, and the
    converter's input = motor input / eta: an energy balance not built from the FMU's own
    accounting."""
    out = ["propulsion[1].alpha_pu", "propulsion[1].gamma_pu", "propulsion[1].omega_pu", "bus.U_pu",
           "propulsion[1].M_pu", "propulsion[1].P_shaft", "propulsion[1].P_in", "propulsion[1].P_loss"]
    r, _, _ = paper_run(md, 0.15, extra_out=out)
    eta = start(md, "converter.eta")
    p_rated = start(md, "propulsionMotor.P_rated")
    rows = [row for row in r if row["propulsion[1].alpha_pu"] > 0.05]
    assert len(rows) > 100
    rated_eff = []
    for row in rows[:: max(1, len(rows) // 50)]:
        a, g, w, ub = (row[n] for n in out[:4])
        m, p_in_rel, p_sh, cu = t_circuit(md, "propulsionMotor", a, g * ub, w)
        assert abs(row["propulsion[1].M_pu"] - m) < 1e-9 * max(1.0, abs(m)), (row["time"], m)
        assert abs(row["propulsion[1].P_shaft"] - p_sh * p_rated) < 1e-6 * p_rated
        # the losses: the circuit's copper losses plus the converter's (1 − eta) of its input
        loss = cu * p_rated + (1 - eta) * row["propulsion[1].P_in"]
        assert abs(row["propulsion[1].P_loss"] - loss) < 1e-6 * p_rated, (row["time"], loss)
        # (converter input x eta) / shaft power = motor input / shaft power; divided by the
        # circuit's own input/shaft ratio at this point it leaves 1 / (rated efficiency):
        # one and the same number at every point if, and only if, the FMU's converter input
        # is the circuit's motor input / eta
        rated_eff.append(p_in_rel / p_sh * row["propulsion[1].P_shaft"] / (row["propulsion[1].P_in"] * eta))
    assert 0.95 < rated_eff[0] < 1.0  # a 1.6 MW motor's rated efficiency
    assert max(abs(e - rated_eff[0]) for e in rated_eff) < 1e-9, rated_eff


# ------------------------------------------------------------------ items 4-5: the paper's maneuver

@pytest.fixture(scope="module")
def sweep(md):
    res = {}
    for k in (0.05, 0.10, 0.15, 0.20, 0.25):
        r, length, v0 = paper_run(md, k)
        res[k] = trials.indicators(r["time"], r["ship.x"], r["ship.y"], r["ship.psi"], length, v0).in_lengths(length)
    return res


def test_calibrated_point_d_c_at_ktr_015(sweep):
    d = sweep[0.15].turning_diameter
    assert abs(d - 4.0) <= 0.05 * 4.0, d  # the acceptance band
    # hull.C66 was calibrated to this point (scripts/electricship/calibrate.py, to 1e-4 relative): a model
    # change that moves it must be followed by a new calibration
    assert abs(d - 4.0) <= 2e-3 * 4.0, f"D_C(0.15) = {d}: rerun scripts/electricship/calibrate.py"


def test_prediction_d_c_at_ktr_020(sweep):
    d = sweep[0.20].turning_diameter
    assert abs(d - 3.5) <= 0.10 * 3.5, d  # the paper's 3.5 L, the band
    # the prediction recorded in docs/parameters.md (3.32 L, -5.1 %). It moved from 3.377 L
    # because the physics changed (the suction's momentum jet speed and recovery, docs/model.md
    # §11.4, and the C66 recalibrated with it), not to follow a result
    assert abs(d - 3.320) <= 0.005, d


def test_indicators_decrease_as_ktr_grows(sweep):
    ks = sorted(sweep)

    def seq(attr):
        # a heading change not reached by T = 40 counts as larger than any reached one
        return [getattr(sweep[k], attr) if np.isfinite(getattr(sweep[k], attr)) else np.inf for k in ks]

    for attr in ("turning_diameter", "advance", "transfer"):
        s = seq(attr)
        assert all(np.isfinite(s[-3:])), (attr, s)  # reached at least for K_TR >= 0.15
        assert all(a > b for a, b in zip(s, s[1:])), (attr, s)


def test_fmu_indicators_match_the_scripted_ones(md):
    """The FMU's own maneuver.* outputs (accepted-step interpolation, time-weighted circle fit)
    agree with the post-processing of the recorded track."""
    out = ["maneuver.advance", "maneuver.transfer", "maneuver.turning_diameter"]
    r, length, v0 = paper_run(md, 0.20, interval=0.1, extra_out=out)
    ind = trials.indicators(r["time"], r["ship.x"], r["ship.y"], r["ship.psi"], length, v0)
    last = r[-1]
    assert abs(last["maneuver.advance"] - ind.advance) < 0.01 * length
    assert abs(last["maneuver.transfer"] - ind.transfer) < 0.01 * length
    assert abs(last["maneuver.turning_diameter"] - ind.turning_diameter) < 0.02 * ind.turning_diameter


def test_ready_made_table_is_the_paper_maneuver_of_the_example_vessel(md):
    """scripts/paper-maneuver.csv (for any master) is the table trials.py defines, for the
    FMU's own default vessel; and fmpy runs it to the same track as the generated table."""
    assert (trials.EXAMPLE_L, trials.EXAMPLE_V0, trials.EXAMPLE_PD_MAX) == (
        start(md, "ship.L"), start(md, "ship.v0"), start(md, "bowThruster.pd_max"))
    committed = trials.read_table(trials.PAPER_TABLE_CSV)
    fresh = trials.paper_maneuver_table(trials.EXAMPLE_L, trials.EXAMPLE_V0, trials.EXAMPLE_PD_MAX)
    assert committed.dtype.names == fresh.dtype.names
    for n in fresh.dtype.names:
        assert np.array_equal(committed[n], fresh[n]), n
    assert committed["time"][-1] == pytest.approx(40 * 65.1 / trials.EXAMPLE_V0, rel=1e-12)
