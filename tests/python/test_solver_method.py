"""solver.method and solver.pi_control through the FMI interface: the stiff option runs the
propulsion start to the same state as RKM, a saved state continues bit for bit with it, and
a method the FMU does not have is refused, and the protection and PMS events are located at
the times RKM locates them (docs/model.md §16.3, §16.5, §16.7)."""

from __future__ import annotations


import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from conftest import ALPHA

from electricship import scenarios as S  # noqa: E402

T, H = 30.0, 0.1
WATCHED = ["ship.x", "ship.u", "bus.U_pu", "propulsion[1].omega_pu", "propulsion[1].I_pu"]


def run(new_sim, name, **settings):
    sim = new_sim(name)
    sim.initialize(values={ALPHA[0]: 0.3, ALPHA[1]: 0.3, **settings})
    sim.advance_to(T, H)
    return sim


def test_rosenbrock_agrees_with_rkm_on_the_propulsion_start(new_sim):
    rkm = run(new_sim, "rkm", **{"solver.rtol": 1e-8})
    ros = run(new_sim, "ros", **{"solver.method": 1})
    assert ros.get("solver.method") == 1 and rkm.get("solver.method") == 0
    for name in WATCHED:
        a, b = rkm.get(name), ros.get(name)
        assert abs(a - b) <= 1e-4 * abs(a), (name, a, b)


@pytest.mark.parametrize("settings", [{"solver.method": 1}, {"solver.pi_control": False},
                                      {"solver.method": 1, "solver.stiff_pi_control": True}])
def test_saved_state_continues_bit_identically(new_sim, settings):
    sim = new_sim("a")
    sim.initialize(values={ALPHA[0]: 0.3, ALPHA[1]: 0.3, **settings})
    sim.advance_to(5.0, H)
    blob = sim.slave.serializeFMUstate(sim.slave.getFMUstate())
    sim.advance_to(8.0, H)
    want = sim.outputs()
    other = new_sim("b")
    other.initialize(values={ALPHA[0]: 0.3, ALPHA[1]: 0.3, **settings})
    other.slave.setFMUstate(other.slave.deSerializeFMUstate(blob))
    other.time = 5.0
    other.advance_to(8.0, H)
    assert other.outputs() == want


def test_each_method_takes_its_default_step_control(new_sim):
    """PI control is RKM's default (solver.pi_control start true), the I law ROS34PW2's
    (solver.stiff_pi_control start false), docs/model.md §16.3: a run at the defaults is bit for
    bit the run with the default stated, and the other law gives another step sequence, so
    other values (the outputs differ in the last digits)."""
    def outputs(name, **settings):
        return run(new_sim, name, **settings).outputs()

    for method, switch, default in ((0, "solver.pi_control", True), (1, "solver.stiff_pi_control", False)):
        plain = outputs(f"m{method}", **{"solver.method": method})
        assert outputs(f"m{method}d", **{"solver.method": method, switch: default}) == plain
        assert outputs(f"m{method}o", **{"solver.method": method, switch: not default}) != plain


def test_unknown_method_is_refused(new_sim):
    sim = new_sim("bad")
    sim.slave.setupExperiment(startTime=0.0)
    sim.slave.enterInitializationMode()
    with pytest.raises(FMICallException):
        sim.set("solver.method", 2)


@pytest.mark.parametrize("name", ["c-nopms", "d"])
def test_stiff_option_locates_the_same_trips_and_pms_events(fmu_path, name):
    """The protection's trips (relay pick-up and timer events) and the PMS's standby start
    are located with solver.method = 1 at the times RKM locates them (docs/model.md §16.5)."""
    def run(method):
        sc = S.SCENARIOS[name]()
        sc.starts = {**sc.starts, "solver.method": method}
        return S.run(sc, str(fmu_path), extra_outputs=["pms.n_online"])

    a, b = run(0), run(1)
    ta, tb = S.trips_of(a), S.trips_of(b)
    print(name, "trips", ta, tb)
    assert [c for c, _ in ta] == [c for c, _ in tb]
    for (_, t0), (_, t1) in zip(ta, tb):
        assert abs(t0 - t1) < 1e-3, (t0, t1)
    # the sets on the bus change at the same output points (standby start, trips)
    changes = lambda r: r["time"][1:][np.diff(r["pms.n_online"]) != 0].tolist()  # noqa: E731
    assert changes(a) == changes(b)
    print(name, "n_online changes at", changes(a))
