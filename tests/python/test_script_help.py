"""Every command of scripts/ and every module of the package electricship (scripts/electricship/)
answers --help at once: exit status 0 and a text on stdout, before it installs, builds or imports
anything heavy (the modules through electricship/venv_python.py's help_first, also without .venv),
and it writes nothing tracked. A command's help begins with its usage line, has no sentence cut
off, and says what every option does; the README's command lines agree with the commands. No
sys.path edit in scripts/, tests/ or examples/: the package is imported by its name."""

from __future__ import annotations

import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import package_env

ROOT = Path(__file__).resolve().parents[2]
PACKAGE = ROOT / "scripts" / "electricship"
# the commands: every file of scripts/ but the requirements, the table, the package's metadata
SCRIPTS = sorted(p for p in (ROOT / "scripts").iterdir()
                 if p.is_file() and p.suffix not in (".csv", ".txt", ".toml") and not p.name.startswith("."))
# the package's modules, each run as `python -m electricship.<name>`
MODULES = sorted(p.stem for p in PACKAGE.glob("*.py") if p.stem != "__init__")
ENTRIES = [(p.name, (str(p),)) for p in SCRIPTS] + [(f"-m electricship.{m}", (sys.executable, "-m", f"electricship.{m}"))
                                                     for m in MODULES]


MODULE = "is a module of the scripts above, not a command of its own"
# a paragraph that ends on a comma or a function word was cut off (e.g. by splitlines()[0])
CUT_OFF = re.compile(r"(,|;|\b(the|a|an|and|or|of|to|in|with|by|for|from|at|on|as))$")


def run_help(cmd: tuple[str, ...]) -> subprocess.CompletedProcess:
    return subprocess.run([*cmd, "--help"], cwd=ROOT, env=package_env(), capture_output=True, text=True, timeout=60)


def help_of(cmd: tuple[str, ...]) -> str:
    return run_help(cmd).stdout


HELPS = {name: help_of(cmd) for name, cmd in ENTRIES}
COMMANDS = [(name, cmd) for name, cmd in ENTRIES if MODULE not in HELPS[name]]


def cut_off_paragraphs(text: str) -> list[str]:
    """The paragraphs of a help text whose last line ends mid-sentence."""
    paras = (p.rstrip().splitlines()[-1].strip() for p in re.split(r"\n\s*\n", text.strip()) if p.strip())
    return [last for last in paras if CUT_OFF.search(last)]


def options_without_help(text: str) -> list[str]:
    """The options of an argparse help's option list that have no help text (neither on
    their line nor on an indented line under it)."""
    m = re.search(r"\n(?:options|optional arguments):\n(.*?)(?:\n\n|\Z)", text, re.S)
    if not m:
        return []
    lines = m.group(1).splitlines()
    bare = []
    for i, line in enumerate(lines):
        if not line.startswith("  -"):
            continue
        on_line = re.search(r"\S\s{2,}\S", line.strip())
        below = i + 1 < len(lines) and re.match(r"\s{6,}[^\s-]", lines[i + 1])
        if not (on_line or below):
            bare.append(line.strip())
    return bare


def test_the_help_checks_catch_what_they_look_for():
    cut = "usage: x [--fmu FMU]\n\nWall time of runs against simulated time, tolerance and the\n"
    assert cut_off_paragraphs(cut) == ["Wall time of runs against simulated time, tolerance and the"]
    assert cut_off_paragraphs("usage: x\n\nCalibrates C_66 (quadratic yaw damping,\n")
    assert not cut_off_paragraphs("usage: x\n\nCalibrates C_66 (quadratic yaw damping).\n")
    opts = "usage: x\n\noptions:\n  -h, --help   show this\n  --fmu FMU\n  --out OUT    where\n  --scenario {a,b}\n" \
           "                the run\n"
    assert options_without_help(opts) == ["--fmu FMU"]


@pytest.mark.parametrize("name", [name for name, _ in COMMANDS])
def test_command_help_starts_with_usage_says_every_option_and_cuts_no_sentence(name):
    text = HELPS[name]
    assert text.strip().splitlines()[0].lower().startswith("usage:"), text[:300]
    assert cut_off_paragraphs(text) == [], text
    assert options_without_help(text) == [], text


def test_readme_validate_estimate_command_lines_parse():
    """Every `scripts/validate-estimate ...` of the README is a command line its parser takes
    (the README once wrote a bare `--family`, which exits 2), and the README names every value
    of --family."""
    from electricship import validate_estimate

    readme = " ".join((ROOT / "README.md").read_text().split())
    lines = re.findall(r"`scripts/validate-estimate([^`]*)`", readme)
    assert any("--family" in ln for ln in lines), lines
    for line in lines:
        validate_estimate.parser().parse_args(shlex.split(line))  # SystemExit(2) if not
    for family in validate_estimate.FAMILIES:
        assert f"--family {family}" in readme, family


