"""Re-executes a module of the package under the project's .venv Python (made by scripts/setup)
when it was started by another one, so that `python3 -m electricship.<module>` works without
activating the venv; and answers --help before the heavy imports."""
from __future__ import annotations

import os
import sys

VENV = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))), ".venv")


def ensure() -> None:
    """Under another Python than .venv's: runs the same module (`-m electricship.<module>`, its
    name from __main__'s spec) with the same arguments under .venv's Python instead."""
    python = os.path.join(VENV, "bin", "python")
    if os.path.exists(python) and os.path.realpath(sys.prefix) != os.path.realpath(VENV):
        spec = getattr(sys.modules.get("__main__"), "__spec__", None)
        target = ["-m", spec.name] if spec is not None and spec.name else [sys.argv[0]]
        os.execv(python, [python, *target, *sys.argv[1:]])


def help_first(doc: str | None) -> None:
    """Answers -h/--help at once, before the calling script imports numpy, fmpy or the like:
    under the project's .venv (re-executed there when it exists) the script's own help follows;
    without a .venv (before scripts/setup) it prints the script's docstring and exits."""
    if not {"-h", "--help"} & set(sys.argv[1:]):
        return
    ensure()
    if os.path.realpath(sys.prefix) != os.path.realpath(VENV):
        print(usage_first(doc))
        print("\n(the full option list once scripts/setup has made .venv)")
        sys.exit(0)


def usage_first(doc: str | None) -> str:
    """A command's docstring as its help: its "Usage:" line (with the indented lines that
    continue it) first, as "usage: ..." like argparse's, then the rest."""
    lines = (doc or "").strip().splitlines()
    for i, line in enumerate(lines):
        if line.startswith("Usage:"):
            j = i + 1
            while j < len(lines) and lines[j].startswith(" ") and lines[j].strip():
                j += 1
            return "\n".join(["usage:" + line[len("Usage:"):], *lines[i + 1:j], "", *lines[:i], *lines[j:]]).rstrip()
    return "\n".join(lines)


def library_module(doc: str | None) -> None:
    """For a module of the package that the commands import: run as a command it only explains itself."""
    print((doc or "").strip())
    print(f"\n{os.path.basename(sys.argv[0])} is a module of the scripts above, not a command of its own.")
    sys.exit(0)


if __name__ == "__main__":
    library_module(__doc__)
