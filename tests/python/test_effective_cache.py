"""The calculated parameters effective.* (the hull coefficients in use, docs/mmg.md section 5)
through fmpy and the built FMU: they are evaluated once per change of the parameters they
depend on and stored, so a set after a read must show in the next read. Checked: an instance
that reads every parameter after each of a series of sets reads exactly (IEEE bytes) what a
fresh instance given the same sets reads, in initialization mode and after
fmi2ExitInitializationMode. (That the reads evaluate nothing is counted in
tests/effective_cache.rs; the cost is in docs/performance.md section 6.)
"""
from __future__ import annotations

from conftest import snapshot

# each changes a value in use: the estimate on, particulars, a user's coefficient, the motor's
# rating (the force base), the preset (the user's beam kept: C_B out of range, no estimate),
# KVLCC2's beam back, the estimate off
SETS = [
    ("hull.estimate", True),
    ("ship.B", 14.0),
    ("hull.C65", 0.123),
    ("mmg.m_y", 0.2),
    ("propulsionMotor.P_rated", 2.0e6),
    ("vessel.preset", 1),
    ("ship.B", 58.0),
    ("ship.v0", 7.0),
    ("hull.estimate", False),
]


def in_initialization(new_sim, name, sets):
    sim = new_sim(name)
    sim.slave.setupExperiment(startTime=0.0)
    sim.slave.enterInitializationMode()
    for n, x in sets:
        sim.set(n, x)
    return sim


def parameters(sim) -> bytes:
    """Every parameter and calculated parameter, exactly (the outputs would need a plant, which
    refuses the parameters at some of the sets)."""
    return snapshot(sim.slave, sim.vars, ("parameter", "calculatedParameter"))


def effective(sim) -> list[float]:
    names = sorted(n for n in sim.vars if n.startswith("effective."))
    assert len(names) == 38
    return sim.slave.getReal([sim.vr(n) for n in names])


def test_every_read_after_a_set_matches_a_fresh_instance(new_sim):
    reader = in_initialization(new_sim, "reader", [])
    before = effective(reader)
    for k, (name, value) in enumerate(SETS):
        reader.set(name, value)
        fresh = in_initialization(new_sim, f"fresh{k}", SETS[: k + 1])
        assert parameters(reader) == parameters(fresh), f"after setting {name} = {value}"
        now = effective(reader)
        assert now != before, f"setting {name} changed no effective.*"
        before = now
    for sim in (reader, fresh):
        sim.slave.exitInitializationMode()
    assert reader.everything() == fresh.everything()
