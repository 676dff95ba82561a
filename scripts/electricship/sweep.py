#!/usr/bin/env python3
"""The paper's atlas: ElectricShip's paper maneuver over a grid of generalized parameters, on Dask.

Every point of the grid is one run of the paper's maneuver (docs/model.md §10: both telegraphs
to ALPHA at t = 0, the bow thruster on at T = 15 with pitch +PD_max, to T = 40) with the given
parameters; its results are the FMU's own indicators, tracked inside the FMU at every step
(independent of how the master samples): the steady circulation diameter D_C
(maneuver.turning_diameter, in ship lengths), the tactical diameter (NaN where not reached, the
reason and the heading turned in the columns not_reached and heading_change_deg), and the electrical margins
(quality.*: lowest and highest voltage, worst frequency deviation, and their shares of the
class limits — dip 0.15, rise 0.20, frequency 0.10 —, peak generator current, within_limits).

Axes (--param NAME=v1,v2,... repeatable; any FMU parameter, e.g. plant.K_TR, hull.m — N_X and
N_Omega go as 1/(m + lambda11) and 1/(J_z + lambda66), docs/model.md §6 — or the pseudo-parameters
  alpha      the telegraph, i.e. the speed at the thruster start (~ alpha v0)
  n_online   generator sets on the bus (input plant.n_online)
Default grid: plant.K_TR = 0.05 … 0.25 (5) × alpha = 0.2 … 0.6 (5) × n_online = 1, 2.

Dask: a LocalCluster (--workers N, one thread each) unless --scheduler ADDRESS (`dask worker
--nthreads 1`); the FMU's bytes go to every worker through Dask (an UploadFile worker plugin), so
the workers need no shared file system; each worker keeps one FMU instance and runs its points
one after the other with fmi2Reset between them. Results:
a Parquet table (one row per point), and with --plots maps (D_C and the electrical limits' use over
the first two axes, one per value of the others; a grid of fewer than 4 values on an axis as its
cells with their values, a finer one as contours; electricship.sweep_maps) as PNGs; a progress bar
on stderr.

Vessel (--vessel FILE, docs/vessel-file.md): every point runs the ship of the vessel file (its values
first, the point's over them; default: the example vessel, the FMU's start values), and the file's
name (its stem) names the outputs: sweep_<vessel>.parquet, sweep_<vessel>_<tag>.png.

Usage: scripts/sweep [--vessel FILE] [--param NAME=v,...]... [--workers N | --scheduler ADDRESS]
                     [--out DIR] [--serial] [--plots] [--fmu PATH]
Writes only into --out (default out/sweep): sweep.parquet (sweep_<vessel>.parquet) and, with --plots, *.png.
"""
from __future__ import annotations

import argparse
import contextlib
import itertools
import os
import sys
import tempfile
import time

from electricship import venv_python
from electricship.paths import PACKAGE, ROOT

if __name__ == "__main__":
    venv_python.help_first(__doc__)
    venv_python.ensure()
from electricship.fmu_instance import default_fmu  # noqa: E402
from electricship.sweep_maps import contour_maps  # noqa: E402
from electricship.sweep_runs import PSEUDO, run_point, run_shipped_point  # noqa: E402

DEFAULT_AXES = {"plant.K_TR": [0.05, 0.10, 0.15, 0.20, 0.25], "alpha": [0.2, 0.3, 0.4, 0.5, 0.6],
                "n_online": [1, 2]}
# class limits (quality.U_dip_limit, quality.U_rise_limit, quality.f_dev_limit)
U_DIP_LIMIT, U_RISE_LIMIT, F_DEV_LIMIT = 0.15, 0.20, 0.10


def limit_use(df):
    """Adds the electrical margins as shares of their class limits (1 = at the limit): the
    voltage's worse of dip/0.15 and rise/0.20, the frequency's deviation/0.10."""
    import numpy as np

    df["U_limit_use"] = np.maximum((1.0 - df["U_min_pu"]) / U_DIP_LIMIT, (df["U_max_pu"] - 1.0) / U_RISE_LIMIT)
    df["f_limit_use"] = df["f_dev_max"] / F_DEV_LIMIT
    return df


def grid_points(axes: dict) -> list[dict]:
    names = list(axes)
    return [dict(zip(names, combo)) for combo in itertools.product(*(axes[n] for n in names))]


