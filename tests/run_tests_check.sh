#!/bin/sh
# run_tests_check.sh - checks tests/run_tests.sh's verdicts on stand-in programs: 0 passes, 77 skips (with its reason, not failing the run), any other status fails.
#
# Usage: sh tests/run_tests_check.sh  (from the repository root; prints one line per check and
# exits 1 if any check fails).  The stand-ins are tiny shell scripts in a temporary folder that
# exit with the status under test, so the runner is checked without building anything.
set -u
runner=$(cd "$(dirname "$0")" && pwd)/run_tests.sh
dir=$(mktemp -d "${TMPDIR:-/tmp}/run_tests_check.XXXXXX") || {
    echo "run_tests_check: cannot make a temporary folder under ${TMPDIR:-/tmp}" >&2
    exit 1
}
trap 'rm -rf "$dir"' EXIT
bad=0

# A stand-in program: name, then the shell commands it runs.
prog() {
    printf '#!/bin/sh\n%s\n' "$2" > "$dir/$1"
    chmod +x "$dir/$1"
}
prog pass 'echo "all good"; exit 0'
prog skip_why 'echo "SKIPPED: the AVX2 loop (no AVX2); the rest passed"; exit 77'
prog skip_mute 'exit 77'
prog fail1 'echo "assertion failed"; exit 1'
prog fail2 'exit 2'
prog fail78 'echo "SKIPPED: not a skip: 78 is not 77"; exit 78'
prog segv 'kill -SEGV $$'

# expect WHAT WANT_STATUS PATTERN... : run the runner on the programs named in $progs, then check
# its exit status and that each PATTERN (grep -E) is in its output.
expect() {
    what=$1 want=$2
    shift 2
    out=$(cd "$dir" && sh "$runner" 2 "$dir/logs" "check" $progs 2>&1)
    got=$?
    ok=1
    [ "$got" -eq "$want" ] || ok=0
    for pat in "$@"; do
        printf '%s\n' "$out" | grep -Eq -- "$pat" || { ok=0; echo "   missing: $pat"; }
    done
    if [ "$ok" -eq 1 ]; then
        echo "ok: $what (exit status $got)"
    else
        echo "FAILED: $what: exit status $got, wanted $want; the runner printed:"
        printf '%s\n' "$out" | sed 's/^/   | /'
        bad=1
    fi
}

progs="./pass"
expect "a pass alone passes" 0 '== \./pass: passed' 'check: all 1 programs passed'
progs="./pass ./skip_why ./skip_mute"
expect "skips do not fail the run and are counted apart, each with its reason" 0 \
    '== \./skip_why: SKIPPED \(the AVX2 loop \(no AVX2\); the rest passed\)' \
    '== \./skip_mute: SKIPPED \(no reason given\)' \
    'check: 2 skipped \(exit status 77\), not passed:' \
    '^  skip_why: the AVX2 loop' '^  skip_mute: no reason given' \
    'check: 1 of 3 programs passed, 2 skipped'
for f in fail1 fail2 fail78 segv; do
    progs="./pass ./skip_why ./$f"
    expect "$f fails the run, a skip beside it notwithstanding" 1 "== \./$f: FAILED \(exit status [0-9]+\)" \
        "check: FAILED: $f\$" '== \./skip_why: SKIPPED'
done
progs="./segv"
expect "a signal is a failure (128 + 11)" 1 '== \./segv: FAILED \(exit status 139\)'

[ "$bad" -eq 0 ] && echo "run_tests_check: every check passed" || echo "run_tests_check: FAILED"
exit "$bad"
