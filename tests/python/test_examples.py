"""The README's "Use it from your tool" examples run as a user runs them (a child process each)
and give the numbers the FMU gives through fmpy's FMU2Slave. examples/libcosim_osp.py and
examples/ssp_run.py are run by test_osp.py and test_ssp.py; every example answers --help."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = sorted((ROOT / "examples").glob("*.py"))


def run(script: str, *args: str) -> subprocess.CompletedProcess:
    proc = subprocess.run([sys.executable, str(ROOT / "examples" / script), *args],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-4000:]
    return proc


def readme_example_commands() -> list[tuple[str, str]]:
    """Every example command of the README: (interpreter as written, script)."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    return re.findall(r"`(\S*python3?) (examples/\S+\.py)", text)


def test_the_readme_runs_every_example_with_an_interpreter_that_has_its_packages():
    """From a fresh shell (no activated venv, the system's PATH), the interpreter each README
    command names imports what the examples import: a bare `python` fails there (Debian has no
    `python`, and python3 has no fmpy)."""
    commands = readme_example_commands()
    assert {s for _, s in commands} == {f"examples/{p.name}" for p in EXAMPLES}, commands
    env = {"PATH": "/usr/local/bin:/usr/bin:/bin", "HOME": str(Path.home())}
    for interpreter, script in commands:
        proc = subprocess.run(["bash", "-c", f"{interpreter} -c 'import fmpy, libcosimpy, ecospy'"],
                              cwd=ROOT, env=env, capture_output=True, text=True, timeout=120)
        assert proc.returncode == 0, (interpreter, script, proc.stderr[-2000:])


@pytest.mark.parametrize("script", [p.name for p in EXAMPLES])
def test_every_example_answers_help(script):
    assert "Usage" in run(script, "--help").stdout


def test_the_fmpy_example_runs_the_paper_maneuver(fmu_path):
    result = json.loads(run("fmpy_run.py", "--json").stdout.strip().splitlines()[-1])
    table = np.genfromtxt(ROOT / "scripts" / "paper-maneuver.csv", delimiter=",", names=True, deletechars="")
    assert result["time"] == float(table["time"][-1])
    end = result["end"]
    # the ship turned to starboard under the bow thruster and the FMU measured its circle
    assert end["ship.psi"] > 1.0 and end["ship.y"] > 0.0
    assert end["maneuver.turning_diameter"] > 0.0
    assert 45.0 < end["quality.f_min"] < 50.0


def test_the_fmpy_example_prints_units_and_not_reached_never_a_bare_zero(fmu_path):
    """Issue 20, item 1: every printed figure carries its unit; an indicator the FMU has not reached
    (it outputs 0 m, with maneuver.time_90 / time_180 = -1 s) reads "not reached" with the heading
    turned, never "maneuver.advance 0"."""
    out = run("fmpy_run.py").stdout.splitlines()
    lines = {ln.split()[0]: ln.split(None, 1)[1] for ln in out if ln.startswith("  ")}
    result = json.loads(run("fmpy_run.py", "--json").stdout.strip().splitlines()[-1])["end"]
    assert set(lines) == set(result)
    units = ("m", "s", "rad", "Hz", "N", "m/s", "rad/s")
    for name, text in lines.items():
        assert text.startswith("not reached (") or text.split()[-1] in units, (name, text)
    for name, crossing, degrees in (("maneuver.advance", "maneuver.time_90", 90),
                                    ("maneuver.transfer", "maneuver.time_90", 90),
                                    ("maneuver.tactical_diameter", "maneuver.time_180", 180)):
        if result[crossing] < 0:  # the FMU's own marker: not reached
            assert result[name] == 0.0 and lines[name].startswith("not reached (heading turned only "), lines[name]
            turned = float(lines[name].split("heading turned only ")[1].split()[0])
            assert 0.0 < turned < degrees and f"of {degrees} by t = " in lines[name], lines[name]
        else:
            assert lines[name].endswith(" m") and result[name] != 0.0, lines[name]
    # the paper's maneuver ends before 90 degrees (issue 20 saw "maneuver.advance 0"): the case is exercised
    assert result["maneuver.time_90"] < 0


def test_the_ecos_example_ends_where_fmpy_ends(fmu_path, new_sim):
    result = json.loads(run("ecos_run.py", "--json").stdout.strip().splitlines()[-1])
    sim = new_sim()
    sim.initialize()
    sim.set("propulsion[1].alpha_set", 0.3)
    sim.set("propulsion[2].alpha_set", 0.3)
    for _ in range(40):
        sim.step(0.5)
    assert result["time"] == pytest.approx(20.0, rel=1e-12)
    assert result["end"] == {name: sim.get(name) for name in result["end"]}


def readme_snippet(heading: str) -> str:
    """The first ```python block after the README's `heading`."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    return text.split(heading, 1)[1].split("```python\n", 1)[1].split("```", 1)[0]


def test_the_readme_libcosim_snippet_is_quiet(fmu_path):
    """The README's libcosim snippet printed 110 lines of libcosim's DEBUG log; it sets the log
    level to ERROR and prints nothing, and says how to get the log back."""
    run("libcosim_osp.py")  # builds target/examples/Telegraph.fmu, which the configuration names
    code = readme_snippet("### libcosim (OSP)")
    assert "log_output_level(CosimLogLevel.ERROR)" in code
    proc = subprocess.run([sys.executable, "-c", code + "\nassert ex.status().current_time == 20 * 10**9\n"],
                          cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert (proc.stdout + proc.stderr).strip() == "", (proc.stdout + proc.stderr)[:2000]
    # and without the level, the log the README warns of: libcosim's default is verbose
    loud = code.replace("log_output_level(CosimLogLevel.ERROR)", "pass")
    proc = subprocess.run([sys.executable, "-c", loud], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert len((proc.stdout + proc.stderr).splitlines()) > 50
