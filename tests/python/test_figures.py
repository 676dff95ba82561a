"""The main job's figures as drawn (electricship.figures): what a reader would see as a defect, read
from the laid-out figure's artists (matplotlib's get_window_extent): a label over another label,
over a dimension arrow it does not name or over a marked point (the D_C circle's centre), an axis
without its unit, a curve too flat to read in its panel."""
from __future__ import annotations

import numpy as np
import pytest

import fmpy  # a missing fmpy is an error, never a silent skip

# imported at collection, from this checkout: a test that uploads the package to an in-process
# Dask scheduler (test_andes_sweep) puts its zip first on sys.path, and a module imported only
# after it may then come from another checkout's install
from electricship import (bench_libcosim, fig_layout, figures, maneuver, run_trial, scenarios, standard_trials as st,
                          suction_figures, sweep_maps, trial_plots)


@pytest.fixture(scope="module")
def main_job(fmu_path):
    """The main job's runs for Fig. 6 (K_TR = 0.15 continued to T = 65 for its 180 deg, 0.20) and
    Fig. 7's own run (K_TR = 0.15 every 0.05 s), and the FMU's start values."""
    fmu = str(fmu_path)
    md = fmpy.read_model_description(fmu)
    runs = [(k, maneuver.run(fmu, k, stop_T=t)[0]) for k, t in ((0.15, 65.0), (0.20, 40.0))]
    res7, _, _ = maneuver.run(fmu, 0.15, output_interval=figures.FIG7_INTERVAL)
    return md, figures.start_values(md), runs, res7


def test_fig6_labels_clear_of_each_other_the_arrows_and_the_circles_centre(main_job):
    """Fig. 6 (b) had 'T = 25' over 'transfer 1.73 L', 'T = 20' on the advance arrow and the
    tactical diameter's label on the D_C arrow and over the circle's centre."""
    _, sv, runs, _ = main_job
    fig, drawn, marked = figures.draw_figure6(runs, sv)
    assert drawn == [0.15, 0.20]
    texts = [t.get_text() for ax in fig.axes for t in fig_layout.labels(ax)]
    # every indicator is labelled in both panels, and a ship's time label at every 5 T drawn
    for word in ("D_C =", "advance", "transfer", "tactical"):
        assert sum(word in t for t in texts) == 2, word
    assert sum(t.startswith("T = ") for t in texts) >= 12
    assert any("centre" in name for _, _, _, name in marked)
    assert fig_layout.clashes(fig, marked) == []


def test_fig6_labels_clear_for_other_panels_too(fmu_path):
    """`run-maneuver --ktr 0.05 0.25` draws those two: a circle of 8.4 L and one of 2.9 L, whose
    labels do not fit where the main job's do."""
    fmu = str(fmu_path)
    sv = figures.start_values(fmpy.read_model_description(fmu))
    runs = [(k, maneuver.run(fmu, k, stop_T=t)[0]) for k, t in ((0.05, 65.0), (0.25, 40.0))]
    fig, drawn, marked = figures.draw_figure6(runs, sv)
    assert drawn == [0.05, 0.25]
    assert fig_layout.clashes(fig, marked) == []


def test_fig7_every_panel_readable_with_its_unit(main_job):
    """Fig. 7 had M_D, M_G and I_G on top of each other in (a), the thruster's current without
    amperes in (c), and (d)/(e) scaled to the limits with the real 0.7 % dip and +-0.6 Hz flat and
    no zoom."""
    md, sv, _, res7 = main_job

    limits = scenarios.settings(md, {"plant.K_TR": figures.FIG7_KTR})
    fig = figures.draw_figure7(res7, sv, limits, figures.FIG7_KTR, 2)
    assert fig_layout.units_missing(fig) == []
    assert fig_layout.unreadable(fig) == []
    # the limits stay drawn: every protection setting and class limit the panels name
    texts = " ".join(t.get_text() for ax in fig.axes for t in ax.texts)
    for word in ("I>", "rack limit", "converter trip", "class dip", "U< relay", "f> relay", "tolerance"):
        assert word in texts, word


