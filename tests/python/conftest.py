"""Shared fixtures of the ElectricShip boundary tests (fmpy).

The FMU is target/fmu/ElectricShip.fmu (or $ELECTRIC_SHIP_FMU). scripts/test builds it before
pytest runs; when it is missing, the session builds it once with scripts/build-fmu.
"""

from __future__ import annotations

import itertools
import math
import os
import struct
import subprocess
from ctypes import byref
from pathlib import Path

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException, printLogMessage
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)

ROOT = Path(__file__).resolve().parents[2]
DEFAULT_FMU = ROOT / "target" / "fmu" / "ElectricShip.fmu"

# FMI 2.0 status codes
OK, WARNING, DISCARD, ERROR, FATAL = 0, 1, 2, 3, 4
# fmi2StatusKind
DO_STEP_STATUS, PENDING_STATUS, LAST_SUCCESSFUL_TIME, TERMINATED = 0, 1, 2, 3

ALPHA = ("propulsion[1].alpha_set", "propulsion[2].alpha_set")



# --------------------------------------------------------------------------------------------
# The FMU and its model description


@pytest.fixture(scope="session")
def fmu_path() -> Path:
    path = Path(os.environ.get("ELECTRIC_SHIP_FMU", DEFAULT_FMU))
    if not path.is_file():
        if path != DEFAULT_FMU:
            pytest.fail(f"ELECTRIC_SHIP_FMU={path} does not exist")
        subprocess.run([str(ROOT / "scripts" / "build-fmu")], check=True, cwd=ROOT)
    assert path.is_file(), f"{path} was not built"
    return path


@pytest.fixture(scope="session")
def md(fmu_path):
    """fmpy's parsed modelDescription.xml."""
    return read_model_description(str(fmu_path))


@pytest.fixture(scope="session")
def unzip_dir(fmu_path, tmp_path_factory) -> str:
    return str(extract(str(fmu_path), tmp_path_factory.mktemp("ElectricShip")))


@pytest.fixture(scope="session")
def variables(md) -> dict:
    """name → fmpy ModelVariable"""
    return {v.name: v for v in md.modelVariables}


# --------------------------------------------------------------------------------------------
# Instances


class Sim:
    """One FMU2Slave instance with typed access by variable name."""

    def __init__(self, slave: FMU2Slave, variables: dict):
        self.slave = slave
        self.vars = variables
        self.time = 0.0

    # -- typed get/set by name
    def var(self, name):
        try:
            return self.vars[name]
        except KeyError:
            raise AssertionError(f"{name} is not in modelDescription.xml") from None

    def vr(self, name) -> int:
        return self.var(name).valueReference

    def set(self, name, value):
        v = self.var(name)
        if v.type == "Real":
            self.slave.setReal([v.valueReference], [float(value)])
        elif v.type in ("Integer", "Enumeration"):
            self.slave.setInteger([v.valueReference], [int(value)])
        elif v.type == "Boolean":
            self.slave.setBoolean([v.valueReference], [bool(value)])
        else:
            raise AssertionError(f"unexpected type {v.type} of {name}")

    def get(self, name):
        v = self.var(name)
        if v.type == "Real":
            return self.slave.getReal([v.valueReference])[0]
        if v.type in ("Integer", "Enumeration"):
            return self.slave.getInteger([v.valueReference])[0]
        if v.type == "Boolean":
            return bool(self.slave.getBoolean([v.valueReference])[0])
        raise AssertionError(f"unexpected type {v.type} of {name}")

    # -- life cycle
    def initialize(self, start=0.0, stop=None, tolerance=None, values=None):
        """setupExperiment, enterInitializationMode, set `values` ({name: value}),
        exitInitializationMode."""
        self.slave.setupExperiment(tolerance=tolerance, startTime=start, stopTime=stop)
        self.slave.enterInitializationMode()
        for name, value in (values or {}).items():
            self.set(name, value)
        self.slave.exitInitializationMode()
        self.time = start

    def step(self, h):
        self.slave.doStep(self.time, h)
        self.time += h

    def advance_to(self, t_end, h):
        """Steps of size h (the last one shortened) up to t_end; the communication points are
        start + k·h, computed from k rather than by summing."""
        t0 = self.time
        k = 0
        while self.time < t_end - 1e-12:
            k += 1
            t_next = min(t0 + k * h, t_end)
            self.slave.doStep(self.time, t_next - self.time)
            self.time = t_next

    def outputs(self) -> bytes:
        """All outputs, exactly: the IEEE bytes of every Real, then Integers and Booleans."""
        return snapshot(self.slave, self.vars, ("output",))

    def everything(self) -> bytes:
        """Every variable that can be read in the current state, exactly."""
        return snapshot(self.slave, self.vars, ("output", "local", "input", "parameter",
                                                "calculatedParameter"))


def snapshot(slave, variables, causalities) -> bytes:
    reals = [v.valueReference for v in variables.values()
             if v.causality in causalities and v.type == "Real"]
    ints = [v.valueReference for v in variables.values()
            if v.causality in causalities and v.type in ("Integer", "Enumeration")]
    bools = [v.valueReference for v in variables.values()
             if v.causality in causalities and v.type == "Boolean"]
    out = b""
    if reals:
        vals = slave.getReal(reals)
        out += struct.pack(f"<{len(vals)}d", *vals)
    if ints:
        vals = slave.getInteger(ints)
        out += struct.pack(f"<{len(vals)}i", *vals)
    if bools:
        vals = slave.getBoolean(bools)
        out += bytes(1 if b else 0 for b in vals)
    return out


