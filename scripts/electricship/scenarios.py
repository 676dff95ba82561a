#!/usr/bin/env python3
"""Protection, power management and quality of supply (docs/model.md §15): the scenarios of the issue
"Can the plant carry the maneuver?" as fmpy input tables with every input of the FMU present,
their runs, and the electrical report.

  a. class load tests on one set (one set on the bus, drives idle, the hotel load as the test
     load switched in by the input plant.hotel_scale 0 -> 1 at t = 1 s):
     a1. 50 % of the rated kVA at power factor 0.4 -> voltage dip <= 15 %, back within ±3 % in
         1.5 s;
     a2. 50 % of the set's rated power (the engine's 1950 kW) at power factor 1 -> frequency
         dip <= 10 %, back within ±1 % in 5 s;
  b. the paper's maneuver at K_TR = 0.15 with both sets and with one: can it be carried, and
     which limit is closest;
  c. one of two sets trips (trip command of set 2) at about 80 % load during the turn
     (telegraph 0.87, K_TR = 0.15, trip at t = 240 s, T ≈ 24.7): with the power management the
     bus survives and the ship keeps turning; without it the remaining set's own protection
     trips it and the bus blacks out;
  d. one set on the bus at full telegraph, the propulsion held by the PMS at the set's rating:
     the bow-thruster start at t = 60 s is blocked (spare power short), the PMS starts the
     standby set, and the start goes ahead when it connects (start-up delay 30 s).

Usage: .venv/bin/python -m electricship.scenarios [--fmu PATH] [--csv DIR] [--summary] [NAME ...]
  (prints the electrical report of every scenario, or of the named ones: a1 a2 b2 b1 c-pms c-nopms d;
  --csv also writes the input tables as CSV files; --summary prints the headline numbers instead)
"""
from __future__ import annotations

import argparse
import os
import sys

from electricship import venv_python  # noqa: E402

if __name__ == "__main__":
    venv_python.help_first(__doc__)

import numpy as np

from electricship import trials  # noqa: E402

FMU = trials.FMU

# Every input of the FMU with its type and start value (trials.py's lists).
ALL_INPUTS = ([(n, np.float64, 0.0) for n in trials.INPUT_NAMES[:-1]] + [(trials.INPUT_NAMES[-1], np.bool_, False)]
              + list(trials.OTHER_INPUTS))

# The example vessel (trials.py): L, v0; relative time T = t v0 / L.
L, V0 = trials.EXAMPLE_L, trials.EXAMPLE_V0
S_GEN = 2250e3  # generator rated apparent power (VA), genset.S_rated
P_SET = 1950e3  # a set's rated power P_r = the engine's (W), protection.P_rated


def t_of_T(T: float) -> float:
    return T * L / V0


def table(changes: list[tuple[float, dict]], t_end: float) -> np.ndarray:
    """An input table with every input: `changes` = [(t, {name: value})] applied in order from the
    inputs' start values (a change at t is a step: the old row and the new row at the same time);
    the last row holds the values to t_end."""
    names = [n for n, _, _ in ALL_INPUTS]
    state = {n: v for n, _, v in ALL_INPUTS}
    for n in (c for _, ch in changes for c in ch):
        if n not in state:
            raise KeyError(f"{n} is not an input of the FMU")
    rows = []
    for t, ch in sorted(changes, key=lambda c: c[0]):
        if rows or t > 0.0:
            rows.append((t, *[state[n] for n in names]))
        state.update(ch)
        rows.append((t, *[state[n] for n in names]))
    if not rows:
        rows.append((0.0, *[state[n] for n in names]))
    rows.append((t_end, *[state[n] for n in names]))
    dtype = [("time", np.float64)] + [(n, t) for n, t, _ in ALL_INPUTS]
    return np.array(rows, dtype=dtype)


class Scenario:
    """An input table, start values, stop time and output interval."""

    def __init__(self, name, title, tab, starts, stop, interval=0.05):
        self.name, self.title, self.table, self.starts, self.stop, self.interval = name, title, tab, starts, stop, interval


# ------------------------------------------------------------------------------------ a. class tests