def test_thruster_current_in_amperes_on_the_motor_as_k_tr_rates_it(main_job, fmu_path):
    """bowThruster.I (A) is bowThruster.I_pu on one base through the run, and the base (the rated
    current at the motor's fixed voltage) grows as the rated power K_TR sets it."""
    _, _, runs, _ = main_job
    bases = []
    for k, res in runs:
        on = res["bowThruster.I_pu"] > 0.05
        ratio = res["bowThruster.I"][on] / res["bowThruster.I_pu"][on]
        assert np.ptp(ratio) < 1e-9 * ratio[0]
        bases.append(ratio[0])
    assert abs(bases[1] / bases[0] - runs[1][0] / runs[0][0]) < 1e-9


def test_fig3_draws_the_papers_statement_not_the_test_suites_bounds():
    """Fig. 3 drew the test suite's bounds (0.25 / 0.44 / 0.60) as lines in a user's figure: it
    draws the paper's statement as the region it names (3 ... 5 kn; 30 ... 40 % side force, at most
    50 % moment) and the model's values at 3 / 4 / 5 kn against it. The curves here are made up
    (a dip to 0.3 and 0.55): the check is of the drawing, the values are electricship.suction_figures'."""
    from matplotlib.patches import Rectangle

    v = np.linspace(0.0, 16.0, 321)
    dip = np.exp(-((v - 4.0) / 2.5) ** 2)
    names = ("v_kn", "m", "v_s", "T0", "M0", "M0_p20")
    mom = np.rec.fromarrays([v, v * 0.5144 / 5.12, np.full_like(v, 5.12), 1 - 0.7 * dip, 1 - 0.45 * dip,
                             1 - 0.42 * dip], names=names)
    p10 = np.rec.fromarrays([v, v * 0.5144 / 2.4, np.full_like(v, 2.4), 1 - 0.7 * dip, 1 - 0.5 * dip,
                             1 - 0.42 * dip], names=names)
    fig = suction_figures.draw_fig3(mom, p10)
    for ax, (lo, hi) in zip(fig.axes[:2], ((0.30, 0.40), (0.0, 0.50))):
        regions = [p for p in ax.patches if isinstance(p, Rectangle) and "paper" in p.get_label()]
        assert len(regions) == 1
        x0, y0 = regions[0].get_xy()
        assert (x0, x0 + regions[0].get_width()) == (3.0, 5.0)
        assert abs(y0 - lo) < 1e-12 and abs(y0 + regions[0].get_height() - hi) < 1e-12
        # no horizontal line but the one at rest (1.0): the bounds of tests/python/test_suction.py are gone
        flat = [ln for ln in ax.get_lines() if len(set(np.round(ln.get_ydata(), 9))) == 1]
        assert [float(ln.get_ydata()[0]) for ln in flat] == [1.0]
        marks = [ln for ln in ax.get_lines() if "model at 3 / 4 / 5 kn" in ln.get_label()]
        assert len(marks) == 1 and list(marks[0].get_xdata()) == [3.0, 4.0, 5.0]
    said = fig.axes[1].get_title()
    assert "0.55" in said and "above" in said  # 1 - 0.45 at 4 kn: the model's least moment, said
    assert fig_layout.units_missing(fig) == []


@pytest.fixture(scope="module")
def trials_run(fmu_path):
    """The example vessel's turning circle, 10/10 zig-zag and crash stop, as scripts/run-trial runs them."""

    md = fmpy.read_model_description(str(fmu_path))
    out = {}
    for m in ("turning", "zigzag", "crash-stop"):
        _, trial, res = run_trial.indicators(["--maneuver", m, "--fmu", str(fmu_path)])
        length = float(trial.starts.get("ship.L", maneuver.start_value(md, "ship.L")))
        out[m] = (trial, res, md, length, run_trial.fmu_indicators(res[-1], length))
    return out


