"""Cross-check of the FMU against an independent peer of the propulsion complex in a straight
run (tests/python/peer_propulsion.py, scipy solve_ivp): the acceleration phase of the paper's
maneuver, T = 0…15 (146 s), both converters at alpha_set = 0.3, thrusters off. Both sides at
tight tolerances; the track, ship speed, motor speed and torque, bus voltage and frequency are
compared every second. The speeds side by side are a benchmark, not a test:
scripts/electricship/bench_peer.py (docs/performance.md)."""
from __future__ import annotations

import numpy as np
import pytest

from conftest import ALPHA
from peer_propulsion import StraightRunPeer

ALPHA_SET, H = 0.3, 1.0
NAMES = ["ship.x", "ship.u", "propulsion[1].omega_pu", "propulsion[1].M_pu", "bus.U_pu", "bus.f"]
IDLE = ["ship.y", "ship.psi", "ship.v", "ship.r", "propulsion[2].omega_pu"]


def t_end(start):
    return round(15 * float(start["ship.L"]) / float(start["ship.v0"]))  # T = 15 in whole seconds


def fmu_run(new_sim, method, n_steps):
    sim = new_sim(f"peerprop{method}")
    sim.initialize(values={ALPHA[0]: ALPHA_SET, ALPHA[1]: ALPHA_SET, "solver.method": method,
                           "solver.rtol": 1e-9, "solver.atol": 1e-11})
    rows, idle, limiting = [[sim.get(n) for n in NAMES]], [], False
    for k in range(n_steps):
        sim.slave.doStep(k * H, H)
        rows.append([sim.get(n) for n in NAMES])
        idle.append([sim.get(n) for n in IDLE])
        limiting |= bool(sim.get("pms.limiting"))
    return np.array(rows), np.array(idle), limiting, int(sim.get("plant.n_online"))


@pytest.mark.parametrize("method", [0, 1])
def test_straight_run_acceleration_agrees_with_the_scipy_peer(new_sim, md, method):
    start = {v.name: v.start for v in md.modelVariables if v.start is not None}
    n_steps = round(t_end(start) / H)
    fmu, idle, limiting, n_on = fmu_run(new_sim, method, n_steps)
    assert not limiting  # the PMS's power limit, which the peer does not model, never acts
    # symmetric run: sway, yaw and the second drive's difference stay at zero
    assert np.max(np.abs(idle[:, :4])) < 1e-12
    assert np.allclose(idle[:, 4], fmu[1:, 2], rtol=0, atol=1e-12)
    peer = StraightRunPeer(start, n_on, ALPHA_SET)
    sol = peer.simulate(np.arange(n_steps + 1) * H)
    ref = peer.outputs(sol.y, NAMES)
    assert ref[-1, 1] > 1.5 and ref[-1, 0] > 100  # the ship really got under way (m/s, m)
    for k, name in enumerate(NAMES):
        rel = np.max(np.abs(fmu[:, k] - ref[:, k])) / np.max(np.abs(ref[:, k]))
        print(f"{name}: max |FMU − peer| / max|peer| = {rel:.2e}")
        assert rel < 1e-5, (name, rel)
