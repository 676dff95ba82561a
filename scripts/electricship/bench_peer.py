#!/usr/bin/env python3
"""The FMU against the independent scipy peers (tests/python/peer_genset.py,
tests/python/peer_propulsion.py, tests/python/peer_maneuver.py) side by side in one run, each
side at the same tolerance:

  hotel     the generator sets under a hotel load step (plant.hotel_scale 1 -> 2 at t = 1 s,
            propulsion off, 20 s, 0.1 s communication step);
  straight  the acceleration phase of the paper's maneuver (T = 0...15 = 146 s, both
            converters at alpha_set = 0.3, thrusters off, 1 s communication step): gensets,
            bus, both propulsion drives and the hull in surge;
  maneuver  the paper's whole maneuver (T = 0...40 = 389 s: the straight run, then the bow
            thruster started at full pitch at 146 s, K_TR = 0.15, 1 s communication step):
            the above with the bow thruster and the hull in three degrees of freedom.

Prints, per scenario, the wall times (the FMU's: its doStep calls through fmpy's FMU2Slave;
scipy's: the solve_ivp calls, with their right-hand-side count), the FMU's speed ratio against
the fastest and against each scipy method, and every run's largest relative difference (max |x - ref| / max |ref| over the
compared outputs) to the peer at rtol 1e-10 (LSODA). What the peers cover is said in their
docstrings. Writes nothing.

Usage: .venv/bin/python -m electricship.bench_peer [--fmu PATH] [--scenario hotel|straight|maneuver|all] [--rtol 1e-6] [--repeats 3]
"""
from __future__ import annotations

import argparse
import os
import shutil
import sys
import tempfile
import time


from electricship import venv_python  # noqa: E402

if __name__ == "__main__":
    venv_python.help_first(__doc__)
    venv_python.ensure()

import numpy as np

from electricship.paths import ROOT  # noqa: E402


def peer_module(name: str):
    """tests/python/NAME.py (the test suite's independent peer models) imported by its file, under
    its own name (the peers import one another by it), without a sys.path edit."""
    import importlib.util

    if name not in sys.modules:
        spec = importlib.util.spec_from_file_location(name, os.path.join(ROOT, "tests", "python", f"{name}.py"))
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module
        spec.loader.exec_module(module)
    return sys.modules[name]


# in the order of their imports: peer_propulsion imports peer_genset, peer_maneuver both
GensetPeer = peer_module("peer_genset").GensetPeer
StraightRunPeer = peer_module("peer_propulsion").StraightRunPeer
ManeuverPeer = peer_module("peer_maneuver").ManeuverPeer

HOTEL = dict(t_step=1.0, t_end=20.0, h=0.1, scale0=1.0, scale1=2.0,
             names=["genset[1].omega_pu", "bus.U_pu", "genset[1].rack_pu", "genset[1].E_fd_pu"])
STRAIGHT = dict(alpha_set=0.3, h=1.0, t_end=146.0,
                names=["ship.x", "ship.u", "propulsion[1].omega_pu", "propulsion[1].M_pu", "bus.U_pu", "bus.f"])
MANEUVER = dict(alpha_set=0.3, k_tr=0.15, t_start=146.0, h=1.0, t_end=389.0,
                names=["ship.x", "ship.y", "ship.psi", "ship.u", "ship.v", "propulsion[1].omega_pu",
                       "propulsion[1].M_pu", "bus.U_pu", "bus.f", "bowThruster.omega_pu", "bowThruster.M_pu",
                       "bowThruster.side_force"])
SCIPY = ("RK45", "LSODA", "Radau", "BDF")


