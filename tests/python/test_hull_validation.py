"""hull.estimate held to published hulls (docs/mmg.md section 5a, scripts/validate-estimate).

For KVLCC2, KCS, Seiun Maru and the S-175 (scripts/electricship/published_hulls.py, with their sources) the
FMU's MMG hull runs once with the published coefficients and once with only the particulars and
hull.estimate = true, the ship's own rudder, screw and drive in both. The tolerances were fixed
BEFORE the hulls other than KVLCC2 were run, and are not widened:
* 35 deg turn: advance and tactical diameter (tracked inside the FMU) within 25 % of the
  published-coefficient hull's (the figure the KVLCC2 test of test_hull_estimate.py already held);
* 10/10 zig-zag: first overshoot within 5 deg of the published-coefficient hull's.
A hull that misses is REPORTED, not hidden: its case is a strict xfail carrying the measured miss
(strict: should the estimate ever meet the tolerance there, the test turns red and docs/mmg.md
section 5a and hull_estimate::FAMILIES must be updated). Seiun Maru's set is partly the regression
itself (not independent): it is run and reported, but no validated span rests on it.

The nonlinear regressions (hull.estimate_nonlinear, scripts/validate-estimate --family): the
first fixture runs Yoshimura & Masumoto's (0) with Clarke et al.'s, the second the others. Lee et
al. 1998 as transcribed (1) misses on every hull; Lee et al. with Yoshimura & Masumoto's N'_vvr
and N'_rrr (2) meets both tolerances on KVLCC2, KCS and Seiun Maru, where its two yaw terms were
chosen (KVLCC2, KCS); on the S-175, not used in that choice, both 0 and 2 miss the turn, 2 by
about half as much (docs/mmg.md section 5a): 2 is the FMU's default.

The same runs with one family estimated and the other kept at the published values (--keep) tell
which family misses; the spans the FMU warns outside (hull_estimate::FAMILIES) are the boxes of the
independent hulls on which a family meets the turning tolerance: the last test checks that the
FMU's warnings agree with that for every hull.
"""
from __future__ import annotations


import pytest

from conftest import WARNING, LogRecorder

from electricship import published_hulls  # noqa: E402
from electricship import validate_estimate as ve  # noqa: E402

TURN_REL = 0.25  # fixed before the runs (module doc)
OVERSHOOT1_DEG = 5.0  # fixed before the runs (module doc)

# Measured misses of family 0 (scripts/validate-estimate --family yoshimura [--keep ...]; tactical diameter
# estimate vs published)
MISSES = {
    (None, "kcs"): "measured: tactical diameter 1.51 L vs 3.00 L (-49.5 %)",
    (None, "seiun_maru"): "measured: tactical diameter 1.19 L vs 2.22 L (-46.4 %), advance -24.6 %",
    ("linear", "kcs"): "measured: Yoshimura & Masumoto + Lee estimated, tactical diameter 1.11 L vs 3.00 L (-62.9 %)",
    ("linear", "seiun_maru"): "measured: Yoshimura & Masumoto + Lee estimated, tactical diameter 1.46 L vs 2.22 L (-34.4 %)",
    (None, "s175"): "measured: tactical diameter 1.20 L vs 3.91 L (-69.3 %), advance -35.0 %",
    ("linear", "s175"): "measured: Yoshimura & Masumoto + Lee estimated, tactical diameter 1.16 L vs 3.91 L (-70.3 %)",
}


# the alternative families of hull.estimate_nonlinear (validate_estimate.FAMILIES) and their measured misses
ALT = ("lee", "lee-ym-yaw")
ALT_MISSES = {
    ("lee", None, "kvlcc2"): "measured: Lee et al. as transcribed, tactical diameter 5.52 L vs 3.11 L (+77.4 %)",
    ("lee", None, "kcs"): "measured: Lee et al. as transcribed, tactical diameter 12.72 L vs 3.00 L (+324.3 %)",
    ("lee", None, "seiun_maru"): "measured: Lee et al. as transcribed, tactical diameter 11.04 L vs 2.22 L (+396.6 %)",
    ("lee", "linear", "kvlcc2"): "measured: Lee et al. alone, tactical diameter 5.13 L vs 3.11 L (+64.9 %)",
    ("lee", "linear", "kcs"): "measured: Lee et al. alone, tactical diameter 13.10 L vs 3.00 L (+337.1 %)",
    ("lee", "linear", "seiun_maru"): "measured: Lee et al. alone, tactical diameter 11.30 L vs 2.22 L (+408.5 %)",
    ("lee", None, "s175"): "measured: Lee et al. as transcribed, tactical diameter 15.47 L vs 3.91 L (+295.2 %)",
    ("lee", "linear", "s175"): "measured: Lee et al. alone, tactical diameter 16.40 L vs 3.91 L (+319.0 %)",
    # the out-of-sample hull of family 2 (its yaw terms were chosen on KVLCC2 and KCS)
    ("lee-ym-yaw", None, "s175"): "measured: Lee with Y&M's yaw terms, tactical diameter 2.38 L vs 3.91 L (-39.1 %)",
    ("lee-ym-yaw", "linear", "s175"): "measured: Lee with Y&M's yaw terms alone, tactical diameter 2.43 L vs 3.91 L (-38.0 %)",
}
ALT_OVERSHOOT_MISSES = {("lee", "kcs"): "measured: Lee et al. as transcribed, first overshoot 2.76 deg vs 8.41 deg"}


