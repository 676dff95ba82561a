"""The extremes since maneuver.start (docs/model.md §16b) are tracked inside the FMU at every accepted
step and located event, so the electrical report built on them does not depend on the communication
step: the paper's maneuver (two sets, K_TR = 0.15) to T = 20, sampled every 0.5 s and every 0.05 s."""
from __future__ import annotations

import re

import numpy as np
import pytest

from electricship import scenarios as S  # noqa: E402

import fmpy  # noqa: E402  (a missing fmpy is an error, never a silent skip)

COARSE, FINE = 0.5, 0.05
# The two runs' accepted steps differ (a step ends on every communication point), so a peak is
# sampled at slightly different instants: within 1e-3 of each other. The outputs sampled every
# 0.5 s miss the thruster's starting-current peak by about 3 % (below).
RTOL = 1e-3


@pytest.fixture(scope="module")
def runs(fmu_path):
    sc = S.paper_maneuver(2)
    sc.stop = S.t_of_T(20.0)
    md = fmpy.read_model_description(str(fmu_path))
    return {dt: S.run(sc, str(fmu_path), interval=dt) for dt in (COARSE, FINE)}, md, sc


def test_extremes_do_not_depend_on_the_communication_step(runs):
    res, _, sc = runs
    c, f = res[COARSE][-1], res[FINE][-1]
    t15 = S.t_of_T(15.0)
    assert abs(float(c["maneuver.t_start"]) - t15) < 1e-6 and float(f["maneuver.t_start"]) == float(c["maneuver.t_start"])
    for n in S.EXTREMES[1:]:
        a, b = float(c[n]), float(f[n])
        assert abs(a - b) <= RTOL * max(abs(b), 1e-12), (n, a, b)
    # the thruster really started, and the coarse samples alone would have missed its peak
    i_thr = float(f["bowThruster.I_max_pu"])
    assert i_thr > 2.0
    assert np.max(res[COARSE]["bowThruster.I_pu"]) < (1 - 10 * RTOL) * i_thr
    # the tracked extreme is never below what the host sees at its own samples after maneuver.start
    for dt in (COARSE, FINE):
        r = res[dt]
        after = r["time"] >= t15
        assert np.max(r["bowThruster.I_pu"][after]) <= float(r[-1]["bowThruster.I_max_pu"]) + 1e-12
        assert np.min(r["bus.U_pu"][after]) >= float(r[-1]["bus.U_min_pu"]) - 1e-12


def test_before_maneuver_start_the_extremes_read_zero(runs):
    res, _, _ = runs
    r = res[FINE]
    before = r[r["time"] < S.t_of_T(15.0) - 1e-6]
    assert len(before) > 10
    assert np.all(before["maneuver.t_start"] == -1.0)
    assert np.all(before["bowThruster.I_max_pu"] == 0.0) and np.all(before["bus.U_min_pu"] == 0.0)


NUMBER = re.compile(r"-?\d+\.(\d+)|-?\d+")


def test_the_electrical_report_does_not_depend_on_the_communication_step(runs):
    res, md, sc = runs
    lines = {dt: S.electrical_report(r, md, sc.starts) for dt, r in res.items()}
    assert len(lines[COARSE]) == len(lines[FINE])
    for lc, lf in zip(lines[COARSE], lines[FINE]):
        assert NUMBER.sub("#", lc) == NUMBER.sub("#", lf), (lc, lf)
        for mc, mf in zip(NUMBER.finditer(lc), NUMBER.finditer(lf)):
            a, b = float(mc.group(0)), float(mf.group(0))
            last_digit = 10.0 ** -len(mf.group(1) or "")
            # equal up to the accuracy of the extremes, and one unit of the last printed digit
            assert abs(a - b) <= RTOL * abs(b) + last_digit, (lc, lf)
