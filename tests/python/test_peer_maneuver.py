"""Cross-check of the FMU against an independent peer of the paper's whole maneuver
(tests/python/peer_maneuver.py, scipy solve_ivp): T = 0…15 straight at alpha_set = 0.3, then
the bow thruster started at full pitch (gamma_set = pitch_set = 1) to T = 40, at K_TR = 0.15
(the paper's Fig. 6 case). Both sides at tight tolerances; the track, heading, ship velocities,
propulsion and thruster motor speed and torque, the thruster's side force, bus voltage and
frequency are compared every second (every 0.1 s over the thruster's start). The speeds side
by side are a benchmark, not a test: scripts/electricship/bench_peer.py (docs/performance.md)."""
from __future__ import annotations

import numpy as np
import pytest

from conftest import ALPHA
from peer_maneuver import ManeuverPeer

ALPHA_SET, K_TR, T_START, T_END = 0.3, 0.15, 146.0, 389.0
NAMES = ["ship.x", "ship.y", "ship.psi", "ship.u", "ship.v", "propulsion[1].omega_pu", "propulsion[1].M_pu",
         "bus.U_pu", "bus.f", "bowThruster.omega_pu", "bowThruster.M_pu", "bowThruster.side_force"]


def grid():
    """Communication points: 1 s, and 0.1 s over the thruster's start (146…166 s)."""
    fine = np.round(np.arange(T_START, T_START + 20, 0.1), 9)
    return np.unique(np.concatenate([np.arange(0, T_START), fine, np.arange(T_START + 20, T_END + 0.5)]))


def fmu_run(new_sim, method, t):
    sim = new_sim(f"peerman{method}")
    sim.initialize(values={ALPHA[0]: ALPHA_SET, ALPHA[1]: ALPHA_SET, "plant.K_TR": K_TR, "solver.method": method,
                           "solver.rtol": 1e-9, "solver.atol": 1e-11})
    rows, pms = [[sim.get(n) for n in NAMES]], False
    for a, b in zip(t[:-1], t[1:]):
        if a == T_START:
            sim.set("bowThruster.gamma_set", 1.0)
            sim.set("bowThruster.pitch_set", 1.0)
        sim.slave.doStep(a, b - a)
        rows.append([sim.get(n) for n in NAMES])
        pms |= bool(sim.get("pms.limiting")) or bool(sim.get("pms.thruster_blocked"))
    return np.array(rows), pms, int(sim.get("plant.n_online"))


@pytest.mark.parametrize("method", [0, 1])
def test_paper_maneuver_agrees_with_the_scipy_peer(new_sim, md, method):
    start = {v.name: v.start for v in md.modelVariables if v.start is not None}
    t = grid()
    fmu, pms, n_on = fmu_run(new_sim, method, t)
    assert not pms  # the PMS, which the peer does not model, never acts
    peer = ManeuverPeer(start, n_on, ALPHA_SET, K_TR)
    t_peer, y, switches = peer.simulate(t, T_START)
    assert np.allclose(t_peer, t) and len(switches) == 1  # the interlock released once
    ref = peer.outputs(y, NAMES)
    assert ref[-1, 2] > 2.5 and np.max(np.abs(ref[:, 1])) > 100  # the ship really turned (rad, m)
    for k, name in enumerate(NAMES):
        rel = np.max(np.abs(fmu[:, k] - ref[:, k])) / np.max(np.abs(ref[:, k]))
        print(f"{name}: max |FMU − peer| / max|peer| = {rel:.2e}")
        assert rel < 1e-5, (name, rel)
