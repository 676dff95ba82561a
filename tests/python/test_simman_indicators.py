"""scripts/electricship/simman_indicators.py on synthetic SIMMAN 2008 files whose indicators are known in closed
form (no FMU): a straight run, then a circle of radius R (advance = transfer = R, tactical
diameter = 2 R from the rudder execute; the advance from the record's start adds the straight
run), and a zig-zag whose heading swings +-25 deg about a course 1 deg off heading 0 (overshoots
from heading 0 differ from those from the execute by that degree). The SIMMAN signs: rudder +
to port, heading + to starboard."""
from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest

from conftest import package_env


from electricship import simman_indicators as si  # noqa: E402

U, R, T_EXEC = 8.0, 500.0, 5.0


def write_marin(path, t, x, y, psi_deg, delta_deg, rpm=91.7):
    rows = np.column_stack([t, x, y, 0 * t, psi_deg, U + 0 * t, 0 * t, 0 * t, 0 * t, delta_deg, rpm + 0 * t])
    with open(path, "w", encoding="cp1252") as fh:
        fh.write("MARIN(Maritime Research Institute Netherlands)\nsynthetic\n")
        np.savetxt(fh, rows, delimiter="\t", fmt="%.6e")


def circle(side: float):
    """side = +1: a turn to starboard (rudder negative in SIMMAN's sign)."""
    t = np.arange(0.0, 600.0, 0.1)
    tau = np.clip(t - T_EXEC, 0.0, None)
    a = U * tau / R
    x = U * np.minimum(t, T_EXEC) + R * np.sin(a)
    y = side * R * (1 - np.cos(a))
    delta = np.where(t < T_EXEC, -1.0, -side * 35.0)
    return t, x, y, np.degrees(side * a), delta


@pytest.mark.parametrize("side", (1.0, -1.0))
def test_a_circle_gives_its_radius(tmp_path, side):
    path = tmp_path / "tc.dat"
    write_marin(path, *circle(side))
    ind = si.indicators(si.load(str(path)))
    assert ind["maneuver"] == "turning" and ind["first_side"] == ("starboard" if side > 0 else "port")
    assert ind["execute_s"] == pytest.approx(T_EXEC)
    L = 320.0
    assert ind["advance_L"] == pytest.approx(R / L, rel=1e-4)
    assert ind["transfer_L"] == pytest.approx(R / L, rel=1e-4)
    assert ind["tactical_diameter_L"] == pytest.approx(2 * R / L, rel=1e-4)
    assert ind["advance_from_record_start_L"] == pytest.approx((R + U * T_EXEC) / L, rel=1e-4)


def test_zigzag_overshoots_from_heading_zero_and_from_the_execute(tmp_path):
    t = np.arange(0.0, 400.0, 0.1)
    tau = np.clip(t - T_EXEC, 0.0, None)
    psi = 1.0 + 25.0 * np.sin(2 * math.pi * tau / 200.0)  # deg, the course 1 deg off heading 0
    delta = np.where(t < T_EXEC, 0.0, np.where(np.cos(2 * math.pi * tau / 200.0) > 0, -10.0, 10.0))
    path = tmp_path / "zz.dat"
    write_marin(path, t, U * t, 0 * t, psi, delta)
    rec = si.load(str(path))
    ind = si.indicators(rec)
    assert ind["first_side"] == "starboard" and ind["check_deg"] == 10.0
    assert ind["overshoot1_deg"] == pytest.approx(16.0, abs=1e-3)  # 1 + 25 - 10
    assert ind["overshoot2_deg"] == pytest.approx(14.0, abs=1e-3)  # 25 - 1 - 10
    at_exec = si.indicators(rec, from_execute=True)
    assert at_exec["overshoot1_deg"] == pytest.approx(15.0, abs=1e-3)
    assert at_exec["overshoot2_deg"] == pytest.approx(15.0, abs=1e-3)


def test_hsva_files_are_model_scale_and_other_files_are_refused(tmp_path):
    t = np.arange(0.0, 100.0, 0.05)
    tau = np.clip(t - 1.0, 0.0, None)
    a = 1.2 * tau / 5.0
    rows = np.column_stack([t, 1.2 * np.minimum(t, 1.0) + 5.0 * np.sin(a), 5.0 * (1 - np.cos(a)), np.degrees(a),
                            1.2 + 0 * t, 0 * t, 0 * t, 0 * t, np.where(t < 1.0, 0.0, -35.0), 10.23 + 0 * t, 0 * t, 0 * t])
    path = tmp_path / "hsva.dat"
    with open(path, "w", encoding="cp1252") as fh:
        fh.write(" HSVA, experimental data CPMC\n KVLCC2\n synthetic\n Time series of motions\n")
        np.savetxt(fh, rows, fmt="%.9f")
    ind = si.indicators(si.load(str(path)))
    assert ind["tactical_diameter_L"] == pytest.approx(10.0 / 7.0, rel=1e-3)
    assert ind["rpm_mean"] == pytest.approx(613.8)
    other = tmp_path / "other.dat"
    other.write_text("time x y\n0 0 0\n")
    with pytest.raises(si.FormatError):
        si.load(str(other))
    run = subprocess.run([sys.executable, "-m", "electricship.simman_indicators", str(other)], env=package_env(),
                         capture_output=True, text=True)
    assert run.returncode == 2 and "neither a MARIN nor an HSVA" in run.stderr
