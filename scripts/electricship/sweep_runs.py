"""One run of scripts/sweep: the paper's maneuver at one point of the parameter grid, on the
FMU instance this process keeps (a Dask worker's, or the serial run's), reset between runs.

A module of its own so that Dask workers import it by name (scripts/sweep uploads it, with
fmu_instance.py, to every worker) and its per-process instance cache survives across tasks.
"""
from __future__ import annotations

import math
import os

if __name__ == "__main__":
    from electricship import venv_python

    venv_python.library_module(__doc__)

from electricship.fmu_instance import ShipFmu

T_THRUSTER, T_END = 15.0, 40.0  # the paper's maneuver, relative time T = t v0 / L
RESULTS = {  # column: FMU output (tracked inside the FMU at every step and event)
    "D_C_L": "maneuver.turning_diameter", "tactical_L": "maneuver.tactical_diameter",
    "U_dev_max": "quality.U_dev_max", "f_dev_max": "quality.f_dev_max", "U_min_pu": "quality.U_min_pu", "U_max_pu": "quality.U_max_pu",
    "f_min_Hz": "quality.f_min", "I_gen_max_pu": "quality.I_max_pu", "within_limits": "quality.within_limits",
    "blackout": "pms.blackout",
}
PSEUDO = ("alpha", "n_online")  # axes that are inputs, not parameters

_INSTANCES: dict = {}  # FMU path -> [ShipFmu, runs done]: one instance per process


def instance(fmu: str, workdir: str | None = None) -> list:
    """This process's instance of `fmu`, unpacked into `workdir` (default the temporary folder)."""
    entry = _INSTANCES.get(fmu)
    if entry is None:
        entry = _INSTANCES[fmu] = [ShipFmu(fmu, "sweep", workdir), 0]
    return entry


def run_point(fmu: str, point: dict, vessel: dict | None = None, workdir: str | None = None) -> dict:
    """The paper's maneuver at `point` ({axis: value}) started under way: both telegraphs at
    `alpha` (default 0.3) and `n_online` sets (default 2) from t = 0 in the telegraph's steady
    operating point (vessel.u_start = alpha v0, the steady start's first guess, init.steady:
    no run-up, so the maps are the thruster start's), the bow thruster on at T = 15 with pitch
    +PD_max, to T = 40. A point that sets `vessel.u_start` itself keeps it (0: from rest, the
    run-up's figures as before the steady start); alpha = 0 starts from rest. Returns the point with the FMU's indicators (D_C and the tactical
    diameter in ship lengths, the quality.* margins) and `instance_runs`, how many runs this
    process's instance has made (1 = a new instance). `vessel`: a vessel file's values
    (electricship/vessel_file.py), written first (vessel.preset leading), the point's over them; its
    ship.L and ship.v0 time the maneuver. `workdir`: where a new instance
    unpacks the FMU."""
    entry = instance(fmu, workdir)
    ship = entry[0]
    ship.reset()
    entry[1] += 1
    alpha = float(point.get("alpha", 0.3))
    values = dict(vessel or {})
    values.update({k: v for k, v in point.items() if k not in PSEUDO})
    values["plant.n_online"] = int(point.get("n_online", 2))
    values["propulsion[1].alpha_set"] = values["propulsion[2].alpha_set"] = alpha
    row = dict(point)
    row["instance_runs"] = entry[1]
    try:
        length, v0 = (float((vessel or {}).get(n, ship.start(n))) for n in ("ship.L", "ship.v0"))
        if alpha > 0.0 and "vessel.u_start" not in point:  # a vessel file's u_start is no point's setting
            values["vessel.u_start"] = alpha * v0
        ship.initialize(values)
        t15, t40 = T_THRUSTER * length / v0, T_END * length / v0
        ship.step(t15)
        ship.set("bowThruster.gamma_set", 1.0)
        ship.set("bowThruster.pitch_set", float((vessel or {}).get("bowThruster.pd_max", ship.start("bowThruster.pd_max"))))
        ship.set("maneuver.start", True)
        psi0 = ship.get("ship.psi")
        ship.step(t40 - t15)
        row.update({col: ship.get(name) for col, name in RESULTS.items()})
        row.update(not_reached(ship, length, psi0))
        row["error"] = ""
    except Exception as exc:  # a refused step or value: recorded; the next run resets the instance
        row.update({col: float("nan") for col in (*RESULTS, "heading_change_deg")})
        row["not_reached"] = ""
        row["error"] = f"{type(exc).__name__}: {exc}"
    return row


def not_reached(ship, length: float, psi0: float) -> dict:
    """The indicators in ship lengths, NaN where the FMU has not reached them (it outputs 0 until
    known, maneuver.time_180 = -1 until 180 deg), with the heading change from maneuver.start to
    T = 40 and the reason in `not_reached` ("" when both were reached)."""
    turned = abs(ship.get("ship.psi") - psi0) * 180.0 / math.pi
    out = {"heading_change_deg": turned, "D_C_L": ship.get("maneuver.turning_diameter") / length,
           "tactical_L": ship.get("maneuver.tactical_diameter") / length}
    why = []
    if ship.get("maneuver.time_180") < 0.0:
        out["tactical_L"] = float("nan")
        why.append(f"tactical diameter: 180 deg not reached (heading turned {turned:.1f} deg by T = {T_END:.0f})")
    if not out["D_C_L"] > 0.0:
        out["D_C_L"] = float("nan")
        why.append(f"D_C: no circle fitted by T = {T_END:.0f}")
    out["not_reached"] = "; ".join(why)
    return out


def run_shipped_point(shipped: str, point: dict, vessel: dict | None = None) -> dict:
    """run_point on a Dask worker, on the FMU that scripts/sweep shipped to it through Dask
    (an UploadFile worker plugin writes it into the worker's local directory as `shipped`):
    the worker opens no path of the submitting machine. The process's one instance serves one
    run at a time: a worker of several threads is refused with the reason."""
    from distributed import get_worker

    worker = get_worker()
    if worker.state.nthreads != 1:
        raise RuntimeError(f"scripts/sweep: worker {worker.address} runs {worker.state.nthreads} threads; the sweep "
                           "keeps one FMU instance per process: start it with `dask worker --nthreads 1` "
                           "(and --nworkers N for N processes)")
    # the instance unpacks into the worker's own directory, which Dask removes with the worker
    return run_point(os.path.join(worker.local_directory, shipped), point, vessel, worker.local_directory)