@pytest.fixture(scope="module")
def runs(fmu_path):
    """The comparison of every hull: the whole estimate, and with the published linear or
    nonlinear coefficients kept."""
    keys = list(published_hulls.HULLS)
    return {keep: ve.validate(str(fmu_path), keys, zigzag=keep is None, keep=keep, family="yoshimura")
            for keep in (None, "linear", "nonlinear")}


def cases(keep):
    return [pytest.param(keep, h, marks=pytest.mark.xfail(strict=True, reason=MISSES[(keep, h)]))
            if (keep, h) in MISSES else pytest.param(keep, h) for h in published_hulls.HULLS]


@pytest.mark.parametrize("keep,hull", cases(None) + cases("nonlinear") + cases("linear"))
def test_the_turn_with_the_estimate_is_within_25_percent_of_the_published_hull(runs, keep, hull):
    r = runs[keep][hull]
    pub, est = r["published"], r["estimate"]
    assert pub["tactical_diameter_L"] is not None and est["tactical_diameter_L"] is not None, r
    # the published-coefficient hull is a ship that turns: IMO MSC.137(76) tactical diameter <= 5 L
    assert 1.5 <= pub["tactical_diameter_L"] <= 5.0, pub
    for k in ("advance_L", "tactical_diameter_L"):
        assert est[k] == pytest.approx(pub[k], rel=TURN_REL), (k, est[k], pub[k])


@pytest.mark.parametrize("hull", list(published_hulls.HULLS))
def test_the_10_10_first_overshoot_with_the_estimate_is_within_5_deg(runs, hull):
    pub, est = runs[None][hull]["published"], runs[None][hull]["estimate"]
    assert pub["overshoot1_deg"] is not None and est["overshoot1_deg"] is not None, (pub, est)
    assert abs(est["overshoot1_deg"] - pub["overshoot1_deg"]) <= OVERSHOOT1_DEG, (est, pub)


def family_meets_turn_tolerance(runs, keep, hull) -> bool:
    r = runs[keep][hull]
    return all(abs(r["estimate"][k] / r["published"][k] - 1.0) <= TURN_REL for k in ("advance_L", "tactical_diameter_L"))


@pytest.mark.parametrize("hull", list(published_hulls.HULLS))
def test_the_fmu_warns_exactly_where_a_family_was_not_validated(runs, new_sim, md, hull):
    """Clarke et al. (linear: their estimate with the published nonlinear kept) and Yoshimura &
    Masumoto with Lee et al. (nonlinear) on each independent hull: the FMU's warning for a family is
    absent iff the family met the turning tolerance there (a hull inside a validated span is one it
    was validated on here). Seiun Maru (not independent) lies outside every span."""
    h = published_hulls.HULLS[hull]
    defaults = {v.name: float(v.start) for v in md.modelVariables if v.start is not None and v.type == "Real"}
    log = LogRecorder()
    sim = new_sim(hull, callbacks=log.callbacks, logging_on=True)
    sim.initialize(values=ve.starts(h, True, defaults, family="yoshimura"))
    warned = [r[3] for r in log.with_status(WARNING) if "is not validated there" in r[3]]
    names = {"linear": "Clarke, Gedling & Hine", "nonlinear": "Yoshimura & Masumoto"}
    for kept, name in (("nonlinear", names["linear"]), ("linear", names["nonlinear"])):
        got = [w for w in warned if f"the span of {name}" in w]
        assert len(got) <= 1, got  # one warning per family
        validated = h["independent"] and family_meets_turn_tolerance(runs, kept, hull)
        assert (not got) == validated, (hull, name, got)
    lee = [w for w in warned if "the span of Lee et al." in w]
    assert (not lee) == (h["independent"] and family_meets_turn_tolerance(runs, "linear", hull)), lee