# The generator-set load-test bands (IACS UR M3 practice; quality.rs): recovered = back within ±1 %
# (frequency) and ±3 % (voltage) of rated.
LOAD_TEST_BANDS = {"quality.f_band": 0.01, "quality.U_band_low": 0.03, "quality.U_band_high": 0.03}

def class_voltage_test() -> Scenario:
    """a1: 50 % of rated kVA at pf 0.4 switched onto the unloaded set at t = 1 s."""
    s, pf = 0.5 * S_GEN, 0.4
    starts = {"plant.P_hotel": s * pf, "plant.Q_hotel": s * np.sqrt(1 - pf * pf), **LOAD_TEST_BANDS}
    tab = table([(0.0, {"plant.n_online": 1, "plant.hotel_scale": 0.0, "maneuver.start": True}),
                 (1.0, {"plant.hotel_scale": 1.0})], 10.0)
    return Scenario("a1", "class test: 50 % kVA at pf 0.4 onto one unloaded set", tab, starts, 10.0, 0.01)


def class_frequency_test() -> Scenario:
    """a2: 50 % of the set's rated power (975 kW) at pf 1 switched onto the unloaded set."""
    starts = {"plant.P_hotel": 0.5 * P_SET, "plant.Q_hotel": 0.0, **LOAD_TEST_BANDS}
    tab = table([(0.0, {"plant.n_online": 1, "plant.hotel_scale": 0.0, "maneuver.start": True}),
                 (1.0, {"plant.hotel_scale": 1.0})], 15.0)
    return Scenario("a2", "class test: 50 % active-power step onto one unloaded set", tab, starts, 15.0, 0.01)


# ------------------------------------------------------------------------------------ b. paper's maneuver

def paper_maneuver(n_online: int, k_tr: float = 0.15) -> Scenario:
    t15, t40 = t_of_T(trials.T_THRUSTER), t_of_T(trials.T_END)
    a = trials.ALPHA_SET
    tab = table([(0.0, {"propulsion[1].alpha_set": a, "propulsion[2].alpha_set": a, "plant.n_online": n_online}),
                 (t15, {"bowThruster.gamma_set": 1.0, "bowThruster.pitch_set": 1.0, "maneuver.start": True})], t40)
    return Scenario(f"b{n_online}", f"paper's maneuver, K_TR = {k_tr}, {n_online} set(s) on the bus", tab,
                    {"plant.K_TR": k_tr}, t40, 0.1)


# ------------------------------------------------------------------------------------ c. set trip in the turn

ALPHA_C = 0.87  # telegraph of scenario c: about 80 % of the two sets' rated power in the turn
T_TRIP_C = 240.0  # trip command of set 2 (s), T ≈ 24.7, during the turn


def trip_in_turn(pms: bool, t_trip: float = T_TRIP_C, k_tr: float = 0.15) -> Scenario:
    t15, t40 = t_of_T(trials.T_THRUSTER), t_of_T(trials.T_END)
    a = ALPHA_C
    tab = table([(0.0, {"propulsion[1].alpha_set": a, "propulsion[2].alpha_set": a}),
                 (t15, {"bowThruster.gamma_set": 1.0, "bowThruster.pitch_set": 1.0, "maneuver.start": True}),
                 (t_trip, {"genset[2].trip_cmd": True})], t40)
    return Scenario("c-pms" if pms else "c-nopms",
                    f"set 2 trips at t = {t_trip} s in the turn ({'with' if pms else 'without'} power management)",
                    tab, {"plant.K_TR": k_tr, "pms.enabled": pms}, t40, 0.02)


# ------------------------------------------------------------------------------------ d. blocked start

T_START_D = 60.0  # bow-thruster start request (s)


def blocked_start(auto_start: bool = True) -> Scenario:
    t_end = 150.0
    tab = table([(0.0, {"propulsion[1].alpha_set": 1.0, "propulsion[2].alpha_set": 1.0, "plant.n_online": 1,
                        "maneuver.start": True}),
                 (T_START_D, {"bowThruster.gamma_set": 1.0, "bowThruster.pitch_set": 1.0})], t_end)
    return Scenario("d", "thruster start on one set at full telegraph; standby set started by the PMS", tab,
                    {"plant.K_TR": 0.15, "pms.auto_start": auto_start}, t_end, 0.05)