def parse_axes(specs: list[str] | None) -> dict:
    if not specs:
        return dict(DEFAULT_AXES)
    axes = {}
    for spec in specs:
        name, sep, vals = spec.partition("=")
        if not sep or not vals:
            raise SystemExit(f"sweep: --param wants NAME=v1,v2,...: {spec!r}")
        conv = int if name == "n_online" else float
        try:
            axes[name] = [conv(v) for v in vals.split(",")]
        except ValueError as exc:
            raise SystemExit(f"sweep: --param {spec!r}: {exc}") from exc
    return axes


def check_axes(fmu: str, axes: dict) -> None:
    """Every axis is a parameter of the FMU (or one of the pseudo-parameters)."""
    import fmpy

    md = fmpy.read_model_description(fmu, validate=False)
    causality = {v.name: v.causality for v in md.modelVariables}
    for name in axes:
        if name in PSEUDO:
            continue
        if causality.get(name) != "parameter":
            what = "not a variable" if name not in causality else f"of causality {causality[name]}, not a parameter"
            raise SystemExit(f"sweep: --param {name}: {what} of the FMU (docs/variables.md)")


def run_serial(fmu: str, points: list[dict], vessel: dict | None = None) -> tuple[list[dict], float]:
    """The points in this process: (rows, wall seconds)."""
    from tqdm import tqdm

    t0 = time.perf_counter()
    rows = [run_point(fmu, p, vessel) for p in tqdm(points, desc="sweep (serial)", unit="run")]
    return rows, time.perf_counter() - t0


def shipped_name(fmu: str) -> str:
    """The FMU's name on the workers: its file name with the first 16 hex digits of its SHA-256,
    so that a rebuilt FMU never meets a worker's instance of the old one (sweep_runs caches the
    instance by path)."""
    import hashlib

    with open(fmu, "rb") as f:
        digest = hashlib.sha256(f.read()).hexdigest()[:16]
    stem, ext = os.path.splitext(os.path.basename(fmu))
    return f"{stem}-{digest}{ext}"


def package_zip(folder: str) -> str:
    """This package's modules as FOLDER/electricship.zip, which Dask's upload_file puts on every
    worker's import path: the workers run the client's code, installed or not there."""
    import zipfile

    path = os.path.join(folder, "electricship.zip")
    with zipfile.ZipFile(path, "w", compression=zipfile.ZIP_DEFLATED) as zf:
        for name in sorted(os.listdir(PACKAGE)):
            if name.endswith(".py"):
                zf.write(os.path.join(PACKAGE, name), f"electricship/{name}")
    return path


@contextlib.contextmanager
def dask_client(workers: int, scheduler: str | None, fmu: str):
    """(Client, the FMU's name on the workers): a Client of the cluster at `scheduler`, or of a
    new LocalCluster of `workers` processes (one thread each). The package (package_zip) is
    uploaded to every worker, and the FMU's bytes are shipped by Dask itself (a
    distributed UploadFile worker plugin, also run on workers that join later) into each
    worker's local directory: the workers need no file system shared with this process."""
    from dask.distributed import Client, LocalCluster
    from distributed.diagnostics.plugin import UploadFile

    t_up = time.perf_counter()
    cluster = scratch = None
    if scheduler:
        client = Client(scheduler)
    else:
        # the workers' directories (dask-scratch-space: the shipped FMU, its unpacked copy) in
        # a temporary folder of this run, removed with it
        import dask

        scratch = tempfile.TemporaryDirectory(prefix="electricship_sweep_")
        with dask.config.set({"temporary-directory": scratch.name}):
            cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                   dashboard_address=None, silence_logs=40, local_directory=scratch.name)
        client = Client(cluster)
    plugin = None
    try:
        with tempfile.TemporaryDirectory(prefix="sweep-pkg-") as tmp:  # the workers import run_point by name
            client.upload_file(package_zip(tmp))
        shipped = shipped_name(fmu)
        upload = UploadFile(fmu, load=False)
        upload.filename = shipped
        plugin = f"sweep-fmu-{shipped}"
        client.register_plugin(upload, name=plugin)
        print(f"Dask: {len(client.scheduler_info()['workers'])} worker(s) up, {len(upload.data) / 1e6:.1f} MB "
              f"of FMU shipped in {time.perf_counter() - t_up:.2f} s (not counted in the throughput)",
              file=sys.stderr)
        yield client, shipped
    finally:
        if plugin is not None:  # the scheduler no longer holds the FMU's bytes for new workers
            with contextlib.suppress(Exception):
                client.unregister_worker_plugin(plugin)
        client.close()
        if cluster is not None:
            cluster.close()
        if scratch is not None:
            scratch.cleanup()


