"""scripts/identify (docs/mmg.md section 8): hull identification from recorded maneuvers, validated
on synthetic trials made by the FMU from KVLCC2's captive coefficients (vessel.preset = 1) with
seeded measurement noise. Fitted on the starboard 35 deg turn and the 10/10 zig-zag from the
estimate (hull.estimate = true) of the six default free coefficients; the other fourteen hull
coefficients are the preset's. Held out: the 20/20 zig-zag and the port 35 deg turn.

Bounds (stated before the fit, docs/mmg.md section 8): every fitted coefficient within twice its
95 % half-width of the captive value, each half-width under 5 % of the captive value; the held-out
advance and tactical diameter within 5 %, the overshoots within 1 deg of the measured (noisy)
records. The start (the estimate) misses the same held-out figures by more than these bounds,
so the checks can fail.
"""
from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import package_env
from electricship import identify as ident
from electricship import trial_csv

ROOT = Path(__file__).resolve().parents[2]
# KVLCC2's captive values (Yasukawa & Yoshimura 2015, the preset; scripts/published_hulls.py)
CAPTIVE = {"mmg.Y_v": -0.315, "mmg.Y_r": 0.083, "mmg.N_v": -0.137, "mmg.N_r": -0.049, "mmg.Y_vvv": -1.607,
           "mmg.N_vvr": -0.294}
FIT = ("turning_35_starboard", "zigzag_10_starboard")
HELD = ("zigzag_20_starboard", "turning_35_port")


def identify(fmu_path, *args, check=True):
    env = dict(package_env(), ELECTRIC_SHIP_FMU=str(fmu_path))
    p = subprocess.run([sys.executable, "-m", "electricship.identify", *map(str, args)], capture_output=True,
                       text=True, env=env, cwd=ROOT, timeout=300)
    if check:
        assert p.returncode == 0, p.stderr
    return p


@pytest.fixture(scope="module")
def trial(fmu_path, tmp_path_factory):
    d = tmp_path_factory.mktemp("trial")
    identify(fmu_path, "--make-synthetic", d)
    return d


@pytest.fixture(scope="module")
def fitted(fmu_path, trial):
    p = identify(fmu_path, "--vessel", "kvlcc2", "--json", *(trial / f"{n}.csv" for n in FIT),
                 "--validate", *(trial / f"{n}.csv" for n in HELD))
    return json.loads(p.stdout)


def test_synthetic_trial_files_are_in_the_documented_form(trial):
    head = (trial / "zigzag_10_starboard.csv").read_text().splitlines()
    header = next(ln for ln in head if not ln.startswith("#"))
    assert header.split(",")[:2] == ["time [s]", "rudder.angle_set [deg]"]
    assert "ship.psi [deg]" in header and "ship.r [deg/s]" in header
    assert sorted(p.stem for p in trial.glob("*.csv")) == sorted(FIT + HELD)


def test_coefficients_come_back_within_their_intervals(fitted):
    assert fitted["free"] == list(CAPTIVE)
    assert 0.9 < fitted["residual_variance"] < 1.1, "the residuals are not the noise alone"
    for name, true in CAPTIVE.items():
        c = fitted["coefficients"][name]
        assert abs(c["start"] - true) > 4 * c["ci95"], f"{name}: the start is already the captive value"
        assert c["ci95"] < 0.05 * abs(true), f"{name}: interval {c['ci95']:.3g} too wide"
        assert abs(c["fitted"] - true) <= 2 * c["ci95"], (
            f"{name}: fitted {c['fitted']:.5g}, captive {true}, 95 % half-width {c['ci95']:.3g}")
    corr = fitted["correlation"]
    assert all(abs(corr[i][i] - 1.0) < 1e-9 for i in range(len(corr)))


def test_held_out_maneuvers_are_predicted(fitted):
    val = fitted["validation"]
    turn, zz = val["turning_35_port"], val["zigzag_20_starboard"]
    assert turn["measured"]["maneuver"] == "turning" and turn["measured"]["side"] == "port"
    assert zz["measured"]["maneuver"] == "zigzag" and zz["measured"]["check_deg"] == 20
    for k in ("advance_pct", "tactical_diameter_pct"):
        assert abs(turn["error"][k]) < 5.0, (k, turn)
    for k in ("overshoot1_deg", "overshoot2_deg"):
        assert abs(zz["error"][k]) < 1.0, (k, zz)
    # from the estimate the same predictions miss (so these bounds discriminate)
    assert abs(turn["error_start"]["tactical_diameter_pct"]) > 5.0
    assert abs(zz["error_start"]["overshoot1_deg"]) > 1.0


def test_fit_residuals_are_the_noise(fitted):
    for rec in FIT:
        rms = fitted["rms"][rec]
        assert math.degrees(rms["ship.psi"]) < 0.15 and rms["ship.x"] < 1.5, rms
        assert math.degrees(fitted["rms_start"][rec]["ship.psi"]) > 1.0


