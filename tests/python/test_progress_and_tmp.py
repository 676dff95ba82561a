"""Long commands print a progress line at least every ELECTRICSHIP_PROGRESS_EVERY seconds (10 by
default; shortened here so that a short run shows it), and every run removes its temporary
folders: each command runs with TMPDIR set to a fresh folder, which must be empty afterwards
(ANDES's log folders, the sweep's unpacked FMUs and Dask's scratch space were left in /tmp)."""
from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

from conftest import package_env
from electricship import progress

ROOT = Path(__file__).resolve().parents[2]

EVERY = 2.0  # s: the progress interval the runs here are given
# what may pass before a command's first line: the interpreter's start and its imports (numpy,
# fmpy) on a loaded 2-core machine
START = 8.0


def timed_lines(argv: list[str], tmp: Path, **env) -> tuple[list[tuple[float, str]], float, int]:
    """Runs `argv` with TMPDIR = `tmp` and the short progress interval, stdout and stderr merged,
    unbuffered: ([(seconds since the start, line)], the run's seconds, exit status)."""
    tmp.mkdir(exist_ok=True)
    full_env = dict(package_env(), TMPDIR=str(tmp), PYTHONUNBUFFERED="1", ELECTRICSHIP_PROGRESS_EVERY=str(EVERY), **env)
    t0 = time.monotonic()
    proc = subprocess.Popen(argv, cwd=ROOT, env=full_env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    lines = []
    for raw in iter(proc.stdout.readline, b""):
        lines.append((time.monotonic() - t0, raw.decode(errors="replace").rstrip("\n")))
    status = proc.wait(timeout=600)
    return lines, time.monotonic() - t0, status


def gaps(lines: list[tuple[float, str]], end: float) -> list[float]:
    """The silences between the lines, and from the last line to the end (the first line's wait
    is START's)."""
    times = [t for t, _ in lines] + [end]
    return [b - a for a, b in zip(times, times[1:])]


def leftovers(tmp: Path) -> list[str]:
    return sorted(str(p.relative_to(tmp)) for p in tmp.iterdir())


def test_andes_coupling_reports_progress_and_leaves_no_andes_log(fmu_path, tmp_path):
    """`andes-coupling` printed nothing for 190 s (--scenario maneuver) and left a <tmp>/andes-*
    folder with its log per run: the start scenario, the same code path, shorter."""
    lines, end, status = timed_lines([str(ROOT / "scripts" / "andes-coupling"), "--scenario", "start",
                                      "--fmu", str(fmu_path)], tmp_path / "tmp")
    assert status == 0, "\n".join(l for _, l in lines)[-3000:]
    assert end > 2 * EVERY  # long enough to need progress lines
    assert lines and lines[0][0] < START, lines[:2]
    assert max(gaps(lines, end)) < EVERY + 2.0, [(round(t, 1), l) for t, l in lines]
    assert any("still running" in l and "t = " in l for _, l in lines)
    assert leftovers(tmp_path / "tmp") == []


def test_sweep_on_a_local_cluster_leaves_no_scratch_or_unpacked_fmu(fmu_path, tmp_path):
    """The LocalCluster's workers kept their FMU instances unpacked in <tmp>/electricship_* and
    Dask its dask-scratch-space: the run's workers live in a temporary folder of the run."""
    lines, _, status = timed_lines([str(ROOT / "scripts" / "sweep"), "--param", "plant.K_TR=0.1,0.2",
                                    "--param", "alpha=0.3", "--workers", "2", "--fmu", str(fmu_path),
                                    "--out", str(tmp_path / "out")], tmp_path / "tmp")
    assert status == 0, "\n".join(l for _, l in lines)[-3000:]
    assert (tmp_path / "out" / "sweep.parquet").is_file()
    assert leftovers(tmp_path / "tmp") == []


def test_trial_and_fmpy_example_leave_nothing(fmu_path, tmp_path):
    for argv in (["-m", "electricship.run_trial", "--maneuver", "turning", "--no-plots", "--fmu", str(fmu_path),
                  "--out", str(tmp_path / "out")], [str(ROOT / "examples" / "fmpy_run.py")]):
        lines, _, status = timed_lines([sys.executable, *argv], tmp_path / "tmp")
        assert status == 0, "\n".join(l for _, l in lines)[-3000:]
        assert leftovers(tmp_path / "tmp") == [], argv


def test_shell_heartbeat_every_interval_and_none_after_the_command(tmp_path):
    """scripts/electricship/progress.sh (scripts/setup's pip install, build-fmu's cargo, scripts/test's
    stages): a line every interval while the command runs, on the script's stderr even where the
    command's output is sent away, its status kept, and no sleep left holding the output open."""
    script = (f"source {ROOT / 'scripts' / 'electricship' / 'progress.sh'}; with_heartbeat demo sleep 5.2 >/dev/null; "
              "echo status $?; with_heartbeat demo false; echo status $?")
    lines, end, status = timed_lines(["bash", "-c", script], tmp_path / "tmp")
    assert status == 0
    beats = [t for t, l in lines if l.startswith("[demo] still running")]
    assert 1 <= len(beats) <= 2 and beats[0] < EVERY + 1.0, lines  # at 2 s and 4 s of the 5.2 s
    assert [l for _, l in lines if l.startswith("status")] == ["status 0", "status 1"]
    assert end < 5.2 + 1.5, end  # the heartbeat's sleep does not outlive the command


def test_python_progress_run_passes_output_and_beats(capfd):
    """electricship.progress's run (suction_figures' cargo build): the child's stdout returned,
    a first line at once and one every interval on stderr."""
    t0 = time.monotonic()
    res = progress.run([sys.executable, "-c", "import time; time.sleep(2.5); print('done')"], "demo", every=1.0)
    took = time.monotonic() - t0
    assert res.stdout == "done\n"
    err = capfd.readouterr().err.splitlines()
    beats = sum("demo: still running" in l for l in err)
    assert err[0] == "demo ..." and 2 <= beats <= int(took), (err, took)
