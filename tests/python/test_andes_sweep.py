"""ANDES as the external grid (scripts/andes-coupling, docs/andes.md) and the Dask sweep
(scripts/sweep, docs/sweep.md), including the README's runnable examples of both ("## Use it
from your tool": "ANDES", "Dask sweep").
"""
from __future__ import annotations

import importlib
import json
import os
import re
import shlex
import struct
import subprocess

import pytest

from conftest import ROOT

SCRIPTS = ROOT / "scripts"


def load_script(name: str):
    """The package's module behind the command scripts/NAME (electricship.andes_coupling for
    scripts/andes-coupling)."""
    return importlib.import_module("electricship." + name.replace("-", "_"))


def readme_example(subsection: str) -> list[str]:
    """The first ```sh block of README's "### <subsection>" inside "## Use it from your tool"."""
    text = (ROOT / "README.md").read_text()
    section = text.split("\n## Use it from your tool\n", 1)
    assert len(section) == 2, 'README has no "## Use it from your tool" section'
    body = section[1].split("\n## ", 1)[0]
    part = body.split(f"\n### {subsection}\n", 1)
    assert len(part) == 2, f"README: no subsection {subsection!r} under Use it from your tool"
    m = re.search(r"```sh\n(.*?)```", part[1].split("\n### ", 1)[0], re.S)
    assert m, f"README {subsection}: no ```sh example"
    return [ln for ln in m.group(1).splitlines() if ln.strip() and not ln.startswith("#")]


def run_cmd(line: str, *extra: str, cwd=ROOT) -> subprocess.CompletedProcess:
    argv = shlex.split(line) + list(extra)
    proc = subprocess.run(argv, cwd=cwd, capture_output=True, text=True, timeout=300,
                          env=os.environ)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return proc


# --------------------------------------------------------------------------------------------
# ANDES


@pytest.fixture(scope="module")
def coupling():
    return load_script("andes-coupling")


@pytest.fixture(scope="module")
def thruster_start(fmu_path):
    """README's ANDES example (the thruster start at h = 0.02 s) with --json: its numbers."""
    lines = readme_example("ANDES")
    assert len(lines) == 1 and lines[0].startswith("scripts/andes-coupling"), lines
    assert "--step 0.02" in lines[0] and "--scenario start" in lines[0], lines[0]
    return json.loads(run_cmd(lines[0], "--json", "--fmu", str(fmu_path)).stdout)


def test_andes_energy_balance_across_the_interface(thruster_start, coupling, fmu_path):
    a = thruster_start["andes"]
    # at every communication point ANDES delivers exactly the ship's grid.P (same Y, same U)
    assert a["p_match"] < 1e-9
    # within a step each side holds the other's signal: the energies differ by a first-order
    # term (docs/andes.md §4): below 1e-3 at h = 0.02 s, and halved with the step
    rel = (a["e_grid_J"] - a["e_ship_J"]) / a["e_ship_J"]
    assert a["e_ship_J"] > 1.0e6 and abs(rel) < 1e-3, rel
    half = coupling.run(str(fmu_path), "start", 0.01, 0.15, coupled=True)
    rel_half = (half["e_grid_J"] - half["e_ship_J"]) / half["e_ship_J"]
    assert 1.6 < rel / rel_half < 2.4, (rel, rel_half)
    # the dips converge with the step: halving it moves them by less than 1e-3 pu and 0.01 Hz
    assert abs(half["quality.U_min_pu"] - a["quality.U_min_pu"]) < 1e-3
    assert abs(half["quality.U_max_pu"] - a["quality.U_max_pu"]) < 1e-3
    assert abs(half["quality.f_min"] - a["quality.f_min"]) < 0.01
    assert abs(half["quality.f_max"] - a["quality.f_max"]) < 0.01


