"""The electrical energies integrated inside the FMU (docs/model.md section 16b.2):
genset[k].E, propulsion[j].E_in, bowThruster.E_in, sternThruster.E_in, hotel.E (J, display
kWh), through fmpy as a host reads them.

* they do not depend on the communication step: both drives at 0.87 and the bow thruster from
  rest, set 2 tripped by command at 20 s, PMS off (the other set trips on under-frequency inside
  a step, blackout), 40 s at 0.05 s and 1 s steps: the sets' energy within 1e-6, where the
  host's trapezoid of its own 1 s samples of genset[1].P + genset[2].P is off by more than 1e-3;
* the bus balances: the sets' energy is the loads' (converters, thrusters, hotel) to 1e-9;
* they are FMU state: fmi2SetFMUstate rewinds them, a serialized state continues them bit for bit
  in another instance.
"""

from __future__ import annotations

import numpy as np
import pytest

from conftest import ALPHA

SETS = ["genset[1].E", "genset[2].E"]
LOADS = ["propulsion[1].E_in", "propulsion[2].E_in", "bowThruster.E_in", "sternThruster.E_in", "hotel.E"]
ENERGIES = SETS + LOADS
T_TRIP, T_END = 20.0, 40.0


def start(new_sim, name):
    sim = new_sim(name)
    sim.initialize(values={ALPHA[0]: 0.87, ALPHA[1]: 0.87, "bowThruster.gamma_set": 1.0, "pms.enabled": False})
    return sim


def run(new_sim, h):
    """The scenario at communication step h: the FMU's energies at the end and the host's
    trapezoid of its samples of the sets' power."""
    sim = start(new_sim, f"energy_{h}")
    t, p = [0.0], [sim.get("genset[1].P") + sim.get("genset[2].P")]
    n = round(T_END / h)
    for k in range(1, n + 1):
        if abs(sim.time - T_TRIP) < 1e-9:
            sim.set("genset[2].trip_cmd", True)
        t_next = k * h
        sim.slave.doStep(sim.time, t_next - sim.time)
        sim.time = t_next
        t.append(t_next)
        p.append(sim.get("genset[1].P") + sim.get("genset[2].P"))
    assert sim.get("pms.blackout"), "the scenario ends in a blackout"
    e = {name: sim.get(name) for name in ENERGIES}
    return e, float(np.trapezoid(p, t))


_RUNS: dict = {}


@pytest.fixture
def runs(new_sim):
    """Both runs, made once per session (plain numbers; the instances are freed per test)."""
    if not _RUNS:
        _RUNS["r"] = (run(new_sim, 0.05), run(new_sim, 1.0))
    return _RUNS["r"]


def test_the_energies_are_outputs_in_joules_shown_in_kwh(md):
    by_name = {v.name: v for v in md.modelVariables}
    for name in ENERGIES:
        v = by_name[name]
        assert (v.causality, v.type, v.unit, v.displayUnit) == ("output", "Real", "J", "kWh"), name
    j = {u.name: u for u in md.unitDefinitions}["J"]
    assert (j.baseUnit.kg, j.baseUnit.m, j.baseUnit.s) == (1, 2, -2)
    assert [(d.name, d.factor) for d in j.displayUnits] == [("kWh", pytest.approx(1 / 3.6e6, rel=1e-15))]


def test_the_energies_do_not_depend_on_the_communication_step(runs):
    (fine, host_fine), (coarse, host_coarse) = runs
    e_fine, e_coarse = sum(fine[n] for n in SETS), sum(coarse[n] for n in SETS)
    fmu = abs(e_coarse - e_fine) / e_fine
    host = abs(host_coarse - e_fine) / e_fine
    print(f"sets: FMU {e_fine:.9e} J (0.05 s) {e_coarse:.9e} J (1 s) rel {fmu:.2e}; "
          f"host trapezoid {host_fine:.9e} J (0.05 s) {host_coarse:.9e} J (1 s) rel {host:.2e}")
    assert e_fine > 5e7, "a real load over 40 s"
    assert fmu < 1e-6
    assert host > 1e-3
    for n in ["propulsion[1].E_in", "propulsion[2].E_in", "hotel.E"]:
        assert abs(coarse[n] - fine[n]) < 1e-6 * fine[n], n
    # the bow thruster's start transient: see docs/model.md section 16b.2
    assert abs(coarse["bowThruster.E_in"] - fine["bowThruster.E_in"]) < 5e-5 * fine["bowThruster.E_in"]


def test_the_bus_balances(runs):
    for e, _ in runs:
        sets, loads = sum(e[n] for n in SETS), sum(e[n] for n in LOADS)
        assert abs(sets - loads) < 1e-9 * sets, (sets, loads)


def test_the_energies_are_fmu_state(new_sim):
    sim = start(new_sim, "energy_state")
    sim.advance_to(10.0, 0.5)
    at_10 = [sim.get(n) for n in ENERGIES]
    state = sim.slave.getFMUstate()
    blob = sim.slave.serializeFMUstate(state)
    sim.advance_to(15.0, 0.5)
    at_15 = [sim.get(n) for n in ENERGIES]
    assert all(b > a for a, b in zip(at_10[:3], at_15[:3])), (at_10, at_15)
    sim.slave.setFMUstate(state)
    sim.time = 10.0
    assert [sim.get(n) for n in ENERGIES] == at_10
    sim.advance_to(15.0, 0.5)
    assert [sim.get(n) for n in ENERGIES] == at_15
    sim.slave.freeFMUstate(state)

    other = new_sim("energy_other")
    s2 = other.slave.deSerializeFMUstate(blob)
    other.slave.setFMUstate(s2)
    other.slave.freeFMUstate(s2)
    other.time = 10.0
    assert [other.get(n) for n in ENERGIES] == at_10
    other.advance_to(15.0, 0.5)
    assert [other.get(n) for n in ENERGIES] == at_15
