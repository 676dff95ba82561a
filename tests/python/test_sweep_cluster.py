"""The Dask sweep on a cluster that shares no file system with the submitting process
(scripts/sweep --scheduler, docs/sweep.md "On a cluster"): a `dask scheduler` and two
`dask worker` processes started apart, in a working directory that holds no FMU; the FMU reaches
them through Dask (an UploadFile worker plugin), not by its path.
"""
from __future__ import annotations

import os
import shutil
import signal
import struct
import subprocess
import sys
import time
from pathlib import Path

import pytest

from conftest import ROOT

SCRIPTS = ROOT / "scripts"


def bits(rows: list[dict]) -> list[tuple]:
    """Every field of every row, floats as their 8 bytes (instance_runs left out: it counts
    the worker's runs)."""
    return [tuple((k, struct.pack("<d", v) if isinstance(v, float) else v)
                  for k, v in sorted(r.items()) if k != "instance_runs") for r in rows]


@pytest.fixture
def cluster(tmp_path):
    """(scheduler address, the cluster's directory): a scheduler and two single-thread workers,
    each its own process group, cwd a fresh directory; stopped and removed afterwards."""
    from dask.distributed import Client

    home = tmp_path / "cluster"
    home.mkdir()
    sched_file = home / "scheduler.json"
    dask = str(Path(sys.executable).parent / "dask")
    env = {k: v for k, v in os.environ.items() if k != "ELECTRIC_SHIP_FMU"}
    log = open(home / "dask.log", "wb")
    common = dict(cwd=home, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    procs = [subprocess.Popen([dask, "scheduler", "--scheduler-file", str(sched_file), "--port", "0",
                               "--no-dashboard"], **common)]
    try:
        for i in range(2):
            procs.append(subprocess.Popen([dask, "worker", "--scheduler-file", str(sched_file), "--nthreads", "1",
                                           "--nworkers", "1", "--no-dashboard",
                                           "--local-directory", str(home / f"worker{i}")], **common))
        deadline = time.monotonic() + 60
        while not sched_file.is_file() and time.monotonic() < deadline:
            time.sleep(0.1)
        assert sched_file.is_file(), (home / "dask.log").read_text()[-2000:]
        with Client(scheduler_file=str(sched_file), timeout=30) as client:
            client.wait_for_workers(2, timeout=60)
            address = client.scheduler.address
        yield address, home
    finally:
        for p in reversed(procs):
            if p.poll() is None:
                os.killpg(p.pid, signal.SIGTERM)
        for p in procs:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait()
        log.close()
        shutil.rmtree(home, ignore_errors=True)


def test_sweep_on_separate_processes_ships_the_fmu_and_equals_the_local_runs(cluster, fmu_path, tmp_path):
    import pandas as pd

    address, home = cluster
    from electricship import sweep
    points = sweep.grid_points({"plant.K_TR": [0.1, 0.2], "alpha": [0.3, 0.5]})

    # the submitting side's FMU: a copy that is gone before the first run is submitted
    client_dir = tmp_path / "client"
    client_dir.mkdir()
    copy = client_dir / "ElectricShip.fmu"
    shutil.copyfile(fmu_path, copy)

    def opened(dask_worker):
        from electricship import sweep_runs  # the package scripts/sweep uploaded to the worker

        return dask_worker.local_directory, sorted(sweep_runs._INSTANCES), sweep_runs.__file__

    with sweep.dask_client(0, address, str(copy)) as (client, shipped):
        copy.unlink()
        rows, _ = sweep.run_on(client, shipped, points)
        paths = client.run(opened)
    serial = [sweep.run_point(str(fmu_path), p) for p in points]
    assert all(r["error"] == "" for r in serial), serial
    assert bits(rows) == bits(serial)
    assert len({r["D_C_L"] for r in serial}) == 4  # the points really differ
    # every worker that ran a point opened the FMU inside its own local directory, under the
    # name with the FMU's hash; the cluster's working directory never held an FMU of its own
    assert len(paths) == 2
    used = [(local, p) for local, ps, _ in paths.values() for p in ps]
    # the workers run the package scripts/sweep zipped and uploaded, not the client's checkout
    for local, _, module in paths.values():
        assert Path(module).is_relative_to(local) and "electricship.zip" in module, (local, module)
    assert used and sum(r["instance_runs"] == 1 for r in rows) == len(used), (paths, rows)
    for local, p in used:
        assert os.path.dirname(p) == local and os.path.basename(p) == shipped, (local, p)
        assert Path(local).is_relative_to(home / "worker0") or Path(local).is_relative_to(home / "worker1")
    assert shipped.startswith("ElectricShip-") and shipped.endswith(".fmu") and len(shipped) == len("ElectricShip-.fmu") + 16
    assert not list(home.glob("*.fmu"))

    # the command line against the same cluster: the same rows
    out = tmp_path / "out"
    proc = subprocess.run([str(SCRIPTS / "sweep"), "--scheduler", address, "--fmu", str(fmu_path),
                           "--param", "plant.K_TR=0.1,0.2", "--param", "alpha=0.3,0.5", "--out", str(out)],
                          capture_output=True, text=True, timeout=120, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert "MB of FMU shipped" in proc.stderr
    df = pd.read_parquet(out / "sweep.parquet")
    cli = [{k: (v.item() if hasattr(v, "item") else v) for k, v in rec.items() if k in serial[0]}
           for rec in df.to_dict("records")]
    assert bits(cli) == bits(serial)


def test_sweep_refuses_a_worker_of_several_threads_with_the_reason(fmu_path):
    """One FMU instance per worker process serves one run at a time: a worker of two threads
    would run two points on it at once, so the run is refused, saying how to start the worker."""
    from dask.distributed import LocalCluster

    from electricship import sweep
    with LocalCluster(n_workers=1, threads_per_worker=2, processes=True, dashboard_address=None,
                      silence_logs=50) as cluster:
        with pytest.raises(RuntimeError, match=r"runs 2 threads.*--nthreads 1"):
            sweep.run_dask(str(fmu_path), [{"alpha": 0.3}], scheduler=cluster.scheduler_address)
