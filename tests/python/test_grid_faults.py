"""Faults of an external grid are physics, not call errors (docs/grid-coupling.md §4): values
outside the plant's working range (over-voltage, a frequency outside 0.8…1.2 pu) are accepted,
count as a loss of supply for the drives and are logged as a warning; a coupled run with
ShoreBus (tests/python/grid_models/shore_fmu.py) rides through a 0.3 pu dip of 150 ms, a
frequency excursion to 0.75 pu and a loss of supply. The grid-model fixtures and the helpers
are those of test_grid_coupling.py; the refused values (NaN, ±∞, negative) are tested there.
"""

from __future__ import annotations

import numpy as np
import pytest

from conftest import ALPHA, ERROR, OK, WARNING, LogRecorder, status_of
from test_grid_coupling import HD, P_HOTEL, grid_fmus, grid_models, init_grid, new_grid, ship  # noqa: F401 (fixtures)


def do_step(sim, t, h):
    """fmi2DoStep through fmpy's raw wrapper, which returns the status (fmpy's doStep drops
    it; fmpy raises above fmi2Warning)."""
    return sim.slave.fmi2DoStep(sim.slave.component, t, h, 1)


@pytest.mark.parametrize("name, value, reason", [
    ("grid.U_pu", 1.6, "over-voltage beyond the working range"),
    ("grid.U_pu", 4.0, "over-voltage beyond the working range"),
    ("grid.f_pu", 0.5, "under-frequency beyond the working range"),
    ("grid.f_pu", 0.0, "under-frequency beyond the working range"),
    ("grid.f_pu", 1.25, "over-frequency beyond the working range"),
])
def test_supply_outside_the_working_range_is_a_fault_not_an_error(new_sim, name, value, reason):
    """Formerly refused with fmi2Error (declared min/max): now accepted; the supply counts as
    lost (drives blocked, thruster starter dropped out), the step that first holds it returns
    fmi2Warning with a logStatusWarning line, and the run goes on and recovers."""
    log = LogRecorder()
    sim = ship(new_sim, True, callbacks=log.callbacks)
    sim.set(ALPHA[0], 0.5)
    sim.set(ALPHA[1], 0.5)
    sim.advance_to(5.0, 0.1)
    assert status_of(sim.slave.setReal, [sim.vr(name)], [value]) == OK
    assert sim.get(name) == value
    assert sim.get("grid.supply_lost") and sim.get("pms.blackout")
    assert sim.get("propulsion[1].M_pu") == 0.0
    # the hotel impedance stays on at the voltage given (not clamped)
    u = sim.get("grid.U_pu")
    assert sim.get("grid.P") == pytest.approx(P_HOTEL * u * u, rel=1e-12)
    assert sim.get("bus.f") == pytest.approx(50.0 * sim.get("grid.f_pu"), rel=1e-12)
    assert do_step(sim, 5.0, 0.1) == WARNING
    warnings = [r[3] for r in log.with_status(WARNING)]
    assert len(warnings) == 1 and reason in warnings[0], warnings
    assert f"{name} = {value:g}" in warnings[0], warnings
    assert do_step(sim, 5.1, 0.1) == OK   # logged once, at the change
    sim.set(name, 1.0)
    assert not sim.get("grid.supply_lost")
    assert do_step(sim, 5.2, 0.1) == OK
    sim.time = 5.3
    sim.advance_to(8.0, 0.1)
    assert sim.get("propulsion[1].M_pu") > 0.0
    assert not log.with_status(ERROR)


K_FAULT = (1500, 1800, 2100)   # 0.3 pu dip at 15 s, frequency excursion at 18 s, loss at 21 s
N_FAULT = (15, 50, 100)        # 150 ms, 0.5 s, 1 s (steps of HD = 0.01 s)