SCENARIOS = {
    "a1": class_voltage_test,
    "a2": class_frequency_test,
    "b2": lambda: paper_maneuver(2),
    "b1": lambda: paper_maneuver(1),
    "c-pms": lambda: trip_in_turn(True),
    "c-nopms": lambda: trip_in_turn(False),
    "d": blocked_start,
}

# ------------------------------------------------------------------------------------ runs and report

ELECTRICAL = [
    "bus.U_pu", "bus.f", "genset[1].P", "genset[2].P", "genset[1].I_pu", "genset[1].rack_pu", "genset[1].online",
    "genset[2].online", "genset[1].tripped", "genset[2].tripped", "propulsion[1].I_pu", "propulsion[2].I_pu",
    "propulsion[1].P_in", "propulsion[2].P_in", "bowThruster.I_pu", "bowThruster.P_in", "bowThruster.gamma",
    "bowThruster.start_blocked", "protection.tripped", "protection.trip_code", "protection.first_trip_time",
    "protection.n_trips", "protection.last_trip_code", "protection.last_trip_time", "pms.blackout",
    "pms.available_power", "pms.spare_power", "pms.limiting", "pms.thruster_blocked", "pms.standby_starting",
    "pms.n_online", "quality.f_min", "quality.f_max", "quality.U_min_pu", "quality.U_max_pu", "quality.I_max_pu",
    "quality.rack_max_pu", "quality.P_max_pu", "quality.P_min_pu", "quality.I_conv_max_pu", "quality.f_dev_max",
    "quality.U_dev_max", "quality.f_recovery_time", "quality.U_recovery_time", "quality.within_limits",
]
# extremes since maneuver.start, tracked inside the FMU at every accepted step and event (docs/model.md §16b)
EXTREMES = [
    "maneuver.t_start", "propulsion[1].I_max_pu", "propulsion[2].I_max_pu", "propulsion[1].M_max_pu",
    "propulsion[2].M_max_pu", "bowThruster.I_max_pu", "sternThruster.I_max_pu", "bowThruster.M_max_pu",
    "sternThruster.M_max_pu", "genset[1].I_max_pu", "genset[2].I_max_pu", "genset[1].P_max", "genset[2].P_max",
    "bus.U_min_pu", "bus.U_max_pu", "bus.f_min_pu", "bus.f_max_pu",
]
ELECTRICAL += EXTREMES
SHIP = ["ship.x", "ship.y", "ship.psi", "ship.r", "ship.speed", "ship.T"]


def run(sc: Scenario, fmu: str = FMU, extra_outputs=(), interval: float | None = None):
    """Runs a scenario through fmpy's simulate_fmu; returns the structured result."""
    import fmpy

    step = interval or sc.interval
    return fmpy.simulate_fmu(fmu, start_time=0.0, stop_time=sc.stop, step_size=step, output_interval=step,
                             start_values=sc.starts, input=sc.table,
                             output=list(dict.fromkeys(ELECTRICAL + SHIP + list(extra_outputs))), validate=False)


FUNCTIONS = {1: "over-current I>", 2: "over-current I>>", 3: "overload P>", 4: "reverse power",
             5: "under-frequency", 6: "over-frequency", 7: "under-voltage", 8: "over-voltage",
             9: "diesel overload (rack at its limit)", 10: "trip command", 11: "converter over-current"}


def describe_code(code: int) -> str:
    if code <= 0:
        return "none"
    unit, f = divmod(int(code), 100)
    who = f"generator set {unit}" if unit < 10 else f"propulsion converter {unit - 10}"
    return f"{code} ({who}, {FUNCTIONS.get(f, f'function {f}')})"


def settings(md, starts: dict) -> dict:
    """The protection settings and class limits in force (model description start values, overridden
    by the run's start values)."""
    names = ["protection.I1_pu", "protection.I2_pu", "protection.P_over_pu", "protection.P_rev_pu",
             "protection.f_under_pu", "protection.f_over_pu", "protection.U_under_pu", "protection.U_over_pu",
             "protection.conv_I_pu", "genset.xi_max", "quality.f_dev_limit", "quality.U_dip_limit",
             "quality.U_rise_limit", "quality.f_recovery_limit", "quality.U_recovery_limit", "genset.f_rated",
             "converter.I_lim", "quality.f_band", "quality.U_band_low", "quality.U_band_high"]
    v = {m.name: m.start for m in md.modelVariables if m.name in names}
    out = {n: float(starts.get(n, v[n])) for n in names}
    return out