@pytest.fixture(scope="module")
def family_runs(fmu_path):
    """The comparison of every hull with each alternative nonlinear family: the whole estimate
    (with the 10/10 zig-zag) and the nonlinear family alone (published linear kept)."""
    keys = list(published_hulls.HULLS)
    return {(fam, keep): ve.validate(str(fmu_path), keys, zigzag=keep is None, keep=keep, family=fam)
            for fam in ALT for keep in (None, "linear")}


def alt_cases():
    return [pytest.param(fam, keep, h, marks=pytest.mark.xfail(strict=True, reason=ALT_MISSES[(fam, keep, h)]))
            if (fam, keep, h) in ALT_MISSES else pytest.param(fam, keep, h)
            for fam in ALT for keep in (None, "linear") for h in published_hulls.HULLS]


@pytest.mark.parametrize("family,keep,hull", alt_cases())
def test_the_turn_with_an_alternative_nonlinear_family_is_within_25_percent(family_runs, family, keep, hull):
    r = family_runs[(family, keep)][hull]
    pub, est = r["published"], r["estimate"]
    assert est["tactical_diameter_L"] is not None, r
    for k in ("advance_L", "tactical_diameter_L"):
        assert est[k] == pytest.approx(pub[k], rel=TURN_REL), (k, est[k], pub[k])


@pytest.mark.parametrize("family,hull", [
    pytest.param(f, h, marks=pytest.mark.xfail(strict=True, reason=ALT_OVERSHOOT_MISSES[(f, h)]))
    if (f, h) in ALT_OVERSHOOT_MISSES else pytest.param(f, h) for f in ALT for h in published_hulls.HULLS])
def test_the_10_10_first_overshoot_with_an_alternative_family_is_within_5_deg(family_runs, family, hull):
    pub, est = family_runs[(family, None)][hull]["published"], family_runs[(family, None)][hull]["estimate"]
    assert est["overshoot1_deg"] is not None, est
    assert abs(est["overshoot1_deg"] - pub["overshoot1_deg"]) <= OVERSHOOT1_DEG, (est, pub)


@pytest.mark.parametrize("hull", list(published_hulls.HULLS))
@pytest.mark.parametrize("family,name", [("lee", "Lee et al. (1998) nonlinear MMG derivatives (hull.estimate_nonlinear = 1)"),
                                         ("lee-ym-yaw", "with Yoshimura & Masumoto's N'_vvr, N'_rrr")])
def test_the_fmu_warns_about_an_alternative_family_exactly_where_it_was_not_validated(family_runs, new_sim, md, family,
                                                                                        name, hull):
    """The warning of the family in use is absent iff the family alone (published linear kept) met
    the turning tolerance on that independent hull; Yoshimura & Masumoto's is not in use, not warned."""
    h = published_hulls.HULLS[hull]
    defaults = {v.name: float(v.start) for v in md.modelVariables if v.start is not None and v.type == "Real"}
    log = LogRecorder()
    sim = new_sim(f"{hull}-{family}", callbacks=log.callbacks, logging_on=True)
    sim.initialize(values=ve.starts(h, True, defaults, family=family))
    warned = [r[3] for r in log.with_status(WARNING) if "is not validated there" in r[3]]
    got = [w for w in warned if name in w]
    assert len(got) <= 1, got
    r = family_runs[(family, "linear")][hull]
    met = all(abs(r["estimate"][k] / r["published"][k] - 1.0) <= TURN_REL for k in ("advance_L", "tactical_diameter_L"))
    assert (not got) == (h["independent"] and met), (hull, family, got)
    assert not [w for w in warned if "the span of Yoshimura & Masumoto" in w], warned


def test_the_default_family_is_the_one_closest_on_the_out_of_sample_hull(runs, family_runs, md):
    """hull.estimate_nonlinear's start value is family 2 (validate_estimate.DEFAULT_FAMILY), decided
    on the S-175 only (its set was not used in choosing family 2's terms, docs/mmg.md section 5a):
    there both miss the turning tolerance, family 2's advance and tactical diameter by less than
    family 0's (measured: -18.6 % / -39.1 % against -35.0 % / -69.3 %)."""
    start = next(v.start for v in md.modelVariables if v.name == "hull.estimate_nonlinear")
    assert int(start) == ve.FAMILIES[ve.DEFAULT_FAMILY] == 2
    r0, r2 = runs[None]["s175"], family_runs[("lee-ym-yaw", None)]["s175"]
    for k in ("advance_L", "tactical_diameter_L"):
        miss0 = abs(r0["estimate"][k] / r0["published"][k] - 1.0)
        miss2 = abs(r2["estimate"][k] / r2["published"][k] - 1.0)
        assert miss2 < miss0, (k, miss2, miss0)