H = "time,rudder.angle_set,propulsion[1].alpha_set,"
BAD = [
    ("ship.u,time,rudder.angle_set,ship.psi\n", "first column must be time"),
    ("time,propulsion[1].alpha_set,ship.psi [deg]\n", "no steering command"),
    ("time,rudder.angle_set,ship.psi [deg]\n", "no telegraph"),
    (H + "ship.x\n", "no heading"),
    (H + "ship.psi [grad]\n", "column 'ship.psi': unit [grad]"),
    (H + "ship.heading\n", "'ship.heading' is neither time"),
    (H + "ship.psi,ship.psi\n", "'ship.psi' appears twice"),
    (H + "ship.psi\n0,0,1,0\n1,0,1,x\n2,0,1,0\n", "column 'ship.psi': 'x' is not a number"),
    (H + "ship.psi\n0,0,1,0\n1,0,1,nan\n2,0,1,0\n", "sample 2, column 'ship.psi': not a finite number"),
    (H + "ship.psi\n0,0,1,0\n0,0,1,0\n2,0,1,0\n", "column 'time': sample 2"),
    (H + "ship.psi\n0,0,1,0\n1,0\n2,0,1,0\n", "2 values for 4 columns"),
    (H + "ship.psi\n0,0,1,0\n1,0,1,0\n", "2 samples; at least 3"),
]


@pytest.mark.parametrize("text,message", BAD)
def test_bad_files_are_refused_naming_the_column(fmu_path, tmp_path, text, message):
    f = tmp_path / "bad.csv"
    f.write_text(text)
    p = identify(fmu_path, f, check=False)
    assert p.returncode == 2 and message in p.stderr, p.stderr
    assert "Traceback" not in p.stderr


def test_units_in_brackets_are_converted(tmp_path):
    f = tmp_path / "units.csv"
    f.write_text("# a comment\ntime [s],rudder.angle_set [deg],propulsion[2].alpha_set,ship.r [deg/s],ship.u [kn]\n"
                 "0,0,1,0,10\n1,35,1,1,10\n2,35,1,2,10\n")
    rec = trial_csv.read(str(f))
    assert rec.commands["rudder.angle_set"][1] == pytest.approx(35 * math.pi / 180)
    assert rec.measured["ship.r"][2] == pytest.approx(2 * math.pi / 180)
    assert rec.measured["ship.u"][0] == pytest.approx(10 * 1852 / 3600)


def test_readme_and_docs_command_lines_parse():
    """Every `scripts/identify ...` line of the README's and docs/mmg.md's code blocks is one its
    parser takes (SystemExit 2 if not)."""
    import shlex

    found = 0
    for doc in (ROOT / "README.md", ROOT / "docs" / "mmg.md"):
        text = doc.read_text().replace("\\\n", " ")
        for line in text.splitlines():
            if line.startswith("scripts/identify "):
                ident.parser().parse_args(shlex.split(line)[1:])
                found += 1
    assert found >= 4


def test_a_free_coefficient_of_the_other_hull_is_refused(fmu_path, trial):
    """The example vessel has the paper hull: mmg.N_r moves nothing, and the fit says so instead
    of reporting a zero-width interval."""
    p = identify(fmu_path, "--vessel", "example", "--free", "mmg.N_r", "--max-iter", "1",
                 trial / "turning_35_starboard.csv", check=False)
    assert p.returncode == 2 and "--free mmg.N_r: changing it changes no simulated sample" in p.stderr, p.stderr


def test_a_vessel_file_is_the_ship_its_preset_is(fmu_path, trial, tmp_path):
    """--vessel vessels/kvlcc2.ssv (every parameter of KVLCC2 from its vessel file) makes the same
    synthetic trial as --vessel kvlcc2 (vessel.preset = 1): the same samples, line for line."""
    identify(fmu_path, "--make-synthetic", tmp_path, "--vessel", ROOT / "vessels" / "kvlcc2.ssv")
    for name in ("turning_35_starboard", "zigzag_10_starboard"):
        def rows(path):
            return [ln for ln in path.read_text().splitlines() if not ln.startswith("#")]
        assert rows(tmp_path / f"{name}.csv") == rows(trial / f"{name}.csv"), name


def test_a_bad_vessel_file_is_refused_naming_the_problem(fmu_path, tmp_path):
    bad = tmp_path / "myship.ssv"
    text = (ROOT / "vessels" / "kvlcc2.ssv").read_text()
    bad.write_text(text.replace('name="ship.L"', 'name="ship.Length"', 1))
    p = identify(fmu_path, "--make-synthetic", tmp_path / "out", "--vessel", bad, check=False)
    assert p.returncode == 2, p.stderr
    assert "myship.ssv" in p.stderr and "ship.Length: unknown parameter" in p.stderr, p.stderr
    p = identify(fmu_path, "--make-synthetic", tmp_path / "out", "--vessel", "tanker", check=False)
    assert p.returncode == 2 and "neither a preset" in p.stderr, p.stderr