def test_trial_tracks_tactical_diameter_at_180_deg_zigzag_strip_filled_with_overshoots(trials_run):
    """The tactical diameter was drawn at the start's latitude; the zig-zag as a 30 L strip in a
    +-17 L frame without its overshoots; legends over the data."""

    trial, res, md, length, ind = trials_run["turning"]
    fig = trial_plots.track_figure(trial, res, md, length, ind, None)
    line = [ln for ln in fig.axes[0].get_lines() if ln.get_label().startswith("tactical diameter")]
    assert len(line) == 1
    # its ends, back in the initial-course frame: along = where the heading has turned 180 deg
    i0 = int(np.searchsorted(res["time"], trial.t_start - 1e-9))
    x0, y0, p0 = (float(res[n][i0]) for n in ("ship.x", "ship.y", "ship.psi"))
    east, north = np.asarray(line[0].get_xdata()) * length, np.asarray(line[0].get_ydata()) * length
    along = (north - x0) * np.cos(p0) + (east - y0) * np.sin(p0)
    i180 = i0 + int(np.nonzero(np.abs(res["ship.psi"][i0:] - p0) >= np.pi)[0][0])
    a180 = (res["ship.x"][i180] - x0) * np.cos(p0) + (res["ship.y"][i180] - y0) * np.sin(p0)
    assert np.allclose(along, a180, atol=1e-6 * length) and abs(a180) > 0.5 * length
    across = -(north - x0) * np.sin(p0) + (east - y0) * np.cos(p0)
    assert abs(np.ptp(across) / length - ind["tactical_diameter_L"]) < 1e-9
    assert fig_layout.legends_over_data(fig) == []

    trial, res, md, length, ind = trials_run["zigzag"]
    fig = trial_plots.track_figure(trial, res, md, length, ind, None)
    fill_x, fill_y = fig_layout.frame_fill(fig.axes[0])
    assert fill_x > 0.8 and fill_y > 0.6, (fill_x, fill_y)
    marks = [ln.get_label() for ln in fig.axes[0].get_lines() if "overshoot" in ln.get_label()]
    assert len(marks) == 2 and f"{ind['overshoot1_deg']:.2f} deg" in marks[0]
    # the marks sit at the heading's extremes, where the FMU's time of the first overshoot says
    k1 = trial_plots.zigzag_extremes(res, trial)[0]
    assert abs(res["time"][k1] - trial.t_start - float(res["maneuver.time_overshoot1"][-1])) <= 1.01 * np.median(np.diff(res["time"]))
    ref = st.zigzag_from_track(res, trial.t_start, np.radians(trial.info["angle_deg"]), trial.info["sign"])
    assert abs(np.degrees(ref["overshoot1"]) - ind["overshoot1_deg"]) < 0.05
    assert fig_layout.legends_over_data(fig) == []


def test_trial_time_histories_limits_in_range_panels_not_empty_relays_beside_their_currents(trials_run):
    """The crash stop's heading panel was empty (1e-16 deg), the reverse-power line outside the
    y-range, the generator's I> line over the motors' currents (read as a violation), legends over
    the data."""

    for m in ("zigzag", "crash-stop"):
        trial, res, md, length, ind = trials_run[m]
        fig = trial_plots.time_figure(trial, res, md, length, ind, None)
        assert fig_layout.empty_panels(fig) == [], m
        assert fig_layout.limits_outside(fig) == [], m
        assert fig_layout.legends_over_data(fig) == [], m
        for ax in fig.axes:
            labels = [ln.get_label() for ln in ax.get_lines() if not ln.get_label().startswith("_")]
            if any("I>" in lab for lab in labels):  # the generator's relay only over generator currents
                assert all("generator" in lab for lab in labels), labels
        if m == "crash-stop":
            rev = [ln for ax in fig.axes for ln in ax.get_lines() if "reverse-power" in ln.get_label()]
            assert len(rev) == 1 and float(rev[0].get_ydata()[0]) < -50.0  # kW: -0.08 of the set's rating


