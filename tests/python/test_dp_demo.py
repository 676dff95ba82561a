"""The OSP dp-ship demo with ElectricShip in the loop (examples/osp/dp-ship/, scripts/dp_cosim.py):
120 s of station keeping in libcosim, OSOM's position driven by the thrust ElectricShip delivers.

* the vessel holds its position: the largest distance from the reference over the 120 s stays
  below BOUND_M (the ideal-thruster demo's own largest error over the same 120 s is 1.5 m: the
  vessel is caught from OSOM's current during the first minute);
* ElectricShip delivers what ThMPC commands (both sets on the bus, no PMS limit): the pods'
  delivered thrust follows the command within 10 % of its mean over the last 60 s;
* the azimuths reach OSOM with OSOM's sign (ssc:LinearTransformation factor -1 applied by
  libcosim's SSP import): OSOM's input[j] = -propulsion[j].azimuth (one step behind);
* the bus stays up: no blackout, frequency within 2 % of 50 Hz.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))
import dp_cosim as d  # noqa: E402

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
