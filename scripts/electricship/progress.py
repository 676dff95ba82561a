"""Progress lines for the commands that run longer than 10 s: a child process whose own output
goes through, and a line of ours after every `every` seconds of silence; or a heartbeat around
work done in this process.

    run(["cargo", "run", ...], "building suction-curves")  -> CompletedProcess (stdout captured)
    with heartbeat("ANDES: the maneuver"): ...             -> a line every 10 s until the block ends
"""
from __future__ import annotations

if __name__ == "__main__":
    from electricship import venv_python

    venv_python.library_module(__doc__)

import contextlib
import os
import subprocess
import sys
import threading
import time

# s: the longest silence a command allows itself (the tests shorten it to check a short run)
EVERY = float(os.environ.get("ELECTRICSHIP_PROGRESS_EVERY", "10"))


@contextlib.contextmanager
def heartbeat(what: str, every: float | None = None, stream=None, status=None):
    """Prints '<what>: still running (N s)' every `every` seconds (default EVERY) until the block
    ends, with `status()` appended where given (e.g. the simulated time reached); the first line
    at once, so a reader knows what the wait is for."""
    out = stream or sys.stdout
    every = EVERY if every is None else every
    start = time.monotonic()
    stop = threading.Event()
    print(f"{what} ...", file=out, flush=True)

    def beat():
        while not stop.wait(every):
            more = f", {status()}" if status else ""
            print(f"{what}: still running ({time.monotonic() - start:.0f} s{more})", file=out, flush=True)

    t = threading.Thread(target=beat, daemon=True)
    t.start()
    try:
        yield
    finally:
        stop.set()
        t.join()


def run(cmd, what: str, every: float | None = None, **kw) -> subprocess.CompletedProcess:
    """Runs `cmd` with its stdout captured (returned as text) and its stderr passed through (cargo
    and pip print their progress there), under a heartbeat; raises CalledProcessError on failure."""
    with heartbeat(what, every, stream=sys.stderr):
        res = subprocess.run(cmd, stdout=subprocess.PIPE, text=True, **kw)
    if res.returncode != 0:
        raise subprocess.CalledProcessError(res.returncode, cmd, res.stdout)
    return res
