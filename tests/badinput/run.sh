#!/bin/sh
# run.sh - runs every case of the bad-input corpus (cases.txt) with the vsh binary given, and checks how each one fails.
#
# Usage: tests/badinput/run.sh VSH [CASES]
# A case passes when vsh exits with a non-zero status (not a signal), its stderr holds exactly
# one error line "vsh: SUBJECT: REASON" containing the case's subject and reason (other stderr
# lines may only be "[vsh] " progress lines), there is no sanitizer report, and the fresh
# output folder the case writes into (@OUT) is empty afterwards.
set -u
vsh=${1:?usage: run.sh VSH [CASES]}
here=$(cd "$(dirname "$0")" && pwd)
cases=${2:-$here/cases.txt}
files=$here/files
[ -x "$vsh" ] || { echo "run.sh: $vsh: not an executable"; exit 2; }
# OpenImageIO 2.4's PNG reader leaks one string on a truncated PNG (a library leak, see
# tests/test_volume_io.cpp); a sanitizer build of vsh must not fail a case for it.
export LSAN_OPTIONS="suppressions=$here/lsan.supp:print_suppressions=0"
export ASAN_OPTIONS="fast_unwind_on_malloc=0:${ASAN_OPTIONS:-}"
export VSH_SHARED_DIR=/nonexistent

trim() { printf '%s' "$1" | sed 's/^[[:space:]]*//; s/[[:space:]]*$//'; }

total=0 failed=0
work=$(mktemp -d /tmp/vsh_badinput_XXXXXX)
trap 'rm -rf "$work"' EXIT
while IFS='|' read -r id subject reason command; do
    id=$(trim "$id")
    case "$id" in ''|'#'*) continue ;; esac
    subject=$(trim "$subject")
    reason=$(trim "$reason")
    total=$((total + 1))
    out="$work/$id"
    mkdir "$out"
    args=$(trim "$command" | sed "s|@F|$files|g; s|@OUT|$out|g")
    # Leading NAME=VALUE words are the environment of this case.
    envs=""
    set -f
    set -- $args
    set +f
    while [ $# -gt 0 ] && printf '%s' "$1" | grep -q '^[A-Z_][A-Z0-9_]*='; do
        envs="$envs $1"
        shift
    done
    # shellcheck disable=SC2086
    env $envs "$vsh" "$@" >"$work/$id.stdout" 2>"$work/$id.stderr" </dev/null
    status=$?
    problem=""
    errors=$(grep -v '^\[vsh\] ' "$work/$id.stderr")
    lines=$(printf '%s' "$errors" | grep -c '')
    if [ "$status" -eq 0 ]; then
        problem="exit status 0"
    elif [ "$status" -ge 128 ]; then
        problem="killed by signal $((status - 128))"
    elif grep -q -E 'Sanitizer|runtime error:' "$work/$id.stderr"; then
        problem="sanitizer report"
    elif [ "$lines" -ne 1 ]; then
        problem="$lines error lines on stderr, not one"
    elif ! printf '%s' "$errors" | grep -q '^vsh: '; then
        problem="the error line does not start with 'vsh: '"
    elif ! printf '%s' "$errors" | grep -q -F -- "$subject"; then
        problem="the error line does not name '$subject'"
    elif ! printf '%s' "$errors" | grep -q -F -- "$reason"; then
        problem="the error line does not say '$reason'"
    elif [ -n "$(ls -A "$out")" ]; then
        problem="output left behind: $(ls -A "$out" | tr '\n' ' ')"
    fi
    if [ -n "$problem" ]; then
        failed=$((failed + 1))
        echo "FAIL $id: $problem"
        echo "     vsh $(printf '%s' "$args" | sed "s|$files/||g")"
        sed 's/^/     stderr: /' "$work/$id.stderr" | head -n 8
    else
        echo "ok   $id: $(printf '%s' "$errors" | sed "s|$files/||g")"
    fi
done <"$cases"

if [ "$total" -eq 0 ]; then
    echo "badinput: no cases in $cases"
    exit 1
fi
if [ "$failed" -ne 0 ]; then
    echo "badinput: $failed of $total cases FAILED ($vsh)"
    exit 1
fi
echo "badinput: all $total cases fail cleanly ($vsh)"
