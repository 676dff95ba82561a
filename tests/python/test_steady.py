"""Steady-state initialisation through fmpy (init.steady, docs/model.md section 16c): a run that
starts under way starts in its operating point. KVLCC2 (vessel.preset = 1, 15.5 kn, both drives at
alpha 1) holds its bus within +-0.05 Hz and +-0.005 U_r for its first 60 s with the inputs held
(the old start fell to 45.99 Hz and 0.936 U_r); init.steady = false gives the old start back; an
operating point beyond the plant is refused at fmi2ExitInitializationMode with the reason."""
from __future__ import annotations


import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import ALPHA, ERROR, OK, LogRecorder, status_of

from electricship import standard_trials as st  # noqa: E402
from electricship import sweep_runs  # noqa: E402

KVLCC2 = {"vessel.preset": 1, ALPHA[0]: 1.0, ALPHA[1]: 1.0, "plant.n_online": 2}
OUT = ["bus.f", "bus.U_pu", "ship.u", "ship.v", "ship.r", "genset[1].rack_pu", "genset[1].omega_pu",
       "genset[1].E_fd_pu", "propulsion[1].omega_pu", "propulsion[1].alpha_pu"]


def run(fmu_path, starts, stop=60.0, interval=0.1):
    return simulate_fmu(str(fmu_path), stop_time=stop, step_size=interval, output_interval=interval,
                        start_values=starts, output=OUT, validate=False)


@pytest.fixture(scope="module")
def steady(fmu_path):
    return run(fmu_path, KVLCC2)


def test_kvlcc2_stays_within_its_bands_for_60_s(steady):
    r = steady
    assert r["time"][-1] == pytest.approx(60.0)
    assert np.max(np.abs(r["bus.f"] - 50.0)) <= 0.05
    assert np.max(np.abs(r["bus.U_pu"] - 1.0)) <= 0.005
    # the ship keeps its speed and course: it started in equilibrium, not in a settling run
    assert r["ship.u"][-1] == pytest.approx(r["ship.u"][0], rel=1e-6)
    assert max(abs(r["ship.v"])) < 1e-6 and max(abs(r["ship.r"])) < 1e-8


def test_every_state_starts_with_zero_derivative(steady):
    # the outputs that are states (set 1's speed, rack and field, the motor's speed, the
    # converter's frequency, the surge speed) change by less than TOL * t over the first 1 s
    r = steady
    first = r["time"] <= 1.0 + 1e-9
    for name in ("genset[1].omega_pu", "genset[1].rack_pu", "genset[1].E_fd_pu", "propulsion[1].omega_pu",
                 "propulsion[1].alpha_pu"):
        x = r[name][first]
        assert np.max(np.abs(x - x[0])) <= 1e-8, name
    # and its surge speed (m/s) to 1e-9 per unit of v0 per second
    u = r["ship.u"][first]
    assert np.max(np.abs(u - u[0])) <= 1e-9 * 7.974 * 1.0 + 1e-12


def test_init_steady_false_gives_the_old_start(fmu_path):
    r = run(fmu_path, dict(KVLCC2, **{"init.steady": False}), stop=20.0)
    # the drives' load on the sets set for the hotel load only: the issue's 45.99 Hz dip
    assert np.min(r["bus.f"]) == pytest.approx(45.99, abs=0.01)
    assert np.min(r["bus.U_pu"]) == pytest.approx(0.936, abs=0.001)
    assert r["genset[1].rack_pu"][0] == pytest.approx(0.010, abs=0.001)


def test_the_newton_is_logged(new_sim):
    log = LogRecorder()
    sim = new_sim(callbacks=log.callbacks, logging_on=True)
    sim.initialize(values=KVLCC2)
    lines = [m for (_, _, _, m) in log.records if "init.steady" in m]
    assert len(lines) == 1 and "Newton iteration" in lines[0], log.records
    assert sim.get("genset[1].rack_pu") > 0.5  # the propulsion's load, not the hotel's 0.010


def test_an_operating_point_beyond_the_plant_is_refused(new_sim):
    log = LogRecorder()
    sim = new_sim(callbacks=log.callbacks, logging_on=True)
    sim.slave.setupExperiment(startTime=0.0)
    sim.slave.enterInitializationMode()
    for name, value in dict(KVLCC2, **{"plant.P_hotel": 70e6}).items():
        sim.set(name, value)
    assert status_of(sim.slave.exitInitializationMode) == ERROR
    errors = [m for (_, s, _, m) in log.records if s == ERROR]
    assert any("beyond the plant" in m and "init.steady" in m for m in errors), log.records
    # without the steady start the same values are accepted (the old start)
    sim2 = new_sim("es2")
    sim2.initialize(values=dict(KVLCC2, **{"plant.P_hotel": 70e6, "init.steady": False}))
    assert status_of(sim2.slave.doStep, 0.0, 0.1) in (OK, 1, 2)


def test_the_example_vessels_trial_starts_at_its_approach_speed(fmu_path, md):
    # the turning circle's approach (to maneuver.start at 60 s): no run-up, the bus steady
    length, v0 = (float(next(v.start for v in md.modelVariables if v.name == n)) for n in ("ship.L", "ship.v0"))
    trial = st.build("turning", length=length, v0=v0)
    assert trial.starts["vessel.u_start"] == v0 and trial.t_start == 60.0
    r = simulate_fmu(str(fmu_path), stop_time=trial.t_start, step_size=0.1, output_interval=0.1,
                     start_values=trial.starts, input=trial.table, output=OUT, validate=False)
    assert np.max(np.abs(r["bus.f"] - 50.0)) <= 0.05 and np.max(np.abs(r["bus.U_pu"] - 1.0)) <= 0.005
    # alpha = 1 holds the example vessel at its service speed v0 = 13 kn
    assert r["ship.u"][0] == pytest.approx(v0, rel=1e-6) and r["ship.u"][-1] == pytest.approx(v0, rel=1e-6)


def test_the_sweeps_frequency_map_is_the_thruster_starts(fmu_path):
    # alpha = 0.5: the run-up from rest set f_min = 49.204 Hz for every K_TR <= 0.20; started
    # under way the dip is the thruster start's and deepens with its size
    f = [sweep_runs.run_point(str(fmu_path), {"plant.K_TR": k, "alpha": 0.5})["f_min_Hz"] for k in (0.05, 0.15)]
    assert f[0] > 49.7 and 49.3 < f[1] < 49.5, f
    # a point from rest (vessel.u_start = 0) keeps the run-up's figure
    rest = sweep_runs.run_point(str(fmu_path), {"plant.K_TR": 0.05, "alpha": 0.5, "vessel.u_start": 0.0})
    assert rest["f_min_Hz"] == pytest.approx(49.204, abs=1e-3)
