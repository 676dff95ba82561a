"""The main job (scripts/electricship/maneuver.py) end to end: the indicator table with the tactical diameter from
the continued run, and the two figures."""
from __future__ import annotations

import os

from electricship import maneuver  # noqa: E402

import fmpy  # noqa: E402  (a missing fmpy is an error, never a silent skip)


def test_tactical_diameter_from_the_continued_run_and_both_figures(fmu_path, tmp_path, capsys):
    fmu = str(fmu_path)
    assert maneuver.main(["--ktr", "0.15", "0.2", "--out", str(tmp_path), "--fmu", fmu]) == 0
    text = capsys.readouterr().out
    rows = {line.split()[0]: line.split() for line in text.splitlines() if line.strip().startswith(("0.15", "0.20"))}
    # K_TR = 0.15 turns 180 deg only just after T = 40: the table has its tactical diameter all the same
    assert "continued to T = 65 for the tactical diameter" in text
    tactical = float(rows["0.15"][4])  # K_TR, thruster kW, D_C, tactical, advance, transfer
    # ... and it is the one the FMU measures itself (maneuver.tactical_diameter, at accepted steps)
    md = fmpy.read_model_description(fmu)
    length = maneuver.start_value(md, "ship.L")
    res, _, _ = maneuver.run(fmu, 0.15, stop_T=65.0)
    assert abs(float(res["maneuver.tactical_diameter"][-1]) / length - tactical) < 0.01, tactical
    # D_C is that of the paper's run (the window 30 <= T <= 40), the calibrated 4.0 L
    assert abs(float(rows["0.15"][3]) - 4.0) < 0.05
    assert "486 kW" in rows["0.15"][1] + " " + rows["0.15"][2]
    for name in ("fig6_tracks.png", "fig7_mode_indicators.png"):
        png = tmp_path / name
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 50_000, name
    assert "Fig. 6 (K_TR = 0.15, 0.20)" in text


def test_a_run_off_the_defaults_does_not_overwrite_the_main_jobs_files(fmu_path, tmp_path, capsys):
    """--n-online 1 (and --stop-T) name the run's files: the main job's maneuver_KTR_0.15.csv stays."""
    fmu, main_csv = str(fmu_path), tmp_path / "maneuver_KTR_0.15.csv"
    main_csv.write_text("the main job's\n")
    assert maneuver.main(["--ktr", "0.15", "--n-online", "1", "--stop-T", "40", "--no-plots",
                          "--out", str(tmp_path), "--fmu", fmu]) == 0
    text = capsys.readouterr().out
    own = tmp_path / "maneuver_KTR_0.15_sets1_T40.csv"
    assert main_csv.read_text() == "the main job's\n"
    assert own.read_text().startswith("time,") and f"-> {os.path.relpath(own)}\n" in text
    assert maneuver.run_tag(maneuver.parser().parse_args([])) == ""
