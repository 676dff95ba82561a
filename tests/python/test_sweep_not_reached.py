"""Issue 20, item 1: the sweep's rows store an indicator the FMU has not reached as NaN with the
reason and the heading turned, never the FMU's placeholder 0 (docs/sweep.md, the columns)."""
from __future__ import annotations

import math



from electricship import sweep_runs  # noqa: E402


def test_a_tactical_diameter_not_reached_is_nan_with_the_reason_and_a_reached_one_a_figure(fmu_path):
    slow = sweep_runs.run_point(str(fmu_path), {"plant.K_TR": 0.15, "alpha": 0.3})
    fast = sweep_runs.run_point(str(fmu_path), {"plant.K_TR": 0.25, "alpha": 0.3})
    assert slow["error"] == "" and fast["error"] == ""
    # K_TR = 0.15: the ship turns less than 180 deg by T = 40 (docs/sweep.md's table had 0 here)
    assert 90.0 < slow["heading_change_deg"] < 180.0, slow
    assert math.isnan(slow["tactical_L"]), slow
    assert slow["not_reached"] == ("tactical diameter: 180 deg not reached (heading turned "
                                   f"{slow['heading_change_deg']:.1f} deg by T = 40)"), slow
    assert 3.9 < slow["D_C_L"] < 4.1  # D_C is fitted: a figure
    # K_TR = 0.25: past 180 deg, a figure and no reason
    assert fast["heading_change_deg"] > 180.0 and fast["not_reached"] == "", fast
    assert 3.0 < fast["tactical_L"] < 3.4, fast