def fmu_run(md, unzip, method, rtol, sc, alpha, changes, init=None):
    """(outputs every communication point, wall time inside doStep in s, n_online); changes:
    {time s: {input: value}} set at those communication points, init: parameters."""
    from fmpy.fmi2 import FMU2Slave

    vr = {v.name: v.valueReference for v in md.modelVariables}
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName=f"bench{method}")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.setReal([vr["propulsion[1].alpha_set"], vr["propulsion[2].alpha_set"], vr["solver.rtol"], vr["solver.atol"]],
              [alpha, alpha, rtol, rtol * 1e-2])
    s.setInteger([vr["solver.method"]], [method])
    for name, value in (init or {}).items():
        s.setReal([vr[name]], [value])
    s.exitInitializationMode()
    refs = [vr[n] for n in sc["names"]]
    rows = [s.getReal(refs)]
    inside, h = 0.0, sc["h"]
    for k in range(1, round(sc["t_end"] / h) + 1):
        for name, value in changes.get(round((k - 1) * h, 9), {}).items():
            s.setReal([vr[name]], [value])
        t0 = time.perf_counter()
        s.doStep((k - 1) * h, h)
        inside += time.perf_counter() - t0
        rows.append(s.getReal(refs))
    n_on = s.getInteger([vr["plant.n_online"]])[0]
    s.terminate()
    s.freeInstance()
    return np.array(rows), inside, n_on


def hotel_peer(start, n_on, t_eval):
    """(solve(method, rtol) -> (wall s, outputs), reference outputs) of the genset peer."""
    from scipy.integrate import solve_ivp

    sc = HOTEL
    peer = GensetPeer(start, n_on)
    scale = np.where(t_eval <= sc["t_step"] + 1e-12, sc["scale0"], sc["scale1"])

    def solve(method, rtol):
        t0 = time.perf_counter()
        x, ys, nfev = peer.steady_state(sc["scale0"]), [], 0
        for (lo, hi), s in (((0.0, sc["t_step"]), sc["scale0"]), ((sc["t_step"], sc["t_end"]), sc["scale1"])):
            pts = t_eval[(t_eval >= lo) & (t_eval <= hi)]
            sol = solve_ivp(peer.rhs, (lo, hi), x, method=method, t_eval=pts, rtol=rtol, atol=rtol * 1e-2,
                            args=(lambda t, s=s: s,))
            x, nfev = sol.y[:, -1], nfev + sol.nfev
            ys.append(sol.y if not ys else sol.y[:, 1:])
        wall = time.perf_counter() - t0
        return wall, np.column_stack(peer.outputs(np.concatenate(ys, axis=1), scale)), nfev

    _, y_ref, _ = peer.simulate(t_eval, sc["t_step"], sc["scale0"], sc["scale1"], rtol=1e-10)
    return solve, np.column_stack(peer.outputs(y_ref, scale))


def straight_peer(start, n_on, t_eval):
    """(solve(method, rtol) -> (wall s, outputs), reference outputs) of the straight-run peer."""
    peer = StraightRunPeer(start, n_on, STRAIGHT["alpha_set"])
    names = STRAIGHT["names"]

    def solve(method, rtol):
        t0 = time.perf_counter()
        sol = peer.simulate(t_eval, method=method, rtol=rtol, atol=rtol * 1e-2)
        wall = time.perf_counter() - t0
        return wall, peer.outputs(sol.y, names), sol.nfev

    return solve, peer.outputs(peer.simulate(t_eval).y, names)


def maneuver_peer(start, n_on, t_eval):
    """(solve(method, rtol) -> (wall s, outputs), reference outputs) of the whole-maneuver peer."""
    sc = MANEUVER
    peer = ManeuverPeer(start, n_on, sc["alpha_set"], sc["k_tr"])

    def solve(method, rtol):
        t0 = time.perf_counter()
        nfev = [0]
        rhs = peer.rhs
        peer.rhs = lambda t, x: (nfev.__setitem__(0, nfev[0] + 1), rhs(t, x))[1]
        try:
            _, y, _ = peer.simulate(t_eval, sc["t_start"], method=method, rtol=rtol, atol=rtol * 1e-2)
        finally:
            del peer.rhs
        wall = time.perf_counter() - t0
        return wall, peer.outputs(y, sc["names"]), nfev[0]

    return solve, peer.outputs(peer.simulate(t_eval, sc["t_start"])[1], sc["names"])


