"""FMI 2.0 Model Exchange: the same ElectricShip.fmu (one binary, both interfaces in one
modelDescription.xml) under fmpy's own integrators, CVode and forward Euler, against the FMU's
Co-Simulation at tight tolerances (docs/fmi-reference.md, "Model Exchange").

The bounds, measured on the merged FMU (figures in docs/fmi-reference.md):
* the paper's maneuver (scripts/paper-maneuver.csv, K_TR = 0.15, T = 0 ... 40), ME CVode at
  rtol 1e-8 against CS at rtol 1e-10: the track within 1 mm over the 370 m run, the electrical
  extremes (tracked inside the FMU at fmi2CompletedIntegratorStep and at events) within 1e-3
  relative with fmpy's completed steps every 0.01 s;
* forward Euler at 1 ms over the first 160 s (the drives' run-up and the bow thruster's start
  at T = 15, t = 146 s): the track within 5 mm;
* scenario c without power management (scripts/electricship/scenarios.py: set 2's trip command at t = 240 s in
  the turn, the remaining set's own relay trips it 2.65 s later and the bus blacks out): the same
  trips, codes and count, at the same times within 1e-6 s (the CS path locates an event to
  1e-9 relative, 2.4e-7 s at t = 242 s; the rest is the trajectories' difference).
"""
from __future__ import annotations

import os

import numpy as np
import pytest

from electricship import scenarios as S

import fmpy  # (a missing fmpy is an error, never a silent skip)
import fmpy.util
import fmpy.validation

HERE = os.path.dirname(os.path.abspath(__file__))

PAPER_CSV = os.path.join(HERE, "..", "..", "scripts", "paper-maneuver.csv")
STOP = 40.0 * S.L / S.V0  # T = 40 (s)
STARTS = {"plant.K_TR": 0.15}
TRACK = ["ship.x", "ship.y"]
EXTREMES = [n for n in S.EXTREMES if n != "maneuver.t_start"]
TRIPS = ["protection.n_trips", "protection.trip_code", "protection.first_trip_time",
         "protection.last_trip_code", "protection.last_trip_time", "pms.blackout"]


@pytest.fixture(scope="module")
def fmu(fmu_path):
    return str(fmu_path)


@pytest.fixture(scope="module")
def paper():
    return fmpy.util.read_csv(PAPER_CSV)


def cs_run(fmu, table, stop, starts, interval, outputs):
    return fmpy.simulate_fmu(fmu, fmi_type="CoSimulation", stop_time=stop, step_size=interval,
                             output_interval=interval, input=table, start_values={**starts, "solver.rtol": 1e-10},
                             output=outputs, validate=False)


def me_run(fmu, table, stop, starts, outputs, solver="CVode", interval=0.01, rtol=1e-8, step=None):
    kw = dict(relative_tolerance=rtol, output_interval=interval) if solver == "CVode" \
        else dict(step_size=step, output_interval=step)
    return fmpy.simulate_fmu(fmu, fmi_type="ModelExchange", solver=solver, stop_time=stop, input=table,
                             start_values=starts, output=outputs, validate=False, **kw)


def track_gap(me, cs) -> float:
    """Largest distance (m) between the two tracks at the CS communication points."""
    x = np.interp(cs["time"], me["time"], me["ship.x"])
    y = np.interp(cs["time"], me["time"], me["ship.y"])
    return float(np.max(np.hypot(x - cs["ship.x"], y - cs["ship.y"])))


def test_both_interfaces_in_one_model_description(fmu):
    """fmpy's validation is clean; one file declares ModelExchange and CoSimulation, the 25 states
    with their derivatives and the plant's 35 event functions as event indicators."""
    assert fmpy.validation.validate_fmu(fmu) == []
    md = fmpy.read_model_description(fmu, validate=True)
    assert md.modelExchange is not None and md.coSimulation is not None
    assert md.modelExchange.modelIdentifier == md.coSimulation.modelIdentifier == "ElectricShip"
    assert md.numberOfContinuousStates == 25 and len(md.derivatives) == 25
    assert md.numberOfEventIndicators == 35
    names = [d.variable.derivative.name for d in md.derivatives]
    assert names[0] == "state.genset.omega_D" and names[-1] == "state.ship.psi"
    units = {v.name: v.unit for v in md.modelVariables}
    assert units["state.ship.x"] == "m" and units["der(state.ship.u)"] == "m/s2"


def test_paper_maneuver_under_cvode_is_the_co_simulation_run(fmu, paper):
    outputs = TRACK + EXTREMES + ["bus.f", "genset[1].P", "maneuver.advance"]
    me = me_run(fmu, paper, STOP, STARTS, outputs)
    cs = cs_run(fmu, paper, STOP, STARTS, 0.1, outputs)
    gap = track_gap(me, cs)
    print(f"paper's maneuver, ME CVode rtol 1e-8 vs CS rtol 1e-10: track {gap:.3e} m")
    assert gap < 1e-3, gap
    assert abs(me["ship.x"][-1] - cs["ship.x"][-1]) < 1e-3 and cs["ship.x"][-1] > 200.0
    worst = max((abs(me[n][-1] - cs[n][-1]) / max(abs(cs[n][-1]), 1e-9), n) for n in EXTREMES if cs[n][-1] != 0)
    print(f"largest relative difference of an electrical extreme: {worst[0]:.2e} ({worst[1]})")
    assert worst[0] < 1e-3, worst
    for n in ("bus.f", "genset[1].P"):
        assert abs(me[n][-1] - cs[n][-1]) <= 1e-6 * abs(cs[n][-1]), n