def test_readme_says_what_cargo_reports_for_the_importer_tests_without_the_fmu():
    """Without the built FMU the importer tests return early and cargo reports them as passed;
    their message is on stderr, which cargo shows with --nocapture only: the README says so,
    quoting the message the tests print."""
    readme = " ".join((ROOT / "README.md").read_text().split())
    source = (ROOT / "tests" / "fmi-import" / "tests" / "import.rs").read_text()
    m = re.search(r"`(SKIPPED: [^`…]*)…", readme)
    assert m, "README does not quote the importer tests' SKIPPED message"
    assert m.group(1).split(":")[0] + ":" in source and "eprintln!" in source
    assert "--nocapture" in readme and "ok" in readme.split("SKIPPED", 1)[0][-400:]
    assert "-p fmi-import-test -- --nocapture" in readme


def git_status() -> str:
    return subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=ROOT,
                          capture_output=True, text=True).stdout


@pytest.mark.parametrize("name,cmd", ENTRIES, ids=[name for name, _ in ENTRIES])
def test_answers_help_at_once(name, cmd):
    before = git_status()
    proc = run_help(cmd)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert len(proc.stdout.strip()) > 40, proc.stdout
    assert "Traceback" not in proc.stderr
    assert git_status() == before


@pytest.mark.parametrize("script", SCRIPTS, ids=lambda p: p.name)
def test_every_command_of_scripts_has_a_usage_line_first(script):
    """scripts/<name> are commands, each of them: no module of the package left beside them, and
    every --help (scripts/setup's and scripts/test's too) starts with argparse's `usage:`."""
    text = HELPS[script.name]
    assert MODULE not in text, text
    assert text.strip().splitlines()[0].startswith("usage: "), text[:300]


SYS_PATH_EDIT = re.compile(r"sys\.path\s*(\.\s*(insert|append|extend|remove)\b|\[[^\]]*\]\s*=|\s*[+]?=)|site\.addsitedir")


def sys_path_edits(text: str) -> list[str]:
    """The lines of a source that change the import path (an insert, append or extend of the
    path list, an assignment to it or to a slice of it, or the site module's addsitedir)."""
    return [ln.strip() for ln in text.splitlines() if SYS_PATH_EDIT.search(ln)]


def test_the_sys_path_check_catches_what_it_looks_for():
    sp = "sys" + ".path"  # spelled apart, so that this test's own source has no edit to find
    assert sys_path_edits(f"import sys\n{sp}.insert(0, HERE)\nx = 1\n") == [f"{sp}.insert(0, HERE)"]
    assert sys_path_edits(f"{sp}.append(p)") and sys_path_edits(f"{sp}[:0] = [p]")
    assert sys_path_edits(f"{sp} = [p] + {sp}") and sys_path_edits("site." + "addsitedir(d)")
    assert not sys_path_edits(f"print({sp})\n# no {sp} edit here\n")


def test_no_sys_path_edit_in_scripts_tests_or_examples():
    """The package is imported by its name (installed by scripts/setup; pytest.ini's pythonpath
    for the tests): no source of scripts/, tests/ or examples/ edits sys.path to reach it."""
    found = []
    for top in ("scripts", "tests", "examples"):
        for path in sorted((ROOT / top).rglob("*")):
            if not path.is_file() or "target" in path.parts or path.suffix in (".fmu", ".csv", ".png", ".so"):
                continue
            try:
                text = path.read_text()
            except UnicodeDecodeError:
                continue
            if path.suffix == ".py" or text.startswith("#!"):
                found += [f"{path.relative_to(ROOT)}: {ln}" for ln in sys_path_edits(text)]
    assert found == [], found


def test_the_package_imports_by_its_name_from_an_installed_venv(tmp_path):
    """scripts/setup's editable install: .venv's Python imports electricship and its modules
    from another working directory with PYTHONPATH unset."""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    code = "import electricship.trials, electricship.run_trial, electricship.sweep; print(electricship.__name__)"
    proc = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True,
                          timeout=60)
    assert proc.returncode == 0 and proc.stdout.strip() == "electricship", proc.stderr[-2000:]


def test_every_command_answers_help_before_setup(tmp_path):
    """A checkout before scripts/setup (scripts/ copied where there is no .venv, PYTHONPATH unset,
    no .venv on PATH): every command's --help still answers at once with its usage line, from
    python3 and the entry point's own checkout."""
    import shutil

    if shutil.which("python3") is None:
        pytest.skip("no python3 on PATH")
    shutil.copytree(ROOT / "scripts", tmp_path / "scripts", ignore=shutil.ignore_patterns("__pycache__", "*.egg-info"))
    path = os.pathsep.join(d for d in os.environ.get("PATH", "").split(os.pathsep) if ".venv" not in d)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")} | {"PATH": path}
    for script in SCRIPTS:
        proc = subprocess.run([str(tmp_path / "scripts" / script.name), "--help"], cwd=tmp_path, env=env,
                              capture_output=True, text=True, timeout=60)
        assert proc.returncode == 0, (script.name, proc.stderr[-2000:])
        assert proc.stdout.strip().splitlines()[0].startswith("usage: "), (script.name, proc.stdout[:300])
    assert not (tmp_path / ".venv").exists()