def setup(name):
    """(scenario, alpha_set, input changes, parameters, peer factory) of a scenario name."""
    if name == "hotel":
        return HOTEL, 0.0, {HOTEL["t_step"]: {"plant.hotel_scale": HOTEL["scale1"]}}, None, hotel_peer
    if name == "straight":
        return STRAIGHT, STRAIGHT["alpha_set"], {}, None, straight_peer
    sc = MANEUVER
    return (sc, sc["alpha_set"], {sc["t_start"]: {"bowThruster.gamma_set": 1.0, "bowThruster.pitch_set": 1.0}},
            {"plant.K_TR": sc["k_tr"]}, maneuver_peer)


def scenario(name, md, unzip, start, a):
    sc, alpha, changes, init, factory = setup(name)
    t_eval = np.round(np.arange(0, round(sc["t_end"] / sc["h"]) + 1) * sc["h"], 12)
    _, _, n_on = fmu_run(md, unzip, 0, a.rtol, sc, alpha, changes, init)
    solve, ref = factory(start, n_on, t_eval)

    def diff(v):
        return max(np.max(np.abs(v[:, k] - ref[:, k])) / np.max(np.abs(ref[:, k])) for k in range(ref.shape[1]))

    walls = {}
    for method in (0, 1):
        best = min((fmu_run(md, unzip, method, a.rtol, sc, alpha, changes, init) for _ in range(a.repeats)),
                   key=lambda r: r[1])
        walls[f"FMU solver.method = {method}"] = (best[1], diff(best[0]), "")
    for m in SCIPY:
        w, out, nfev = min((solve(m, a.rtol) for _ in range(a.repeats)), key=lambda r: r[0])
        walls[f"scipy {m} peer"] = (w, diff(out), f"{nfev} ({w / nfev * 1e6:.0f} µs each)")
    print(f"\n{name}: {sc['t_end']:g} s simulated, {sc['h']:g} s communication step, rtol {a.rtol:g} "
          f"(atol rtol·1e-2) on both sides, best of {a.repeats}; compared: {', '.join(sc['names'])}")
    print("| run | wall (ms) | FMU faster than the fastest scipy | than RK45 | than Radau | than BDF "
          "| max relative difference to the peer at rtol 1e-10 | peer right-hand sides |")
    print("|---|---|---|---|---|---|---|---|")
    scipy_walls = {k: w for k, (w, _, _) in walls.items() if k.startswith("scipy")}
    base = min(scipy_walls.values())
    for k, (w, d, calls) in walls.items():
        if k.startswith("FMU"):
            cols = [f"{base / w:.0f} ×"] + [f"{scipy_walls[f'scipy {m} peer'] / w:.0f} ×" for m in ("RK45", "Radau", "BDF")]
        else:
            cols = [""] * 4
        print(f"| {k} | {w * 1e3:.2f} | " + " | ".join(cols) + f" | {d:.1e} | {calls} |")


def main() -> int:
    ap = argparse.ArgumentParser(prog=".venv/bin/python -m electricship.bench_peer", description=__doc__.split("\n\n")[0], epilog=__doc__.split("\n\n", 1)[1],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fmu", default=os.environ.get("ELECTRIC_SHIP_FMU", os.path.join(ROOT, "target", "fmu", "ElectricShip.fmu")),
                    help="the FMU (default target/fmu/ElectricShip.fmu or $ELECTRIC_SHIP_FMU)")
    ap.add_argument("--scenario", choices=("hotel", "straight", "maneuver", "all"), default="all",
                    help="the scenario to run (default all: the three in turn)")
    ap.add_argument("--rtol", type=float, default=1e-6, help="relative tolerance of both sides (default 1e-6)")
    ap.add_argument("--repeats", type=int, default=3, help="runs per side; the fastest counts (default 3)")
    a = ap.parse_args()
    if not os.path.exists(a.fmu):
        print(f"bench_peer: no FMU at {a.fmu} (scripts/build-fmu builds it)", file=sys.stderr)
        return 2
    import fmpy

    md = fmpy.read_model_description(a.fmu)
    unzip = tempfile.mkdtemp()
    try:
        fmpy.extract(a.fmu, unzip)
        start = {v.name: v.start for v in md.modelVariables if v.start is not None}
        for name in (("hotel", "straight", "maneuver") if a.scenario == "all" else (a.scenario,)):
            scenario(name, md, unzip, start, a)
    finally:
        shutil.rmtree(unzip, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