def test_paper_maneuvers_start_under_forward_euler(fmu, paper):
    """fmpy's fixed-step forward Euler (no event location) over the run-up and the thruster start."""
    stop = 160.0
    me = me_run(fmu, paper, stop, STARTS, TRACK + ["bowThruster.I_max_pu"], solver="Euler", step=1e-3)
    cs = cs_run(fmu, paper, stop, STARTS, 0.1, TRACK + ["bowThruster.I_max_pu"])
    gap = track_gap(me, cs)
    print(f"paper's maneuver to t = 160 s, ME Euler 1 ms vs CS rtol 1e-10: track {gap:.3e} m")
    assert gap < 5e-3, gap
    assert cs["bowThruster.I_max_pu"][-1] > 1.0, "the thruster started"
    assert abs(me["bowThruster.I_max_pu"][-1] - cs["bowThruster.I_max_pu"][-1]) < 1e-2 * cs["bowThruster.I_max_pu"][-1]


def test_a_set_trip_gives_the_same_trips_at_the_same_times(fmu):
    sc = S.trip_in_turn(False)
    outputs = TRIPS + TRACK + EXTREMES
    me = me_run(fmu, sc.table, sc.stop, sc.starts, outputs)
    cs = cs_run(fmu, sc.table, sc.stop, sc.starts, sc.interval, outputs)
    a, b = me[-1], cs[-1]
    assert int(b["protection.n_trips"]) == 2 and bool(b["pms.blackout"]), "the scenario: trip, then blackout"
    for n in ("protection.n_trips", "protection.trip_code", "protection.last_trip_code", "pms.blackout"):
        assert a[n] == b[n], n
    dt = max(abs(a[n] - b[n]) for n in ("protection.first_trip_time", "protection.last_trip_time"))
    print(f"set trip: ME CVode vs CS trip times differ by {dt:.2e} s (last trip at {b['protection.last_trip_time']:.6f} s)")
    assert dt < 1e-6, dt
    gap = track_gap(me, cs)
    print(f"set trip: track {gap:.3e} m")
    assert gap < 1e-3, gap
    worst = max((abs(a[n] - b[n]) / max(abs(b[n]), 1e-9), n) for n in EXTREMES if b[n] != 0)
    print(f"largest relative difference of an electrical extreme: {worst[0]:.2e} ({worst[1]})")
    assert worst[0] < 1e-3, worst


def test_misuse_is_refused_with_a_reason(md, unzip_dir):
    """Through fmpy's FMU2Model: the calls the ME state machine forbids, states of the wrong length
    and NaN states are fmi2Error with the reason logged; the FMU state set back recovers."""
    from fmpy.fmi2 import FMU2Model
    from conftest import ERROR, LogRecorder, status_of
    import ctypes

    log = LogRecorder()
    m = FMU2Model(guid=md.guid, unzipDirectory=unzip_dir, modelIdentifier=md.modelExchange.modelIdentifier,
                  instanceName="me")
    m.instantiate(callbacks=log.callbacks)
    try:
        assert status_of(m.setTime, 1.0) == ERROR
        assert any("fmi2SetTime: illegal call in state instantiated" in r[3] for r in log.with_status(ERROR))
        m.reset()
        m.setupExperiment(startTime=0.0)
        m.enterInitializationMode()
        m.exitInitializationMode()
        while m.newDiscreteStates()[0]:
            pass
        m.enterContinuousTimeMode()
        n = md.numberOfContinuousStates
        x = (ctypes.c_double * n)()
        m.getContinuousStates(x, n)
        state = m.getFMUstate()
        assert status_of(m.setContinuousStates, x, n - 1) == ERROR
        assert any("nx = 24, but this FMU has 25" in r[3] for r in log.with_status(ERROR))
        m.setFMUstate(state)
        x[3] = float("nan")
        assert status_of(m.setContinuousStates, x, n) == ERROR
        assert any("x[3] (state.genset.Eq1) = NaN: not a finite number" in r[3] for r in log.with_status(ERROR))
        m.setFMUstate(state)
        do_step = m.dll.fmi2DoStep  # the binary exports every function; fmpy's FMU2Model wraps ME's only
        do_step.argtypes, do_step.restype = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int], ctypes.c_int
        assert do_step(m.component, 0.0, 0.1, 1) == ERROR
        assert any("fmi2DoStep is a CoSimulation function" in r[3] for r in log.with_status(ERROR))
        m.setFMUstate(state)
        dx = (ctypes.c_double * n)()
        m.getDerivatives(dx, n)
        assert all(np.isfinite(list(dx)))
        m.freeFMUstate(state)
    finally:
        m.freeInstance()
        m.freeLibrary()
