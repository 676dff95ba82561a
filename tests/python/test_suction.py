"""The bow thruster's suction under way, through fmpy and the built FMU (docs/model.md §11.4).

The paper (Yarovenko, Chernikov, Schumylo, Zaritska, "Mathematical model of transient modes of
electric ships' propulsion complexes with thrusters", text of Fig. 3): "the negative effect of the
suction force is manifested at low speeds of movement - from 3 to 5 knots", the thrust at
30-40 % and the moment at most 50 % of the values at rest. The paper's own fits (19)-(21) allow:
side force 0.25 ... 0.44 of T_Th and moment <= 0.60 of T_Th h_h ((17), (18)) at 3, 4 and 5 kn, the
least moment between 3 and 5 kn; its direct fit (20) never goes below 0.58, so "<= 50 %" cannot be
met with it.

Each point: the example vessel runs straight at the speed (both pods' alpha_set, corrected once so
that the steady speed is the target within 0.05 kn), then the bow thruster is started with a fast
pitch servo; the ratios are read at the first output point at full pitch, while the course is
still straight. The ratios are the FMU's outputs: side_force / thrust and
yaw_moment / (thrust x_h L).
"""
from __future__ import annotations

import os

import numpy as np
import pytest

from electricship import maneuver  # noqa: E402
from electricship import trials  # noqa: E402

import fmpy  # noqa: E402  (a missing fmpy is an error, never a silent skip)

KN = 1852.0 / 3600.0
T_ON = 700.0  # s: the straight run has settled (speed steady within 1e-4 relative)
STOP = T_ON + 40.0  # the soft start (8 s ramp) and the pitch are done well before
OUT = ["ship.speed", "ship.psi", "bowThruster.pitch", "bowThruster.thrust", "bowThruster.side_force",
       "bowThruster.yaw_moment", "bowThruster.m_ratio"]
# a fast pitch servo, so that full pitch is reached before the ship has turned
FAST_PITCH = {"bowThruster.pitch_rate": 50.0, "bowThruster.pitch_tau": 0.02}


@pytest.fixture(scope="module")
def md():
    assert os.path.exists(trials.FMU), "build the FMU first: scripts/build-fmu"
    return fmpy.read_model_description(trials.FMU)


def table(alpha: float, pd: float) -> np.ndarray:
    rows = [(0.0, alpha, alpha, 0.0, 0.0, False), (T_ON, alpha, alpha, 0.0, 0.0, False),
            (T_ON, alpha, alpha, 1.0, pd, False), (STOP, alpha, alpha, 1.0, pd, False)]
    rest = tuple(v for _, _, v in trials.OTHER_INPUTS)
    dtype = ([("time", np.float64)] + [(n, np.float64) for n in trials.INPUT_NAMES[:-1]]
             + [(trials.INPUT_NAMES[-1], np.bool_)] + [(n, t) for n, t, _ in trials.OTHER_INPUTS])
    return np.array([r + rest for r in rows], dtype=dtype)


def point(md, v_kn: float) -> dict:
    """The suction ratios at v_kn, straight course, full pitch, read from the FMU's outputs."""
    v0 = maneuver.start_value(md, "ship.v0")
    pd = maneuver.start_value(md, "bowThruster.pd_max")
    alpha = v_kn * KN / v0
    for _ in range(2):  # the steady speed is nearly, not exactly, proportional to alpha
        r = trials.simulate(trials.FMU, table(alpha, pd), FAST_PITCH, OUT, STOP, 0.1)
        i_on = int(np.searchsorted(r["time"], T_ON - 1e-9))
        alpha *= v_kn * KN / r["ship.speed"][i_on]
    full = np.nonzero(r["bowThruster.pitch"] >= 0.999 * pd)[0]
    assert len(full), "the pitch never reached full pitch"
    i = int(full[0])
    x_h, length = maneuver.start_value(md, "bowThruster.x_h"), maneuver.start_value(md, "ship.L")
    t = r["bowThruster.thrust"][i]
    return {
        "v_kn": r["ship.speed"][i] / KN, "v_on_kn": r["ship.speed"][i_on] / KN,
        "dpsi_deg": np.degrees(abs(r["ship.psi"][i] - r["ship.psi"][i_on])), "m": r["bowThruster.m_ratio"][i],
        "force": r["bowThruster.side_force"][i] / t, "moment": r["bowThruster.yaw_moment"][i] / (t * x_h * length),
    }


@pytest.fixture(scope="module")
def points(md):
    res = {v: point(md, v) for v in (2.0, 3.0, 4.0, 5.0, 6.0)}
    for v, p in res.items():
        print(f"{v:.0f} kn: v = {p['v_kn']:.3f} kn, m = {p['m']:.3f}, side force {p['force']:.3f} T_Th, "
              f"moment {p['moment']:.3f} T_Th h_h, heading change {p['dpsi_deg']:.3f} deg")
    return res


def test_the_points_are_at_the_speed_and_on_a_straight_course(points):
    for v, p in points.items():
        assert abs(p["v_on_kn"] - v) < 0.05, p
        assert abs(p["v_kn"] - v) < 0.05, p
        assert p["dpsi_deg"] < 0.5, p


@pytest.mark.parametrize("v_kn", [3.0, 4.0, 5.0])
def test_paper_statement_at_3_4_5_knots(points, v_kn):
    p = points[v_kn]
    assert 0.25 <= p["force"] <= 0.44, p
    assert p["moment"] <= 0.60, p


def test_least_moment_lies_between_3_and_5_knots(points):
    inside = min(points[v]["moment"] for v in (3.0, 4.0, 5.0))
    assert points[2.0]["moment"] > inside and points[6.0]["moment"] > inside, points


def test_thrust_recovers_above_the_fits_range(md):
    """Above m = 1 the suction fades: at 15 kn (m = 1.51 > m_rec = 1.5) the side force is the
    thrust itself. The ship cannot make 15 kn on its pods (v0 = 13 kn), so the speed is reached by
    lowering the thruster's jet speed instead: m = v / v_s at 6 kn with the thrust at partial pitch."""
    v0 = maneuver.start_value(md, "ship.v0")
    r = trials.simulate(trials.FMU, table(6.0 * KN / v0, 0.2), FAST_PITCH, OUT, STOP, 0.1)
    i = int(np.nonzero(r["bowThruster.pitch"] >= 0.999 * 0.2)[0][0])
    m, ratio = r["bowThruster.m_ratio"][i], r["bowThruster.side_force"][i] / r["bowThruster.thrust"][i]
    assert m > maneuver.start_value(md, "bowThruster.m_rec"), m
    assert abs(ratio - 1.0) < 1e-12, (m, ratio)
