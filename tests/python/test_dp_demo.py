"""The OSP dp-ship demo with ElectricShip in the loop (examples/osp/dp-ship/, scripts/electricship/dp_cosim.py):
120 s of station keeping in libcosim, OSOM's position driven by the thrust ElectricShip delivers.

* the vessel holds its position: the largest distance from the reference over the 120 s stays
  below BOUND_M (the ideal-thruster demo's own largest error over the same 120 s is 1.5 m: the
  vessel is caught from OSOM's current during the first minute);
* ElectricShip delivers what ThMPC commands (both sets on the bus, no PMS limit): the pods'
  delivered thrust follows the command within 10 % of its mean over the last 60 s;
* the azimuths reach OSOM with OSOM's sign (ssc:LinearTransformation factor -1 applied by
  libcosim's SSP import): OSOM's input[j] = -propulsion[j].azimuth (one step behind);
* the bus stays up: no blackout, frequency within 2 % of 50 Hz;
* the energies the demo reports are the FMU's own (genset[k].E, ….E_in): they balance on the
  bus and agree with the host's trapezoid of its samples where the powers are smooth.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
from electricship import dp_cosim as d  # noqa: E402

T_END = 120.0
BOUND_M = 2.0


@pytest.fixture(scope="module")
def run(fmu_path):
    s = d.electric_system(fmu=str(fmu_path))
    r = s.run(d.Scenario(t_end=T_END, t_move=1e9), {**d.RECORD, "ship": d.ES_RECORD},
              sample=0.4, record_bool={"ship": d.ES_BOOL})
    r["osom.input"] = np.array(s.reals("osom", ["input[1]", "input[2]"]))
    r["ship.azimuth_end"] = np.array(s.reals("ship", ["propulsion[1].azimuth", "propulsion[2].azimuth"]))
    return r


def test_the_vessel_holds_its_position(run):
    e = np.hypot(run["osom.q[1]"] - run["ref.x_ref"], run["osom.q[2]"] - run["ref.y_ref"])
    assert run["t"][-1] == pytest.approx(T_END)
    assert np.max(e) < BOUND_M, f"largest position error {np.max(e):.2f} m"


def test_the_pods_deliver_the_commanded_thrust(run):
    late = run["t"] >= T_END - 60.0
    for c, dl in (("ta.F1c", "ship.propulsion[1].thrust"), ("ta.F2c", "ship.propulsion[2].thrust")):
        cmd, dv = run[c][late], run[dl][late]
        assert np.mean(np.abs(cmd)) > 5e3, "ThMPC commands thrust against the current"
        assert np.mean(np.abs(cmd - dv)) < 0.1 * np.mean(np.abs(cmd)), (c, np.mean(cmd), np.mean(dv))


def test_osom_gets_the_azimuths_with_its_sign(run):
    """OSOM's input holds the azimuth of the previous communication point (libcosim transfers
    before each step): equal to -azimuth within one step of the slewing gear (6 deg/s x 0.04 s)."""
    az = run["ship.azimuth_end"]
    assert np.min(np.abs(az)) > 0.1, "the pods are turned (ThMPC's toe-in/out)"
    np.testing.assert_allclose(run["osom.input"], -az, rtol=0, atol=np.radians(6.0) * d.STEP)


def test_the_bus_stays_up(run):
    assert not np.any(run["ship.pms.blackout"] > 0.5)
    assert np.all(np.abs(run["ship.bus.f"] - 50.0) < 1.0)


def test_the_energies_are_the_fmu_s_own(run):
    """genset[k].E and the thrusters' E_in (integrated inside the FMU, docs/model.md section
    16b.2, read by the demo at the end): over the quiet last 60 s (station keeping, no start
    transient) their increase is the host's trapezoid of its own 0.4 s samples of the powers
    within 1e-3; over the whole run the sets' energy is the loads' (thrusters and hotel) to
    1e-9, and it never decreases."""
    sets = run["ship.genset[1].E"] + run["ship.genset[2].E"]
    thr = sum(run[f"ship.{n}"] for n in d_names("E_in"))
    loads = thr + run["ship.hotel.E"]
    assert sets[-1] > 1e6 and thr[-1] > 1e5, (sets[-1], thr[-1])
    assert np.all(np.diff(sets) > 0.0)
    np.testing.assert_allclose(loads, sets, rtol=1e-9)
    late = run["t"] >= T_END - 60.0
    t = run["t"][late]
    p = (run["ship.genset[1].P"] + run["ship.genset[2].P"])[late]
    p_thr = sum(run[f"ship.{n}"] for n in d_names("P_in"))[late]
    assert sets[late][-1] - sets[late][0] == pytest.approx(np.trapezoid(p, t), rel=1e-3)
    assert thr[late][-1] - thr[late][0] == pytest.approx(np.trapezoid(p_thr, t), rel=1e-3)


def d_names(what):
    """The ES_RECORD names of the drives' and thrusters' `what` (E_in or P_in)."""
    return [n for n in d.ES_RECORD if n.endswith(f".{what}") and not n.startswith("hotel")]
