#!/bin/sh
# run_tests.sh - runs test programs JOBS at a time (make test, make c-test), one line per program, the whole output of each that fails, and a non-zero exit if any failed.
#
# Usage: tests/run_tests.sh JOBS LOGDIR LABEL PROGRAM...
# Each PROGRAM runs with no arguments, stdin from /dev/null, stdout and stderr into
# LOGDIR/<name>.log (kept: the output of a passing program is there to read).  Its exit status
# says what happened: 0 passed; 77 (the automake convention) skipped - all of it, or a part,
# and nothing that ran failed - with the reason on lines of its output that start "SKIPPED: ";
# anything else (1, a signal's 128 + n, no status at all) FAILED.  As each one ends it prints
# "== PROGRAM: passed in N s", "== PROGRAM: SKIPPED (reason) in N s" or "== PROGRAM: FAILED
# (exit status S) in N s" (one short line, so lines of programs running side by side do not
# mix).  At the end every failed program's log is printed whole, then "LABEL: FAILED: ..."
# naming them, and the exit status is 1; otherwise the summary counts the passed and the
# skipped programs apart, names each skip with its reason, and the exit status is 0 (a skip is
# not a failure, and not a pass either).
# The programs write no shared files (the C++ tests make their own mkdtemp folders), so they
# can run side by side; JOBS=1 runs them one after another in the order given.
set -u
jobs=${1:?usage: run_tests.sh JOBS LOGDIR LABEL PROGRAM...}
logdir=${2:?usage: run_tests.sh JOBS LOGDIR LABEL PROGRAM...}
label=${3:?usage: run_tests.sh JOBS LOGDIR LABEL PROGRAM...}
shift 3
[ $# -gt 0 ] || { echo "run_tests.sh: no programs given"; exit 2; }
case "$jobs" in ''|*[!0-9]*|0) echo "run_tests.sh: JOBS must be a whole number above 0, not '$jobs'"; exit 2 ;; esac
mkdir -p "$logdir"
for t in "$@"; do
    [ -x "$t" ] || { echo "run_tests.sh: $t: not an executable"; exit 2; }
    rm -f "$logdir/$(basename "$t").log" "$logdir/$(basename "$t").status"
done

# One program: its log, then its exit status in a file of its own (read below).
export RUN_TESTS_LOGDIR="$logdir"
printf '%s\n' "$@" | xargs -P "$jobs" -n 1 sh -c '
    t=$1 name=$(basename "$1") t0=$(date +%s)
    "$t" > "$RUN_TESTS_LOGDIR/$name.log" 2>&1 < /dev/null
    status=$?
    echo "$status" > "$RUN_TESTS_LOGDIR/$name.status"
    if [ "$status" -eq 0 ]; then
        echo "== $t: passed in $(( $(date +%s) - t0 )) s"
    elif [ "$status" -eq 77 ]; then
        why=$(sed -n "s/^SKIPPED: //p" "$RUN_TESTS_LOGDIR/$name.log" | tr "\n" " " | sed "s/ *\$//")
        echo "== $t: SKIPPED (${why:-no reason given}) in $(( $(date +%s) - t0 )) s"
    else
        echo "== $t: FAILED (exit status $status) in $(( $(date +%s) - t0 )) s"
    fi' run_one

failed="" skipped="" n_skipped=0
for t in "$@"; do
    name=$(basename "$t")
    status=$(cat "$logdir/$name.status" 2>/dev/null || echo "none")
    if [ "$status" = 77 ]; then
        why=$(sed -n 's/^SKIPPED: //p' "$logdir/$name.log" | tr '\n' ' ' | sed 's/ *$//')
        skipped="$skipped
  $name: ${why:-no reason given}"
        n_skipped=$((n_skipped + 1))
    elif [ "$status" != 0 ]; then
        echo "---- $t (exit status $status): its output ($logdir/$name.log)"
        cat "$logdir/$name.log" 2>/dev/null
        failed="$failed $name"
    fi
done
[ -z "$skipped" ] || echo "$label: $n_skipped skipped (exit status 77), not passed:$skipped"
if [ -n "$failed" ]; then
    echo "$label: FAILED:$failed"
    exit 1
fi
if [ "$n_skipped" -gt 0 ]; then
    echo "$label: $(($# - n_skipped)) of $# programs passed, $n_skipped skipped ($jobs at a time; their output in $logdir)"
else
    echo "$label: all $# programs passed ($jobs at a time; their output in $logdir)"
fi
