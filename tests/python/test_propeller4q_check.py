"""The four-quadrant propeller's Fourier set (src/model/hydro/propeller4q.rs) against an independent
source in the first quadrant (electricship.propeller4q_check, docs/model.md §10.1): the Wageningen
B-series polynomials of Oosterveld & van Oossanen (1975) identify it as a B4-70 at P/D = 1.0 and
agree with it within the figures docs/model.md quotes (K_T 0.0141, K_Q 0.00094 at most over
J = 0 ... 0.9, bounded here at 0.015 and 0.001)."""

from __future__ import annotations

import json
import subprocess
import sys

from conftest import package_env


def test_the_fourier_set_is_a_b4_70_at_pitch_ratio_1_in_the_first_quadrant():
    proc = subprocess.run([sys.executable, "-m", "electricship.propeller4q_check", "--json"], env=package_env(),
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    r = json.loads(proc.stdout)
    assert r["best_fit"]["P_D"] == 1.0 and r["best_fit"]["AE_A0"] == 0.7, r["best_fit"]
    assert r["max_dKT_B4_70_PD1"] < 0.015 and r["max_dKQ_B4_70_PD1"] < 0.001, r
    assert 1.0 < r["J_KT_zero"] < 1.1 and 1.0 < r["J_KT_zero_B4_70_PD1"] < 1.1