def test_andes_thruster_start_dips_beside_the_internal_sets(thruster_start):
    i, a = thruster_start["internal"], thruster_start["andes"]
    # the start is seen on the ANDES bus: the frequency dips, the voltage moves off its level
    assert 49.0 < a["quality.f_min"] < 49.9 and 49.0 < i["quality.f_min"] < 49.9
    assert a["quality.U_min_pu"] < 0.99 and a["quality.U_max_pu"] > 1.01
    # the two plant models (different governors and exciters, docs/andes.md §2) agree on the
    # frequency dip within 0.2 Hz and on the voltage rise within 0.01 pu
    assert abs(a["quality.f_min"] - i["quality.f_min"]) < 0.2
    assert abs(a["quality.U_max_pu"] - i["quality.U_max_pu"]) < 0.01


def test_andes_generator_trip_shows_in_pod_torque_and_pms(coupling, fmu_path):
    a = coupling.run(str(fmu_path), "trip", 0.05, 0.15, coupled=True)
    # before the trip the pods carry about rated torque with two sets' capacity known to the PMS
    assert a["M_before"] > 0.9
    assert 3.4e6 < a["available_before_W"] < 3.9e6
    # the trip in ANDES: the capacity halves, the ship's PMS limits, the pods' torque falls
    assert a["limiting_after"]
    assert a["available_after_W"] < 0.55 * a["available_before_W"]
    assert a["M_after_min"] < 0.8 * a["M_before"]
    assert a["quality.f_min"] > 45.0  # the remaining set carries the limited load


# --------------------------------------------------------------------------------------------
# Dask sweep


@pytest.fixture(scope="module")
def sweep():
    return load_script("sweep")


def bits(rows: list[dict]) -> list[tuple]:
    out = []
    for r in rows:
        out.append(tuple((k, struct.pack("<d", v) if isinstance(v, float) else v)
                         for k, v in sorted(r.items()) if k != "instance_runs"))
    return out


def test_sweep_on_two_workers_equals_the_serial_runs_bit_for_bit(sweep, fmu_path):
    from dask.distributed import LocalCluster

    axes = {"plant.K_TR": [0.1, 0.2], "alpha": [0.3, 0.5], "n_online": [1, 2]}
    points = sweep.grid_points(axes)
    # an existing cluster of two workers, reached by its address (--scheduler)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                      silence_logs=40) as cluster:
        assert len(cluster.workers) == 2
        dask_rows, _ = sweep.run_dask(str(fmu_path), points, scheduler=cluster.scheduler_address)
    serial = [sweep.run_point(str(fmu_path), p) for p in points]
    assert all(r["error"] == "" for r in serial), serial
    assert bits(dask_rows) == bits(serial)
    # one instance per worker, reset between its runs: 8 runs on 2 workers reuse them
    assert max(r["instance_runs"] for r in dask_rows) >= 2
    # the runs differ from one another (the reset instance really takes each point's values)
    dc = [r["D_C_L"] for r in serial]
    assert len(set(dc)) >= 4 and all(1.0 < d < 20.0 for d in dc), dc
    # more thruster power, a tighter circle (the paper's Fig. 6)
    by = {(r["plant.K_TR"], r["alpha"], r["n_online"]): r["D_C_L"] for r in serial}
    assert by[(0.2, 0.3, 2)] < by[(0.1, 0.3, 2)]


def test_readme_sweep_example_writes_parquet_and_maps(fmu_path, tmp_path):
    import pandas as pd

    lines = readme_example("Dask sweep")
    assert len(lines) == 1 and lines[0].startswith("scripts/sweep"), lines
    proc = run_cmd(lines[0], "--out", str(tmp_path), "--fmu", str(fmu_path))
    df = pd.read_parquet(tmp_path / "sweep.parquet")
    assert len(df) >= 4 and (df["error"] == "").all()
    assert {"D_C_L", "U_dev_max", "f_dev_max", "I_gen_max_pu"} <= set(df.columns)
    pngs = sorted(tmp_path.glob("sweep_*.png"))
    assert pngs and all(p.stat().st_size > 10_000 for p in pngs), pngs
    assert "runs/s" in proc.stdout


@pytest.mark.parametrize("script", ["sweep", "andes-coupling"])
def test_help_answers_at_once(script, tmp_path):
    proc = subprocess.run([str(SCRIPTS / script), "--help"], capture_output=True, text=True,
                          timeout=60, cwd=tmp_path)
    assert proc.returncode == 0 and "usage" in proc.stdout.lower()
    assert list(tmp_path.iterdir()) == []
