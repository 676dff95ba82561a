"""Where the package sits in the repository: ROOT (the checkout: target/, out/, docs/, examples/,
src/), SCRIPTS (scripts/: the commands and scripts/paper-maneuver.csv) and PACKAGE (this folder)."""
from __future__ import annotations

import os

PACKAGE = os.path.dirname(os.path.abspath(__file__))
SCRIPTS = os.path.dirname(PACKAGE)
ROOT = os.path.dirname(SCRIPTS)


if __name__ == "__main__":
    from electricship import venv_python

    venv_python.library_module(__doc__)
