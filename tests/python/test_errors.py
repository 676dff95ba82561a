"""What a careless or hostile master can do: calls out of order, bad values, a wrong GUID, a
wrong communication point. Each is refused with fmi2Error (the process stays alive and the
instance's values are unchanged); the logger callback is told why."""

from __future__ import annotations

import math
import subprocess
import sys
import textwrap

import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import fmi2CoSimulation, fmi2ModelExchange

from conftest import (ALPHA, DISCARD, ERROR, LAST_SUCCESSFUL_TIME, OK, TERMINATED, WARNING,
                      LogRecorder, install_logger_proxy, status_of)

H = 0.5


def running(new_sim, alpha=0.3, name="es", **kw):
    sim = new_sim(name, **kw)
    sim.initialize(values={ALPHA[0]: alpha, ALPHA[1]: alpha})
    return sim


# --------------------------------------------------------------------------------------------
# Calls out of order


def test_do_step_before_initialization(new_sim):
    sim = new_sim()
    assert status_of(sim.slave.doStep, 0.0, H) == ERROR


def test_do_step_in_initialization_mode(new_sim):
    sim = new_sim()
    sim.slave.setupExperiment(startTime=0.0)
    sim.slave.enterInitializationMode()
    assert status_of(sim.slave.doStep, 0.0, H) == ERROR


def test_get_real_before_initialization_mode(new_sim):
    """FMI 2.0 table 4.2: fmi2GetReal is not allowed in the Instantiated state."""
    sim = new_sim()
    assert status_of(sim.slave.getReal, [sim.vr("ship.x")]) == ERROR


def test_exit_initialization_mode_twice(new_sim):
    sim = running(new_sim)
    assert status_of(sim.slave.exitInitializationMode) == ERROR


def test_enter_initialization_mode_twice(new_sim):
    sim = new_sim()
    sim.slave.setupExperiment(startTime=0.0)
    sim.slave.enterInitializationMode()
    assert status_of(sim.slave.enterInitializationMode) == ERROR


def test_exit_initialization_mode_without_entering(new_sim):
    sim = new_sim()
    sim.slave.setupExperiment(startTime=0.0)
    assert status_of(sim.slave.exitInitializationMode) == ERROR


def test_setup_experiment_after_initialization(new_sim):
    sim = running(new_sim)
    assert status_of(sim.slave.setupExperiment, None, 0.0, None) == ERROR


def test_set_fixed_parameter_after_initialization(new_sim, variables):
    sim = running(new_sim)
    assert variables["ship.L"].variability in ("fixed", None)
    before = sim.get("ship.L")
    assert status_of(sim.set, "ship.L", 2 * before) == ERROR
    assert sim.get("ship.L") == before


def test_do_step_after_terminate(new_sim):
    sim = running(new_sim)
    sim.step(H)
    sim.slave.terminate()
    assert status_of(sim.slave.doStep, sim.time, H) == ERROR
    # the final values can still be read after fmi2Terminate
    assert sim.get("ship.T") > 0.0


def test_terminate_twice(new_sim):
    sim = running(new_sim)
    sim.slave.terminate()
    assert status_of(sim.slave.terminate) == ERROR


def test_state_machine_refusal_leaves_the_process_alive(new_sim):
    """An illegal call moves the instance to the error state (FMI 2.0 §2.1.3), where further
    life-cycle calls are refused but the values can still be read; a new instance in the same
    process runs normally."""
    bad = new_sim("bad")
    assert status_of(bad.slave.doStep, 0.0, H) == ERROR
    assert status_of(bad.slave.exitInitializationMode) == ERROR
    assert status_of(bad.slave.setupExperiment, None, 0.0, None) == ERROR
    assert status_of(bad.slave.getReal, [bad.vr("ship.u")]) == OK
    good = running(new_sim, name="good")
    good.step(H)
    assert good.get("ship.T") > 0.0


def test_reset_leaves_the_error_state(new_sim, variables):
    sim = new_sim()
    assert status_of(sim.slave.doStep, 0.0, H) == ERROR
    sim.slave.reset()
    sim.initialize(values={ALPHA[0]: 0.3, ALPHA[1]: 0.3})
    sim.step(H)
    L, v0 = float(variables["ship.L"].start), float(variables["ship.v0"].start)
    assert sim.get("ship.T") == pytest.approx(H * v0 / L, rel=1e-12)