def margins(last, s: dict) -> list[tuple[str, float, str, bool]]:
    """Margins of every protection setting and class limit from the run's quality.* record, as
    (name, margin, text, is_class_limit). A margin is the share of the allowance between the rated
    value (1 for frequency and voltage, 0 for current, power and rack) and the setting that the run
    left unused: 1 = untouched, 0 = at the setting, < 0 = crossed (for a relay: it picked up; whether
    it operated is in protection.*). Recovery times: the unused share of the time limit."""
    f = lambda n: float(last[n])  # noqa: E731
    f_min, f_max = f("quality.f_min") / 50.0, f("quality.f_max") / 50.0
    u_min, u_max = f("quality.U_min_pu"), f("quality.U_max_pu")

    def over(x, limit, nominal):
        return (limit - x) / (limit - nominal)

    def under(x, limit, nominal):
        return (x - limit) / (nominal - limit)

    rows = [
        ("under-frequency relay", under(f_min, s["protection.f_under_pu"], 1.0),
         f"f_min {f_min * 50:.2f} Hz vs {s['protection.f_under_pu'] * 50:.1f} Hz"),
        ("over-frequency relay", over(f_max, s["protection.f_over_pu"], 1.0),
         f"f_max {f_max * 50:.2f} Hz vs {s['protection.f_over_pu'] * 50:.1f} Hz"),
        ("under-voltage relay", under(u_min, s["protection.U_under_pu"], 1.0),
         f"U_min {u_min:.3f} vs {s['protection.U_under_pu']:.2f}"),
        ("over-voltage relay", over(u_max, s["protection.U_over_pu"], 1.0),
         f"U_max {u_max:.3f} vs {s['protection.U_over_pu']:.2f}"),
        ("over-current I>", over(f("quality.I_max_pu"), s["protection.I1_pu"], 0.0),
         f"I_max {f('quality.I_max_pu'):.3f} I_r vs {s['protection.I1_pu']:.2f}"),
        ("overload P>", over(f("quality.P_max_pu"), s["protection.P_over_pu"], 0.0),
         f"P_max {f('quality.P_max_pu'):.3f} P_r vs {s['protection.P_over_pu']:.2f}"),
        ("reverse power", under(f("quality.P_min_pu"), -s["protection.P_rev_pu"], 0.0),
         f"P_min {f('quality.P_min_pu'):.3f} P_r vs -{s['protection.P_rev_pu']:.2f}"),
        ("diesel rack limit", over(f("quality.rack_max_pu"), s["genset.xi_max"] - 1e-3, 0.0),
         f"rack_max {f('quality.rack_max_pu'):.3f} vs {s['genset.xi_max']:.2f}"),
        ("converter over-current", over(f("quality.I_conv_max_pu"), s["protection.conv_I_pu"], 0.0),
         f"I_conv_max {f('quality.I_conv_max_pu'):.3f} vs {s['protection.conv_I_pu']:.2f}"),
        ("class: frequency deviation", over(f("quality.f_dev_max"), s["quality.f_dev_limit"], 0.0),
         f"{100 * f('quality.f_dev_max'):.2f} % vs {100 * s['quality.f_dev_limit']:.0f} %"),
        ("class: voltage dip", over(1 - u_min, s["quality.U_dip_limit"], 0.0),
         f"{100 * (1 - u_min):.2f} % vs {100 * s['quality.U_dip_limit']:.0f} %"),
        ("class: voltage rise", over(u_max - 1, s["quality.U_rise_limit"], 0.0),
         f"{100 * (u_max - 1):.2f} % vs {100 * s['quality.U_rise_limit']:.0f} %"),
        ("class: frequency recovery", over(f("quality.f_recovery_time"), s["quality.f_recovery_limit"], 0.0),
         f"{f('quality.f_recovery_time'):.2f} s vs {s['quality.f_recovery_limit']:.1f} s"),
        ("class: voltage recovery", over(f("quality.U_recovery_time"), s["quality.U_recovery_limit"], 0.0),
         f"{f('quality.U_recovery_time'):.2f} s vs {s['quality.U_recovery_limit']:.1f} s"),
    ]
    return [(n, m, txt, n.startswith("class:")) for n, m, txt in rows]