def _sweep_frame(k_tr, alpha, u_use):
    import pandas as pd

    rows = [{"plant.K_TR": k, "alpha": a, "D_C_L": 4.0 / (k * 10) + a, "U_limit_use": u_use(k, a),
             "f_limit_use": 0.8 * k} for k in k_tr for a in alpha]
    return pd.DataFrame(rows), {"plant.K_TR": list(k_tr), "alpha": list(alpha)}


def test_sweep_maps_say_red_only_where_a_red_limit_is_drawn_and_no_contours_over_six_points():
    """The sweep's map said 'class limit (red line)' with no red line (the grid stayed below the
    limit) and drew contours over 6 points."""
    from matplotlib.contour import ContourSet
    from matplotlib.patches import Rectangle

    # 3 x 2 points, the voltage's use crossing 1 at one point only, the frequency's never
    df, axes = _sweep_frame((0.1, 0.15, 0.2), (0.3, 0.5), lambda k, a: 5.5 * k * (1 + a))
    ((tag, fig),) = sweep_maps.draw(df, axes)
    assert tag == "all"
    for ax, col in zip(fig.axes[:3], ("D_C_L", "U_limit_use", "f_limit_use")):
        assert not any(isinstance(c, ContourSet) for c in ax.collections), col
        written = sorted(t.get_text() for t in ax.texts)
        assert written == sorted(f"{v:.2f}" for v in df[col]), col
        red = [p for p in ax.patches if isinstance(p, Rectangle) and p.get_gid() == "limit"]
        title = ax.get_title()
        if col == "D_C_L":
            assert not red and "limit" not in title
        else:
            over = int((df[col] >= 1.0).sum())
            assert len(red) == over and (("red" in title) == (over > 0)), (col, title)
            assert over > 0 or "not reached" in title
    # 4 x 4 points: contours, the grid's points dotted, the red contour where the use crosses 1
    df, axes = _sweep_frame((0.05, 0.1, 0.15, 0.2), (0.2, 0.3, 0.4, 0.5), lambda k, a: 5.5 * k * (1 + a))
    ((_, fig),) = sweep_maps.draw(df, axes)
    ax_u, ax_f = fig.axes[1], fig.axes[2]
    assert any(c.get_gid() == "limit" for c in ax_u.collections) and "red" in ax_u.get_title()
    assert not any(c.get_gid() == "limit" for c in ax_f.collections) and "red" not in ax_f.get_title()
    dots = [ln for ln in ax_u.get_lines() if ln.get_label() == "grid points"]
    assert len(dots) == 1 and len(dots[0].get_xdata()) == 16


def test_bench_libcosim_plot_explains_itself():
    """out/bench_libcosim.png had three panels and no word on what they show: each panel is titled
    by its sweep and the figure carries a caption that reads each (the wall times here are made up:
    the check is of the drawing)."""

    results = {"simulated time (s)": [(t, t * 7e-4, t * 5e-4) for t in (50.0, 100.0, 200.0, 389.4)],
               "solver.rtol (1)": [(r, 0.27, 0.2) for r in (1e-4, 1e-5, 1e-6, 1e-7)],
               "instances (1)": [(n, n * 0.07, n * 0.06) for n in (1, 2, 4, 8)]}
    fig = bench_libcosim.draw(results, 3)
    panels = fig.axes[:3]
    assert [ax.get_title(loc="left")[:3] for ax in panels] == ["(a)", "(b)", "(c)"]
    caption = " ".join(t.get_text() for t in fig.texts).replace("\n", " ")
    assert all(k in caption for k in ("(a)", "(b)", "(c)", "best of 3", "10,000 x real time"))
    assert fig_layout.units_missing(fig) == [] and all(ax.get_xlabel() for ax in panels)
    assert fig_layout.legends_over_data(fig) == []
