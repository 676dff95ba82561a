"""Cross-check of the FMU against an independent peer of the generator-set equations
(tests/python/peer_genset.py, scipy solve_ivp) under a hotel load step. The speeds side by
side are a benchmark, not a test: scripts/electricship/bench_peer.py (docs/performance.md)."""
from __future__ import annotations

import numpy as np
import pytest

from conftest import ALPHA
from peer_genset import GensetPeer

T_STEP, T_END, H = 1.0, 20.0, 0.1
SCALE0, SCALE1 = 1.0, 2.0
NAMES = ["genset[1].omega_pu", "bus.U_pu", "genset[1].rack_pu", "genset[1].E_fd_pu"]


def fmu_run(new_sim, method):
    sim = new_sim(f"peer{method}")
    sim.initialize(values={ALPHA[0]: 0.0, ALPHA[1]: 0.0, "plant.hotel_scale": SCALE0, "solver.method": method,
                           "solver.rtol": 1e-9, "solver.atol": 1e-11})
    rows = [[sim.get(n) for n in NAMES]]
    for k in range(1, round(T_END / H) + 1):
        if abs((k - 1) * H - T_STEP) < 1e-9:
            sim.set("plant.hotel_scale", SCALE1)
        sim.slave.doStep((k - 1) * H, H)
        rows.append([sim.get(n) for n in NAMES])
    return np.array(rows), int(sim.get("plant.n_online"))


@pytest.mark.parametrize("method", [0, 1])
def test_genset_under_a_hotel_step_agrees_with_the_scipy_peer(new_sim, md, method):
    start = {v.name: v.start for v in md.modelVariables if v.start is not None}
    fmu, n_on = fmu_run(new_sim, method)
    peer = GensetPeer(start, n_on)
    t_eval = np.round(np.arange(0, round(T_END / H) + 1) * H, 12)
    t, y, _ = peer.simulate(t_eval, T_STEP, SCALE0, SCALE1)
    assert np.allclose(t, t_eval)
    scale = np.where(t < T_STEP, SCALE0, SCALE1)
    scale[np.isclose(t, T_STEP)] = SCALE0
    ref = np.column_stack(peer.outputs(y, scale))
    assert np.max(np.abs(ref[:, 2] - ref[0, 2])) > 0.05  # the step really loads the sets
    for k, name in enumerate(NAMES):
        rel = np.max(np.abs(fmu[:, k] - ref[:, k])) / np.max(np.abs(ref[:, k]))
        print(f"{name}: max |FMU − peer| / max|peer| = {rel:.2e}")
        assert rel < 1e-6, (name, rel)