# protection function of each relay margin row (scenarios.margins), for "picked up but did not operate"
RELAY_FUNCTION = {"under-frequency relay": 5, "over-frequency relay": 6, "under-voltage relay": 7,
                  "over-voltage relay": 8, "over-current I>": 1, "overload P>": 3, "reverse power": 4,
                  "diesel rack limit": 9, "converter over-current": 11}


def electrical_report(res, md, starts: dict, title: str = "") -> list[str]:
    """The electrical section of a run's report: peak currents, lowest and highest voltage and
    frequency, the trips, and the verdict (within limits only if no setting or limit was crossed;
    carried but with limits exceeded if relays picked up without operating; or not carried, which
    limit was crossed and when; and which one is closest)."""
    last = res[-1]
    s = settings(md, starts)
    lines = [f"electrical report{': ' + title if title else ''}"]
    x = lambda n: float(last[n])  # noqa: E731
    f_r = s["genset.f_rated"]
    t0 = x("maneuver.t_start")
    if t0 >= 0:
        lines.append(f"  since maneuver.start (t = {t0:.1f} s), tracked in the FMU at every step: highest currents "
                     f"propulsion motors {x('propulsion[1].I_max_pu'):.3f} / {x('propulsion[2].I_max_pu'):.3f} I_r, "
                     f"bow thruster motor {x('bowThruster.I_max_pu'):.3f} I_r, generator sets "
                     f"{x('genset[1].I_max_pu'):.3f} / {x('genset[2].I_max_pu'):.3f} I_r")
        lines.append(f"    highest |torque| propulsion motors {x('propulsion[1].M_max_pu'):.3f} / "
                     f"{x('propulsion[2].M_max_pu'):.3f} M_r, bow thruster motor {x('bowThruster.M_max_pu'):.3f} M_r; "
                     f"bus voltage {x('bus.U_min_pu'):.3f} ... {x('bus.U_max_pu'):.3f} U_r, frequency "
                     f"{x('bus.f_min_pu') * f_r:.2f} ... {x('bus.f_max_pu') * f_r:.2f} Hz")
    lines.append(f"  since t = 0 (quality of supply): generator current up to {x('quality.I_max_pu'):.3f} I_r, propulsion "
                 f"converters up to {x('quality.I_conv_max_pu'):.3f} I_r; bus voltage {x('quality.U_min_pu'):.3f} ... "
                 f"{x('quality.U_max_pu'):.3f} U_r, frequency {x('quality.f_min'):.2f} ... {x('quality.f_max'):.2f} Hz")
    lines.append(f"    worst deviations: frequency {100 * x('quality.f_dev_max'):.2f} % (time outside its recovery band "
                 f"{x('quality.f_recovery_time'):.2f} s), voltage {100 * x('quality.U_dev_max'):.2f} % (time outside its "
                 f"band {x('quality.U_recovery_time'):.2f} s)")
    lines.append(f"  highest rack {float(last['quality.rack_max_pu']):.3f}, highest set power "
                 f"{float(last['quality.P_max_pu']):.3f} P_r")
    if bool(last["protection.tripped"]):
        lines.append(f"  trips: {int(last['protection.n_trips'])}; first {describe_code(int(last['protection.trip_code']))} "
                     f"at t = {float(last['protection.first_trip_time']):.3f} s; last "
                     f"{describe_code(int(last['protection.last_trip_code']))} at t = {float(last['protection.last_trip_time']):.3f} s")
    else:
        lines.append("  trips: none")
    if bool(last["pms.blackout"]):
        i = int(np.argmax(res["pms.blackout"]))
        lines.append(f"  BLACKOUT from t = {float(res['time'][i]):.2f} s (output sample)")
    v = verdict(res, md, starts)
    if v["picked_up"]:
        lines.append("  relays that picked up without operating: " + ", ".join(f"{r[0]} ({r[2]})" for r in v["picked_up"]))
    if v["imposed"]:
        lines.append("  imposed trips (scenario): " + ", ".join(f"{describe_code(c)} at t = {t:.3f} s" for c, t in v["imposed"]))
    c = v["closest"]
    if v["carried"] and v["exceeded"]:
        # a setting crossed is not "within the limits", even if no protection operated
        lines.append("  verdict: CARRIED, but limits exceeded: " + "; ".join(
            f"{r[0]} ({r[2]}){' picked up' if r in v['picked_up'] else ''}" for r in v["exceeded"])
            + (" - relays picked up without tripping" if v["picked_up"] else "")
            + f"; closest limit not crossed: {c[0]} ({c[2]}; {100 * c[1]:.0f} % of its allowance left)")
    elif v["carried"]:
        lines.append(f"  verdict: CARRIED, within the limits; closest limit: {c[0]} ({c[2]}; "
                     f"{100 * c[1]:.0f} % of its allowance left)")
    else:
        lines.append("  verdict: NOT CARRIED: " + "; ".join(v["why"]))
    return lines


