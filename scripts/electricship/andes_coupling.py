#!/usr/bin/env python3
"""ElectricShip coupled to ANDES (the ship's plant as a power-system model) vs. its own genset model.

Runs a scenario twice — with ElectricShip's internal generator sets, and with `grid.external =
true` and the plant in ANDES (scripts/electricship/andes_grid.py, docs/andes.md) at communication step h —
and prints side by side the bus voltage and frequency extremes (tracked inside the FMU at every
step: quality.*), the pods' torque, the PMS's state and the energy across the interface.

Scenarios (K_TR = 0.15 unless --ktr):
  start     ship at rest, hotel load on; the bow thruster's soft starter commanded on at t = 1 s
            (pitch to +PD_max), to t = 15 s
  maneuver  the paper's maneuver (docs/model.md §10): both telegraphs 0.3 at t = 0, the bow
            thruster on at T = 15 (t = 146.3 s), to 20 s after the thruster start
  trip      both telegraphs 0.87 (about 80 % of the two sets), generator 2 trips at t = 25 s,
            to t = 35 s (internal: genset[2].trip_cmd; ANDES: a Toggle of GENROU 2)

Usage: scripts/andes-coupling [--scenario start|maneuver|trip] [--step H] [--ktr K] [--fmu PATH]
                              [--json]    (--json: the numbers as one JSON object on stdout)
Writes nothing.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import sys

from electricship import venv_python  # noqa: E402

if __name__ == "__main__":
    venv_python.help_first(__doc__)
    venv_python.ensure()
from electricship import andes_grid, progress  # noqa: E402
from electricship.fmu_instance import ShipFmu, default_fmu  # noqa: E402

T_TRIP = 25.0
EXTREMES = ["quality.U_min_pu", "quality.U_max_pu", "quality.f_min", "quality.f_max"]
WATCH = ["propulsion[1].M_pu", "pms.limiting", "pms.available_power", "pms.spare_power", "grid.P"]


def events(name: str, ship: ShipFmu, h: float) -> tuple[dict, float]:
    """({step index k: {input: value}}, stop time s) of a scenario on the grid t_k = k h."""
    pd_max = ship.start("bowThruster.pd_max")
    if name == "start":
        k1 = round(1.0 / h)
        return {k1: {"bowThruster.gamma_set": 1.0, "bowThruster.pitch_set": pd_max}}, 15.0
    if name == "maneuver":
        t15 = 15.0 * ship.start("ship.L") / ship.start("ship.v0")
        k15 = math.ceil(t15 / h - 1e-9)
        ev = {0: {"propulsion[1].alpha_set": 0.3, "propulsion[2].alpha_set": 0.3},
              k15: {"bowThruster.gamma_set": 1.0, "bowThruster.pitch_set": pd_max, "maneuver.start": True}}
        return ev, k15 * h + 20.0
    if name == "trip":
        return {0: {"propulsion[1].alpha_set": 0.87, "propulsion[2].alpha_set": 0.87},
                round(T_TRIP / h): {"genset[2].trip_cmd": True}}, T_TRIP + 10.0
    raise ValueError(f"unknown scenario {name!r}")


class Track:
    """Per communication point: the watched signals; the end-of-run extremes; the energy."""

    def __init__(self):
        self.rows: list[dict] = []
        self.e_ship = self.e_grid = 0.0
        self.p_match = 0.0  # largest |P_andes - grid.P| / max(grid.P) at the communication points

    def sample(self, ship: ShipFmu, t: float) -> None:
        self.rows.append({"t": t, **{n: ship.get(n) for n in WATCH + ["bus.U_pu", "bus.f"]}})

    def series(self, name: str) -> list:
        return [r[name] for r in self.rows]


def run(fmu: str, scenario: str, h: float, k_tr: float, coupled: bool) -> dict:
    """One run; on stderr a line when it starts and one every 10 s with the simulated time reached."""
    ship = ShipFmu(fmu, "ship")
    at = {"t": 0.0, "stop": float("nan")}
    what = f"andes-coupling: scenario {scenario}, {'ANDES' if coupled else 'internal sets'}"
    try:
        with progress.heartbeat(what, stream=sys.stderr, status=lambda: f"t = {at['t']:.1f} of {at['stop']:.1f} s"):
            return _run(ship, scenario, h, k_tr, coupled, at)
    finally:
        ship.close()


def _run(ship: ShipFmu, scenario: str, h: float, k_tr: float, coupled: bool, at: dict) -> dict:
    ev, stop = events(scenario, ship, h)
    at["stop"] = stop
    n = round(stop / h)
    values = {"plant.K_TR": k_tr}
    grid = None
    if coupled:
        # the hotel load is ANDES's (PQ "HOTEL"); the ship's grid.P is its drives alone
        values.update({"grid.external": True, "plant.P_hotel": 0.0, "plant.Q_hotel": 0.0})
        trip = ev.get(round(T_TRIP / h), {}).pop("genset[2].trip_cmd", None) if scenario == "trip" else None
        grid = andes_grid.AndesPlant(h=h, trip_at=T_TRIP if trip else None)
        grid.set_ship_admittance(0.0, 0.0)  # the ship at rest without its hotel load draws nothing
        values.update({"grid.U_pu": grid.voltage_pu(), "grid.f_pu": grid.frequency_pu()})
    ship.initialize(values)
    tr = Track()
    p_end_prev = None
    for k in range(n + 1):
        for name, value in ev.get(k, {}).items():
            ship.set(name, value)
        if grid is not None:
            exchange(ship, grid, tr)
        tr.sample(ship, k * h)
        p0 = ship.get("grid.P")
        if grid is not None and k > 0:
            tr.e_grid += 0.5 * h * (p_grid_start + grid_p_end)
        if k > 0:
            tr.e_ship += 0.5 * h * (p_start_prev + p_end_prev)
        if k == n:
            break
        p_start_prev = p0
        if grid is not None:
            p_grid_start = grid.ship_power()[0]
            grid.step()
            grid_p_end = grid.ship_power()[0]
        ship.step(h)
        at["t"] = ship.t
        p_end_prev = ship.get("grid.P")
    out = {n_: ship.get(n_) for n_ in EXTREMES}
    out.update(summary(tr, scenario, h))
    return out


def exchange(ship: ShipFmu, grid: "andes_grid.AndesPlant", tr: Track) -> None:
    """docs/grid-coupling.md §5, in order: f, then the admittance, then U (and the capacity)."""
    ship.set("grid.f_pu", grid.frequency_pu())
    grid.set_ship_admittance(ship.get("grid.G"), ship.get("grid.B"))
    ship.set("grid.U_pu", grid.voltage_pu())
    ship.set("grid.P_available", grid.available_power_w())
    p_ship = ship.get("grid.P")
    tr.p_match = max(tr.p_match, abs(grid.ship_power()[0] - p_ship) / max(abs(p_ship), 1.0))


def summary(tr: Track, scenario: str, h: float) -> dict:
    m = tr.series("propulsion[1].M_pu")
    out = {"e_ship_J": tr.e_ship, "e_grid_J": tr.e_grid, "p_match": tr.p_match}
    if scenario == "trip":
        k = round(T_TRIP / h)
        out.update({"M_before": m[k - 1], "M_after_min": min(m[k:]), "M_end": m[-1],
                    "limiting_after": any(tr.series("pms.limiting")[k:]),
                    "available_before_W": tr.series("pms.available_power")[k - 1],
                    "available_after_W": tr.series("pms.available_power")[-1]})
    return out


def report(scenario: str, h: float, internal: dict, coupled: dict) -> list[str]:
    lines = [f"scenario {scenario}, communication step h = {h} s (extremes since t = 0: quality.*)",
             f"{'':24}{'internal sets':>16}{'ANDES':>16}"]
    for name, unit, scale in (("quality.U_min_pu", "pu", 1), ("quality.U_max_pu", "pu", 1),
                              ("quality.f_min", "Hz", 1), ("quality.f_max", "Hz", 1)):
        lines.append(f"{name + ' (' + unit + ')':24}{internal[name] * scale:16.4f}{coupled[name] * scale:16.4f}")
    rel = (coupled["e_grid_J"] - coupled["e_ship_J"]) / max(coupled["e_ship_J"], 1.0)
    lines.append(f"energy across the interface: ship draws {coupled['e_ship_J'] / 3.6e6:.5f} kWh, ANDES delivers "
                 f"{coupled['e_grid_J'] / 3.6e6:.5f} kWh (relative difference {rel:.2e}); "
                 f"largest |P_ANDES - grid.P| / grid.P at the communication points {coupled['p_match']:.1e}")
    if scenario == "trip":
        for label, r in (("internal", internal), ("ANDES", coupled)):
            lines.append(f"{label:>8}: propulsion[1].M_pu {r['M_before']:.3f} before the trip, lowest after "
                         f"{r['M_after_min']:.3f}, at the end {r['M_end']:.3f}; pms.limiting after the trip: "
                         f"{r['limiting_after']}; pms.available_power {r['available_before_W'] / 1e3:.0f} kW -> "
                         f"{r['available_after_W'] / 1e3:.0f} kW")
    return lines


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="scripts/andes-coupling", description=__doc__.splitlines()[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog="\n".join(__doc__.splitlines()[2:]))
    ap.add_argument("--scenario", default="start", choices=("start", "maneuver", "trip"),
                    help="the run (default start; the epilog says what each is)")
    ap.add_argument("--step", type=float, default=0.02, help="communication step h (s), default 0.02")
    ap.add_argument("--ktr", type=float, default=0.15, help="plant.K_TR, default 0.15")
    ap.add_argument("--fmu", default=default_fmu(), help="the FMU (default target/fmu/ElectricShip.fmu or $ELECTRIC_SHIP_FMU)")
    ap.add_argument("--json", action="store_true", help="print the results as JSON")
    args = ap.parse_args(argv)
    if not os.path.isfile(args.fmu):
        print(f"andes-coupling: {args.fmu} not found (build it with scripts/build-fmu)", file=sys.stderr)
        return 2
    internal = run(args.fmu, args.scenario, args.step, args.ktr, coupled=False)
    coupled = run(args.fmu, args.scenario, args.step, args.ktr, coupled=True)
    if args.json:
        print(json.dumps({"scenario": args.scenario, "h": args.step, "internal": internal, "andes": coupled}))
    else:
        print("\n".join(report(args.scenario, args.step, internal, coupled)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
