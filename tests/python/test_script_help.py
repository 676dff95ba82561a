"""Every command and module of scripts/ answers --help at once: exit status 0 and a text on
stdout, before it installs, builds or imports anything heavy (the Python ones through
scripts/venv_python.py's help_first, also without .venv), and it writes nothing tracked. A
command's help begins with its usage line, has no sentence cut off, and says what every option
does; the README's command lines agree with the commands."""

from __future__ import annotations

import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SCRIPTS = sorted(p for p in (ROOT / "scripts").iterdir()
                 if p.is_file() and p.suffix not in (".csv", ".txt") and not p.name.startswith("."))


MODULE = "is a module of the scripts above, not a command of its own"
# a paragraph that ends on a comma or a function word was cut off (e.g. by splitlines()[0])
CUT_OFF = re.compile(r"(,|;|\b(the|a|an|and|or|of|to|in|with|by|for|from|at|on|as))$")


def help_of(script: Path) -> str:
    cmd = [str(script)] if script.suffix != ".py" else [sys.executable, str(script)]
    return subprocess.run(cmd + ["--help"], cwd=ROOT, capture_output=True, text=True, timeout=60).stdout


COMMANDS = [p for p in SCRIPTS if MODULE not in help_of(p)]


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


@pytest.mark.parametrize("script", COMMANDS, ids=lambda p: p.name)
def test_command_help_starts_with_usage_says_every_option_and_cuts_no_sentence(script):
    text = help_of(script)
    assert text.strip().splitlines()[0].lower().startswith("usage:"), text[:300]
    assert cut_off_paragraphs(text) == [], text
    assert options_without_help(text) == [], text


def test_readme_validate_estimate_command_lines_parse():
    """Every `scripts/validate-estimate ...` of the README is a command line its parser takes
    (the README once wrote a bare `--family`, which exits 2), and the README names every value
    of --family."""
    sys.path.insert(0, str(ROOT / "scripts"))
    import validate_estimate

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


@pytest.mark.parametrize("script", SCRIPTS, ids=lambda p: p.name)
def test_answers_help_at_once(script):
    before = git_status()
    cmd = [str(script)] if script.suffix != ".py" else [sys.executable, str(script)]
    proc = subprocess.run(cmd + ["--help"], cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert len(proc.stdout.strip()) > 40, proc.stdout
    assert "Traceback" not in proc.stderr
    assert git_status() == before
