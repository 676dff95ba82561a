#!/usr/bin/env bash
# Progress lines for the shell commands (scripts/setup, scripts/build-fmu, scripts/test): sourced,
# not run. `with_heartbeat LABEL CMD...` runs CMD (its own output goes where the caller sends it)
# and prints "[LABEL] still running (N s)" every ELECTRICSHIP_PROGRESS_EVERY seconds (default 10)
# until CMD ends, on the stderr the script started with (a caller's `>/dev/null` or `>>log`
# does not swallow it); returns CMD's status. electricship.progress does the same in Python.

if [ "${BASH_SOURCE[0]}" = "$0" ]; then  # run, not sourced: it only explains itself
    sed -n '2,6{s/^# \{0,1\}//;p}' "$0"
    echo
    echo "progress.sh is a module of the scripts above, not a command of its own."
    exit 0
fi

exec {PROGRESS_FD}>&2

with_heartbeat() {
    local label="$1"; shift
    local every="${ELECTRICSHIP_PROGRESS_EVERY:-10}"
    local start=$SECONDS status=0 beat
    # the sleep in the background and killed with the loop, so that no sleep outlives CMD and
    # holds the caller's output open
    ( trap 'kill "$nap" 2>/dev/null; exit 0' TERM
      while :; do
          sleep "$every" & nap=$!
          wait "$nap"
          echo "[$label] still running ($((SECONDS - start)) s)" >&"$PROGRESS_FD"
      done ) &
    beat=$!
    "$@" || status=$?
    kill "$beat" 2>/dev/null
    wait "$beat" 2>/dev/null
    return "$status"
}