# fmpy formats the FMU's variadic log messages in a native proxy (fmpy.logging.addLoggerProxy)
# that keeps ONE process-wide pointer to the Python logger it wraps, overwritten by every call
# (fmpy's own default callbacks and every simulate_fmu(logger=...) included). If the wrapped
# ctypes callback is garbage-collected, the next message of any instance jumps into freed
# memory. So the suite registers one logger that lives as long as the process and dispatches
# by the callbacks' componentEnvironment: 0/None prints like fmpy, an id delivers to that
# LogRecorder. install_logger_proxy() puts it back after fmpy replaced it.

_RECORDERS: dict = {}
_NEXT_ID = itertools.count(1)


def _dispatch(env, instance, status, category, message):
    recorder = _RECORDERS.get(env)
    if recorder is None:
        printLogMessage(env, instance, status, category, message or b"")
    else:
        recorder.add(instance, status, category, message)


_DISPATCH = fmi2CallbackLoggerTYPE(_dispatch)


def make_callbacks(env_id=None):
    """fmi2CallbackFunctions whose logger goes through fmpy's formatting proxy to _dispatch."""
    from fmpy import calloc, free
    from fmpy.logging import addLoggerProxy

    callbacks = fmi2CallbackFunctions()
    callbacks.logger = _DISPATCH
    callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    callbacks.componentEnvironment = env_id
    addLoggerProxy(byref(callbacks))
    return callbacks


_ANCHOR = []


def install_logger_proxy():
    """Make the proxy's one pointer _DISPATCH again (after simulate_fmu(logger=...))."""
    _ANCHOR[:] = [make_callbacks()]


install_logger_proxy()


class LogRecorder:
    """Receives the log messages of the instances given its callbacks:
    records = [(instance, status, category, message)]."""

    def __init__(self):
        self.records = []
        self.env_id = next(_NEXT_ID)
        _RECORDERS[self.env_id] = self
        self.callbacks = make_callbacks(self.env_id)

    def add(self, instance, status, category, message):
        self.records.append((instance.decode() if instance else "", status,
                             category.decode() if category else "",
                             message.decode("utf-8", "replace") if message else ""))

    def __call__(self, component, instance, status, category, message):
        """The signature of an fmpy `logger=` function."""
        self.add(instance, status, category, message)

    def with_status(self, status):
        return [r for r in self.records if r[1] == status]


@pytest.fixture
def new_sim(md, unzip_dir, variables):
    """Factory: new_sim(name="es", guid=None, callbacks=None, logging_on=False,
    instantiate=True) → Sim. Every instance is freed at the end of the test."""
    made = []

    def make(name="es", guid=None, callbacks=None, logging_on=False, instantiate=True):
        slave = FMU2Slave(guid=md.guid if guid is None else guid,
                          unzipDirectory=unzip_dir,
                          modelIdentifier=md.coSimulation.modelIdentifier,
                          instanceName=name)
        sim = Sim(slave, variables)
        made.append(sim)
        if instantiate:
            slave.instantiate(callbacks=callbacks, loggingOn=logging_on)
        return sim

    yield make
    for sim in reversed(made):
        if sim.slave.component:
            sim.slave.fmi2FreeInstance(sim.slave.component)
            sim.slave.component = None
        sim.slave.freeLibrary()


def status_of(call, *args) -> int:
    """The FMI status a wrapped fmpy call returned (fmpy raises above Warning)."""
    try:
        call(*args)
    except FMICallException as e:
        return e.status
    return OK


def refused_and_recovered(sim, log, name: str, value: float, message: str) -> None:
    """Setting the Real `name` to `value` is refused: fmi2Error, logged (on `log`, a
    LogRecorder) with `message`; the held input is unchanged; and the instance is brought back
    from an FMU state saved before (FMI 2.0: after fmi2Error only that, a reset or freeing it),
    ready for the caller to go on with the run."""
    before = sim.get(name)
    state = sim.slave.getFMUstate()
    assert status_of(sim.slave.setReal, [sim.vr(name)], [value]) == ERROR
    errors = [r[3] for r in log.with_status(ERROR)]
    assert any(message in e for e in errors), errors
    assert sim.get(name) == before
    sim.slave.setFMUstate(state)
    sim.slave.freeFMUstate(state)


def finite(x) -> bool:
    return isinstance(x, (int, float)) and math.isfinite(x)


def package_env() -> dict:
    """The environment for a subprocess `python -m electricship.<module>`: this checkout's
    scripts/ first on PYTHONPATH, so that it runs the package beside the tests (as pytest.ini's
    pythonpath does in this process) even where .venv's editable install points at another
    checkout sharing the .venv."""
    scripts = str(ROOT / "scripts")
    rest = os.environ.get("PYTHONPATH")
    return {**os.environ, "PYTHONPATH": scripts + (os.pathsep + rest if rest else "")}