def run_on(client, shipped: str, points: list[dict], vessel: dict | None = None) -> tuple[list[dict], float]:
    """The points on the client's workers, each run on the FMU shipped to the worker as
    `shipped` (dask_client), results in the points' order: (rows, wall seconds from the first
    submission to the last result)."""
    from dask.distributed import as_completed
    from tqdm import tqdm

    t0 = time.perf_counter()
    futures = [client.submit(run_shipped_point, shipped, p, vessel, pure=False, key=f"point-{i}")
               for i, p in enumerate(points)]
    index = {f.key: i for i, f in enumerate(futures)}
    rows: list = [None] * len(points)
    for fut in tqdm(as_completed(futures), total=len(futures), desc="sweep (dask)", unit="run"):
        rows[index[fut.key]] = fut.result()
    return rows, time.perf_counter() - t0


def run_dask(fmu: str, points: list[dict], workers: int = 2, scheduler: str | None = None,
             vessel: dict | None = None) -> tuple[list[dict], float]:
    with dask_client(workers, scheduler, fmu) as (client, shipped):
        return run_on(client, shipped, points, vessel)


def load_vessel(path: str | None, fmu: str) -> tuple[dict | None, str]:
    """(--vessel's values or None, the outputs' prefix: sweep or sweep_<the file's stem>); a file
    with problems stops the sweep with every problem named (scripts/electricship/vessel_file.py)."""
    if not path:
        return None, "sweep"
    from electricship import vessel_file

    v = vessel_file.load_or_exit(path, fmu, "sweep")
    return v.values, f"sweep_{v.name}"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="scripts/sweep", description=__doc__.splitlines()[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog="\n".join(__doc__.splitlines()[2:]))
    ap.add_argument("--param", action="append", metavar="NAME=v1,v2,...", help="an axis of the grid")
    ap.add_argument("--workers", type=int, default=2, help="LocalCluster workers (default 2)")
    ap.add_argument("--scheduler", help="address of an existing Dask scheduler (instead of a LocalCluster)")
    ap.add_argument("--serial", action="store_true", help="run in this process, no Dask")
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "sweep"),
                    help="directory of sweep.parquet and the maps (default out/sweep)")
    ap.add_argument("--plots", action="store_true", help="write the maps (cells or contours) as PNGs")
    ap.add_argument("--fmu", default=default_fmu(), help="the FMU (default target/fmu/ElectricShip.fmu or $ELECTRIC_SHIP_FMU)")
    ap.add_argument("--vessel", metavar="FILE", help="a vessel file (.ssv, docs/vessel-file.md): the ship every point runs "
                    "(default: the example vessel); its stem names the outputs")
    args = ap.parse_args(argv)
    if not os.path.isfile(args.fmu):
        print(f"sweep: {args.fmu} not found (build it with scripts/build-fmu)", file=sys.stderr)
        return 2
    import pandas as pd

    axes = parse_axes(args.param)
    check_axes(args.fmu, axes)
    vessel, prefix = load_vessel(args.vessel, args.fmu)
    points = grid_points(axes)
    if args.serial:
        rows, wall = run_serial(args.fmu, points, vessel)
    else:
        rows, wall = run_dask(args.fmu, points, args.workers, args.scheduler, vessel)
    os.makedirs(args.out, exist_ok=True)
    df = limit_use(pd.DataFrame(rows))
    if args.vessel:
        df.insert(0, "vessel", prefix.removeprefix("sweep_"))
    path = os.path.join(args.out, f"{prefix}.parquet")
    df.to_parquet(path, engine="pyarrow", index=False)
    mode = "serial" if args.serial else (f"scheduler {args.scheduler}" if args.scheduler else f"{args.workers} workers")
    print(f"{len(points)} runs in {wall:.2f} s wall ({mode}): {len(points) / wall:.2f} runs/s -> {path}")
    missing = df[df["not_reached"] != ""]
    if len(missing):  # stored as NaN, with the reason in the not_reached column
        print(f"{len(missing)} run(s) with an indicator not reached (NaN in the table): {missing['not_reached'].iloc[0]}")
    bad = df[df["error"] != ""]
    if len(bad):
        print(f"{len(bad)} run(s) refused: {bad['error'].iloc[0]}")
    if args.plots:
        for p in contour_maps(df, axes, args.out, prefix):
            print(f"map -> {p}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