def trips_of(res) -> list[tuple[int, float]]:
    """The trips of a run as (code, time) from the output samples: the first and the last trip are
    exact (protection.trip_code / first_trip_time, last_trip_code / last_trip_time); trips in
    between are seen at the output point where the latest-trip record changed."""
    seen = []
    prev = 0
    for row in res:
        n = int(row["protection.n_trips"])
        if n > prev:
            if prev == 0:
                seen.append((int(row["protection.trip_code"]), float(row["protection.first_trip_time"])))
            if n > 1 or prev > 0:
                seen.append((int(row["protection.last_trip_code"]), float(row["protection.last_trip_time"])))
            prev = n
    return list(dict.fromkeys(seen))


def verdict(res, md, starts: dict) -> dict:
    """Can the plant carry it? Not if a protection operated (a trip other than an imposed trip
    command, function 10), the bus blacked out, or the quality of supply left the class limits.
    Returns {carried, why, closest (name, margin, text, class), picked_up [...], exceeded [...] (every
    margin row crossed: relays that picked up, class limits), imposed [...]}."""
    last = res[-1]
    rows = margins(last, settings(md, starts))
    trips = trips_of(res)
    imposed = [(c, t) for c, t in trips if c % 100 == 10]
    protective = [(c, t) for c, t in trips if c % 100 != 10]
    why = [f"trip {describe_code(c)} at t = {t:.3f} s" for c, t in protective]
    if bool(np.any(res["pms.blackout"])):
        i = int(np.argmax(res["pms.blackout"]))
        why.append(f"blackout from t = {float(res['time'][i]):.2f} s")
    if not bool(last["quality.within_limits"]):
        why += [f"{r[0]} ({r[2]})" for r in rows if r[3] and r[1] < 0] or ["quality of supply outside the class limits"]
    operated = {c % 100 for c, _ in protective}
    lost = bool(np.any(res["pms.blackout"]))  # after a blackout the extremes are those of a dead bus
    picked = [] if lost else [r for r in rows if not r[3] and r[1] < 0 and RELAY_FUNCTION.get(r[0]) not in operated]
    ok_rows = [r for r in rows if r[1] >= 0] or rows
    exceeded = [] if lost else [r for r in rows if r[1] < 0]  # every relay setting or class limit crossed
    return {"carried": not why, "why": why, "closest": min(ok_rows, key=lambda r: r[1]), "picked_up": picked,
            "exceeded": exceeded, "imposed": imposed}