def test_coupled_run_rides_through_a_dip_a_frequency_excursion_and_a_loss(new_sim, new_grid):
    """ShoreBus drives the ship (half speed ahead) through a 0.3 pu dip of 150 ms, a
    frequency excursion to 0.75 pu for 0.5 s and a loss of supply (U = 0) for 1 s. Each is a
    loss of supply for the drives (blocked, flying restart on the return); the instance
    carries on: no fmi2Error, the one out-of-range value a warning, the drives back after
    each return without a current surge."""
    log = LogRecorder()
    sim = ship(new_sim, True, name="faulted", callbacks=log.callbacks, logging_on=True)
    grid = new_grid("ShoreBus")
    (k1, k2, k3), (n1, n2, n3) = K_FAULT, N_FAULT
    init_grid(grid, sim, dip_depth=0.7, dip_start=k1 * HD, dip_duration=n1 * HD,
              f_exc=0.75, f_exc_start=k2 * HD, f_exc_duration=n2 * HD,
              loss_start=k3 * HD, loss_duration=n3 * HD)
    names = ["grid.U_pu", "grid.f_pu", "bus.f", "grid.P", "propulsion[1].M_pu",
             "propulsion[1].I_pu"]
    vrs = [sim.vr(x) for x in names]
    n = 2600
    rows, status = [], []
    sim.set(ALPHA[0], 0.5)
    sim.set(ALPHA[1], 0.5)
    for k in range(n + 1):
        sim.slave.setReal([sim.vr("grid.f_pu")], grid.slave.getReal([grid.vr("f_pu")]))
        grid.slave.setReal([grid.vr("G"), grid.vr("B")], sim.slave.getReal([sim.vr("grid.G"), sim.vr("grid.B")]))
        sim.slave.setReal([sim.vr("grid.U_pu")], grid.slave.getReal([grid.vr("U_pu")]))
        rows.append(sim.slave.getReal(vrs) + [float(sim.get("grid.supply_lost"))])
        if k < n:
            status.append(do_step(sim, k * HD, HD))
            grid.slave.doStep(k * HD, HD)
    r = np.array(rows)
    col = {x: i for i, x in enumerate(names)}
    lost = r[:, -1] == 1.0
    m, i_m, p = r[:, col["propulsion[1].M_pu"]], r[:, col["propulsion[1].I_pu"]], r[:, col["grid.P"]]
    for k, d, u, f in [(k1, n1, 0.3, 1.0), (k2, n2, 1.0, 0.75), (k3, n3, 0.0, 1.0)]:
        assert np.all(lost[k:k + d]) and not lost[k - 1] and not lost[k + d], k
        assert np.all(m[k:k + d] == 0.0) and np.all(i_m[k:k + d] == 0.0), k
        # the values flow into the physics as given: the hotel impedance draws P U²
        assert r[k, col["grid.U_pu"]] == pytest.approx(u, abs=1e-12)
        assert r[k, col["bus.f"]] == pytest.approx(50.0 * f, abs=1e-9)
        assert p[k:k + d] == pytest.approx(P_HOTEL * u * u, rel=1e-12, abs=1e-9)
        assert m[k + d] > 0.0, k                      # picked up again at the return
    # no current surge on any return: at most the drive's current limit (1.2 pu, 5 % band)
    print(f"largest current after the first fault {i_m[k1:].max():.4f} pu; "
          f"torque at the end {m[-1]:.4f} pu (before the faults {m[k1 - 1]:.4f} pu)")
    assert i_m[k1:].max() <= 1.2 * 1.05
    assert m[-1] > 0.5 * m[k1 - 1]
    # statuses: all fmi2OK but the step that first held 0.75 pu, a warning
    assert status[k2] == WARNING
    assert all(s == OK for j, s in enumerate(status) if j != k2), [j for j, s in enumerate(status) if s != OK]
    assert not log.with_status(ERROR)
    warnings = [x[3] for x in log.with_status(WARNING)]
    assert len(warnings) == 1 and "under-frequency beyond the working range" in warnings[0], warnings
    assert "grid.f_pu = 0.75" in warnings[0]
    events = [x[3] for x in log.records if "external supply" in x[3]]
    print("\n".join(events))
    assert len(events) == 6, events
    assert "lost: grid.U_pu = 0.3" in events[0]   # 1 - 0.7 = 0.30000000000000004 from ShoreBus
    assert "lost: grid.U_pu = 0 < grid.U_min = 0.65" in events[4]
    assert all("restored" in e for e in events[1::2])