NULL_COMPONENT_SCRIPT = textwrap.dedent("""
    import sys
    from ctypes import c_double, c_uint
    from fmpy import read_model_description, extract
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi2 import FMU2Slave
    fmu = sys.argv[1]
    md = read_model_description(fmu)
    slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu),
                      modelIdentifier=md.coSimulation.modelIdentifier)
    results = []
    def status(f, *a):
        try:
            f(*a)
            return 0
        except FMICallException as e:
            return e.status
    vr = (c_uint * 1)(0)
    value = (c_double * 1)()
    results.append(status(slave.fmi2DoStep, None, 0.0, 0.5, 1))
    results.append(status(slave.fmi2GetReal, None, vr, 1, value))
    results.append(status(slave.fmi2SetReal, None, vr, 1, value))
    results.append(status(slave.fmi2EnterInitializationMode, None))
    results.append(status(slave.fmi2Terminate, None))
    slave.fmi2FreeInstance(None)
    print(" ".join(map(str, results)))
""")


def test_null_component_is_refused(fmu_path):
    """A master that calls with a NULL instance gets fmi2Error, and fmi2FreeInstance(NULL) is a
    no-op (run in a child process, so that a crash would be a failure, not the end of the
    suite)."""
    proc = subprocess.run([sys.executable, "-c", NULL_COMPONENT_SCRIPT, str(fmu_path)],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.split()[-5:] == [str(ERROR)] * 5


# --------------------------------------------------------------------------------------------
# Instantiation


def test_wrong_guid_is_refused(new_sim):
    sim = new_sim(guid="{00000000-0000-0000-0000-000000000000}", instantiate=False)
    with pytest.raises(Exception, match="Failed to instantiate"):
        sim.slave.instantiate()
    assert not sim.slave.component


def test_both_interfaces_instantiate_and_no_other(new_sim, unzip_dir):
    """Model Exchange and Co-Simulation instantiate from the one binary; another fmuType is refused."""
    sim = new_sim(instantiate=False)
    from fmpy.fmi2 import defaultCallbacks
    from ctypes import byref
    from pathlib import Path

    resources = Path(unzip_dir, "resources").as_uri().encode()
    for kind, expect_null in [(fmi2ModelExchange, False), (fmi2CoSimulation, False), (2, True)]:
        component = sim.slave.fmi2Instantiate(b"es", kind, sim.slave.guid.encode(), resources,
                                              byref(defaultCallbacks), 0, 0)
        assert (not component) == expect_null, kind
        if component:
            sim.slave.fmi2FreeInstance(component)


# --------------------------------------------------------------------------------------------
# Bad values: refused with fmi2Error, nothing changed


def bad_value_cases(variables):
    unknown_vr = max(v.valueReference for v in variables.values()) + 1000
    gamma = variables["bowThruster.gamma_set"]
    n_online = variables["plant.n_online"]
    return {
        "NaN input": lambda s: s.slave.setReal([s.vr(ALPHA[0])], [math.nan]),
        "+inf input": lambda s: s.slave.setReal([s.vr(ALPHA[0])], [math.inf]),
        "gamma_set above its max": lambda s: s.slave.setReal(
            [gamma.valueReference], [float(gamma.max) + 0.5]),
        "gamma_set below its min": lambda s: s.slave.setReal(
            [gamma.valueReference], [float(gamma.min) - 0.5]),
        "n_online below its min": lambda s: s.slave.setInteger(
            [n_online.valueReference], [int(n_online.min) - 1]),
        "n_online above its max": lambda s: s.slave.setInteger(
            [n_online.valueReference], [int(n_online.max) + 1]),
        "unknown value reference (set)": lambda s: s.slave.setReal([unknown_vr], [0.0]),
        "unknown value reference (get)": lambda s: s.slave.getReal([unknown_vr]),
        "set an output": lambda s: s.slave.setReal([s.vr("ship.speed")], [1.0]),
        "set an output (Boolean)": lambda s: s.slave.setBoolean([s.vr("pms.blackout")], [True]),
        "one bad value among good ones": lambda s: s.slave.setReal(
            [s.vr(ALPHA[0]), s.vr(ALPHA[1])], [0.5, math.nan]),
    }


BAD_VALUE_CASES = ["NaN input", "+inf input", "gamma_set above its max",
                   "gamma_set below its min", "n_online below its min", "n_online above its max",
                   "unknown value reference (set)", "unknown value reference (get)",
                   "set an output", "set an output (Boolean)",
                   "one bad value among good ones"]


def test_declared_ranges_exist(variables):
    """The range checks below rely on the declared min/max (docs/variables.md: γ is 0 … 1)."""
    gamma = variables["bowThruster.gamma_set"]
    assert (float(gamma.min), float(gamma.max)) == (0.0, 1.0)
    n = variables["plant.n_online"]
    assert n.min is not None and n.max is not None and int(n.min) <= 2 <= int(n.max)


@pytest.mark.parametrize("case", BAD_VALUE_CASES)
def test_bad_value_is_refused_and_changes_nothing(new_sim, variables, case):
    sim = running(new_sim)
    sim.advance_to(2.0, H)
    before = sim.everything()
    assert status_of(bad_value_cases(variables)[case], sim) == ERROR
    assert sim.everything() == before


@pytest.mark.parametrize("case", ["NaN input", "gamma_set above its max", "set an output"])
def test_bad_value_in_initialization_mode(new_sim, variables, case):
    sim = new_sim()
    sim.slave.setupExperiment(startTime=0.0)
    sim.slave.enterInitializationMode()
    sim.set(ALPHA[0], 0.3)
    assert status_of(bad_value_cases(variables)[case], sim) == ERROR
    assert sim.get(ALPHA[0]) == 0.3


def test_good_value_is_accepted_and_read_back(new_sim):
    sim = running(new_sim)
    sim.set("rudder.angle_set", 0.1)
    sim.set("plant.n_online", 2)
    sim.set("maneuver.start", True)
    assert (sim.get("rudder.angle_set"), sim.get("plant.n_online"), sim.get("maneuver.start")) \
        == (0.1, 2, True)


# --------------------------------------------------------------------------------------------
# Communication points


def test_communication_point_within_rounding_is_accepted(new_sim, variables):
    """At t = 5.0, a master that summed its steps and arrived at 4.999999999999998 (2 ulp
    short) must still be served."""
    sim = running(new_sim)
    sim.slave.doStep(0.0, 5.0)
    assert status_of(sim.slave.doStep, 4.999999999999998, 1.0) == OK
    L, v0 = float(variables["ship.L"].start), float(variables["ship.v0"].start)
    assert sim.get("ship.T") == pytest.approx(6.0 * v0 / L, rel=1e-12)


def test_summed_communication_points_are_accepted(new_sim):
    """Fifty steps of 0.1 summed in floating point (ending at 4.999999999999998) all go
    through."""
    sim = running(new_sim)
    t = 0.0
    for _ in range(50):
        assert status_of(sim.slave.doStep, t, 0.1) == OK
        t += 0.1
    assert t != 5.0  # the sum really did drift


@pytest.mark.parametrize("t", [4.9, 5.1, 0.0])
def test_mismatched_communication_point_is_refused(new_sim, t):
    sim = running(new_sim)
    sim.slave.doStep(0.0, 5.0)
    before = sim.everything()
    assert status_of(sim.slave.doStep, t, 1.0) == ERROR
    assert sim.everything() == before


@pytest.mark.parametrize("h", [-0.5, math.nan, math.inf])
def test_bad_step_size_is_refused(new_sim, h):
    sim = running(new_sim)
    before = sim.everything()
    assert status_of(sim.slave.doStep, 0.0, h) == ERROR
    assert sim.everything() == before


def test_step_to_stop_time_is_accepted_and_past_it_refused(new_sim):
    """FMI 2.0 §4.2.1: with stopTimeDefined, computing past stopTime is an error."""
    exact = new_sim("exact")
    exact.initialize(stop=3.0)
    exact.step(2.0)
    assert status_of(exact.slave.doStep, 2.0, 1.0) == OK
    past = new_sim("past")
    past.initialize(stop=3.0)
    past.step(2.0)
    assert status_of(past.slave.doStep, 2.0, 1.0 + 1e-3) == ERROR


# --------------------------------------------------------------------------------------------
# Logging


def test_logger_is_told_why_a_call_was_refused(new_sim):
    log = LogRecorder()
    sim = new_sim("logged", callbacks=log.callbacks, logging_on=True)
    assert status_of(sim.slave.doStep, 0.0, H) == ERROR
    errors = log.with_status(ERROR)
    assert errors, log.records
    instance, _, _, message = errors[-1]
    assert instance == "logged"
    assert "dostep" in message.lower(), message


def test_logger_names_the_refused_value(new_sim):
    log = LogRecorder()
    sim = new_sim("logged", callbacks=log.callbacks, logging_on=True)
    sim.initialize()
    assert status_of(sim.slave.setReal, [sim.vr(ALPHA[0])], [math.nan]) == ERROR
    message = log.with_status(ERROR)[-1][3]
    assert ALPHA[0] in message or str(sim.vr(ALPHA[0])) in message, message


def test_logging_can_be_switched_by_set_debug_logging(new_sim, md):
    log = LogRecorder()
    sim = new_sim("logged", callbacks=log.callbacks, logging_on=False)
    categories = [c.name for c in md.logCategories]
    assert categories, "modelDescription.xml declares its log categories"
    sim.slave.setDebugLogging(True, categories)
    # A category the FMU does not declare (hosts pass their own, e.g. fmpy's and libcosim's
    # logFmiCalls) is ignored with an fmi2Warning, which fmpy passes on; the instance goes on.
    assert status_of(sim.slave.setDebugLogging, True, ["logFmiCalls"]) == OK
    assert any("logFmiCalls" in entry[3] and "ignored" in entry[3] for entry in log.with_status(WARNING))
    sim.slave.enterInitializationMode()
    sim.slave.exitInitializationMode()
    assert status_of(sim.slave.doStep, 0.0, 0.1) == OK


def test_simulate_fmu_with_logger_and_call_logger(fmu_path):
    """fmpy's own hooks: the FMU's log messages reach `logger`, and every FMI call passes
    `fmi_call_logger`; an error in the run reaches both."""
    from fmpy import simulate_fmu

    log = LogRecorder()
    calls = []
    try:
        result = simulate_fmu(str(fmu_path), stop_time=2.0, output_interval=0.5,
                              debug_logging=True, logger=log, fmi_call_logger=calls.append)
    finally:
        install_logger_proxy()
    assert len(result) == 5
    assert sum(c.startswith("fmi2DoStep(") for c in calls) == 4
    assert any(c.startswith("fmi2Instantiate(") for c in calls)
    assert all(status <= 1 for _, status, _, _ in log.records), log.records

    try:
        with pytest.raises(FMICallException):
            simulate_fmu(str(fmu_path), stop_time=2.0, output_interval=0.5,
                         debug_logging=True, logger=log, fmi_call_logger=calls.append,
                         start_values={"solver.rtol": -1.0})
    finally:
        install_logger_proxy()
    assert log.with_status(ERROR), log.records


# --------------------------------------------------------------------------------------------
# A step the integrator cannot take


def test_step_the_integrator_cannot_take_is_discarded(new_sim, variables):
    """docs/model.md §16: below solver.h_min the step is refused with fmi2Discard, never a hang.
    A tolerance of 1e-12 with sub-steps of at least 0.5 s cannot follow the converters'
    start-up transient, so the slave stops inside the communication step, reports where
    (fmi2LastSuccessfulTime) and asks to terminate (fmi2Terminated)."""
    sim = new_sim()
    sim.slave.setupExperiment(startTime=0.0)
    sim.slave.enterInitializationMode()
    for name, value in {"solver.rtol": 1e-12, "solver.atol": 1e-12, "solver.h_min": 0.5,
                        ALPHA[0]: 0.3, ALPHA[1]: 0.3}.items():
        sim.set(name, value)
    sim.slave.exitInitializationMode()
    assert status_of(sim.slave.doStep, 0.0, 5.0) == DISCARD
    assert sim.slave.getBooleanStatus(TERMINATED) is True
    t_last = sim.slave.getRealStatus(LAST_SUCCESSFUL_TIME)
    assert 0.0 <= t_last < 5.0
    L, v0 = float(variables["ship.L"].start), float(variables["ship.v0"].start)
    assert sim.get("ship.T") == pytest.approx(t_last * v0 / L, rel=1e-12, abs=1e-15)
    # a failed step is not retried: only terminate (or reset / set a state) remains
    assert status_of(sim.slave.doStep, t_last, 1.0) == ERROR


def test_discarded_step_can_be_recovered_from_a_saved_state(new_sim, variables):
    """The master's way out of fmi2Discard: fmi2SetFMUstate back to a state saved in
    initialization mode (where the fixed solver parameters can still be set), loosen the
    solver and go on."""
    sim = new_sim()
    sim.slave.setupExperiment(startTime=0.0)
    sim.slave.enterInitializationMode()
    sim.set(ALPHA[0], 0.3)
    sim.set(ALPHA[1], 0.3)
    saved = sim.slave.getFMUstate()
    for name, value in {"solver.rtol": 1e-12, "solver.atol": 1e-12, "solver.h_min": 0.5}.items():
        sim.set(name, value)
    sim.slave.exitInitializationMode()
    assert status_of(sim.slave.doStep, 0.0, 5.0) == DISCARD
    sim.slave.setFMUstate(saved)
    assert sim.get("solver.h_min") == float(variables["solver.h_min"].start)
    sim.slave.exitInitializationMode()
    assert status_of(sim.slave.doStep, 0.0, 5.0) == OK
    assert sim.slave.getBooleanStatus(TERMINATED) is False
    assert sim.get("ship.T") > 0.0