def summary(fmu: str = FMU) -> list[str]:
    """The headline numbers of the scenarios (the issue's closing note), measured from the runs."""
    out = []
    # recovery time = the FMU's quality.*_recovery_time: the time outside the band, from the located
    # instant the deviation leaves it to the located instant it re-enters (docs/model.md §15)
    r = run(class_voltage_test(), fmu)
    out.append(f"a1 voltage test: dip {100 * (1 - float(r[-1]['quality.U_min_pu'])):.2f} % (limit 15 %), "
               f"voltage recovery time (outside ±3 %) {float(r[-1]['quality.U_recovery_time']):.2f} s (limit 1.5 s)")
    r = run(class_frequency_test(), fmu)
    out.append(f"a2 frequency test: dip {100 * float(r[-1]['quality.f_dev_max']):.2f} % (limit 10 %), "
               f"frequency recovery time (outside ±1 %) {float(r[-1]['quality.f_recovery_time']):.2f} s (limit 5 s)")
    for n in (2, 1):
        sc = paper_maneuver(n)
        r = run(sc, fmu)
        import fmpy
        v = verdict(r, fmpy.read_model_description(fmu), sc.starts)
        c = v["closest"]
        out.append(f"b paper's maneuver K_TR 0.15, {n} set(s): {'carried' if v['carried'] else 'NOT carried'}; "
                   f"closest limit {c[0]} ({c[2]}; {100 * c[1]:.0f} % of its allowance left)")
    sc = trip_in_turn(True)
    r = run(sc, fmu, interval=0.01)
    t = r["time"]
    over = (t > T_TRIP_C) & (r["genset[1].P"] > 1.05 * P_SET)
    t_red = float(t[np.nonzero(over)[0][-1]]) + 0.01 - T_TRIP_C if np.any(over) else 0.0
    load = at_time(r, T_TRIP_C - 0.01)
    out.append(f"c with PMS: load {100 * (load['genset[1].P'] + load['genset[2].P']) / (2 * P_SET):.1f} % of the two "
               f"sets when set 2 trips at {T_TRIP_C:.1f} s; set 1 back below 1.05 P_r {t_red:.2f} s later "
               f"(0.01 s samples; pms.T_detect 0.1 s); lowest in the turn (FMU extremes since maneuver.start: "
               f"the trip's) frequency {50.0 * float(r[-1]['bus.f_min_pu']):.2f} Hz, voltage "
               f"{float(r[-1]['bus.U_min_pu']):.3f} pu; blackout: {bool(np.any(r['pms.blackout']))}")
    r = run(trip_in_turn(False), fmu)
    last = r[-1]
    code = int(last["protection.last_trip_code"])
    out.append(f"c without PMS: set 1 tripped by its {FUNCTIONS.get(code % 100, 'protection')} protection "
               f"(trip code {code}) at "
               f"t = {float(last['protection.last_trip_time']):.4f} s ({float(last['protection.last_trip_time']) - T_TRIP_C:.3f} s "
               f"after set 2); blackout: {bool(last['pms.blackout'])}")
    r = run(blocked_start(), fmu)
    t = r["time"]
    b = t[r["bowThruster.start_blocked"].astype(bool)]
    on2 = t[r["genset[2].online"].astype(bool)]
    g = t[r["bowThruster.gamma"] > 0]
    out.append(f"d blocked start: blocked from {float(b[0]):.2f} s to {float(b[-1]):.2f} s (samples), set 2 on the "
               f"bus from {float(on2[0]):.2f} s, soft starter moving from {float(g[0]):.2f} s")
    return out


def at_time(res, t):
    return res[int(np.searchsorted(res["time"], t - 1e-9))]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog=".venv/bin/python -m electricship.scenarios", description=__doc__.splitlines()[0],
                                 formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    ap.add_argument("--fmu", default=FMU, help="the FMU to run")
    ap.add_argument("--csv", default=None, help="write the input tables as CSV files into this directory")
    ap.add_argument("--summary", action="store_true", help="print the headline numbers of the scenarios")
    ap.add_argument("names", nargs="*", default=list(SCENARIOS), help="scenarios to report")
    args = ap.parse_args(argv)
    import fmpy

    if args.summary:
        for line in summary(args.fmu):
            print(line)
        return 0
    md = fmpy.read_model_description(args.fmu)
    for name in args.names:
        sc = SCENARIOS[name]()
        if args.csv:
            os.makedirs(args.csv, exist_ok=True)
            trials.write_table(os.path.join(args.csv, f"scenario_{name}.csv"), sc.table)
        res = run(sc, args.fmu)
        print(f"[{name}] {sc.title}")
        for line in electrical_report(res, md, sc.starts):
            print(line)
        print()
    return 0


if __name__ == "__main__":
    sys.exit(main())
