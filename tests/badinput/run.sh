#!/bin/sh
# run.sh - runs every case of the bad-input corpus (cases.txt) with the vsh binary given, and checks how each one fails.
#
# Usage: [BADINPUT_JOBS=N] tests/badinput/run.sh VSH [CASES]
# BADINPUT_JOBS (default 1): how many cases run at once; each case has its own output folder and
# output files, and the report lists the cases in corpus order whatever N is.
# A case passes when vsh exits with a non-zero status (not a signal), its stderr holds exactly
# one error line "vsh: SUBJECT: REASON" containing the case's subject and reason (other stderr
# lines may only be "[vsh] " progress lines), there is no sanitizer report, and the fresh
# output folder the case writes into (@OUT) is empty afterwards.
#
# Leading words of a case's command: NAME=VALUE sets the environment; @ULIMIT_V=KB runs vsh under
# that address-space limit (ulimit -v; such cases are skipped for a sanitizer build, whose shadow
# memory needs terabytes of address space); @OR_SUCCESS also passes a run that exits 0 with no
# error line (a low-memory case where the limit happens to be enough).
set -u
vsh=${1:?usage: run.sh VSH [CASES]}
here=$(cd "$(dirname "$0")" && pwd)
cases=${2:-$here/cases.txt}
files=$here/files
[ -x "$vsh" ] || { echo "run.sh: $vsh: not an executable"; exit 2; }
# OpenImageIO 2.4's PNG reader leaks one string on a truncated PNG (a library leak, see
# tests/test_volume_io.cpp); a sanitizer build of vsh must not fail a case for it.  The
# suppressions (lsan.supp) match frames inside libraries built without frame pointers, which
# only the slow unwinder on every malloc (fast_unwind_on_malloc=0) records; that unwinder also
# doubles a sanitizer vsh's start (0.7 to 1.4 CPU s here, before the case does anything).  So a
# sanitizer case runs first with the fast unwinder and its suppressions listed; a case whose
# stderr then shows LeakSanitizer at work (a leak report, or a suppression used) runs again the
# slow way, and that run decides it, exactly as if every case ran the slow way.
asan_user=${ASAN_OPTIONS:-}
LSAN_FIRST="suppressions=$here/lsan.supp:print_suppressions=1"
LSAN_FULL="suppressions=$here/lsan.supp:print_suppressions=0"
ASAN_FULL="fast_unwind_on_malloc=0:$asan_user"
export VSH_SHARED_DIR=/nonexistent

trim() { printf '%s' "$1" | sed 's/^[[:space:]]*//; s/[[:space:]]*$//'; }

jobs=${BADINPUT_JOBS:-1}
case "$jobs" in ''|*[!0-9]*|0) echo "run.sh: BADINPUT_JOBS must be a whole number above 0, not '$jobs'"; exit 2 ;; esac
sanitized=0
if readelf -d "$vsh" 2>/dev/null | grep -q 'NEEDED.*lib[a-z]*san\.so'; then
    sanitized=1
fi
work=$(mktemp -d /tmp/vsh_badinput_XXXXXX)
trap 'rm -rf "$work"' EXIT

# One run of vsh for the case being run ($id, $limit, $envs set): LSAN_OPTIONS $1, ASAN_OPTIONS
# $2, then vsh's arguments; its stdout and stderr into $work/$id.stdout and .stderr.
run_vsh() {
    lsan=$1 asan=$2
    shift 2
    # shellcheck disable=SC2086
    if [ -n "$limit" ]; then
        (ulimit -v "$limit" && exec env LSAN_OPTIONS="$lsan" ASAN_OPTIONS="$asan" $envs "$vsh" "$@") \
            >"$work/$id.stdout" 2>"$work/$id.stderr" </dev/null
    else
        env LSAN_OPTIONS="$lsan" ASAN_OPTIONS="$asan" $envs "$vsh" "$@" >"$work/$id.stdout" 2>"$work/$id.stderr" </dev/null
    fi
}

# One case: its id, subject, reason and command (the fields of its line).  Prints its report
# lines; returns 0 when it passed, 1 when it failed, 2 when it was skipped, 3 when it is a
# low-memory case that succeeded within its limit.
run_case() {
    id=$1 subject=$2 reason=$3 command=$4
    out="$work/$id"
    mkdir "$out"
    args=$(trim "$command" | sed "s|@F|$files|g; s|@OUT|$out|g")
    # Leading NAME=VALUE words are the environment of this case; @ words its run (see the top).
    envs="" limit="" may_succeed=0
    set -f
    set -- $args
    set +f
    while [ $# -gt 0 ]; do
        case "$1" in
        @ULIMIT_V=*) limit=${1#@ULIMIT_V=} ;;
        @OR_SUCCESS) may_succeed=1 ;;
        *) printf '%s' "$1" | grep -q '^[A-Z_][A-Z0-9_]*=' || break
           envs="$envs $1" ;;
        esac
        shift
    done
    if [ -n "$limit" ] && [ "$sanitized" -eq 1 ]; then
        echo "skip $id: an address-space limit cannot be applied to a sanitizer build"
        return 2
    fi
    note=""
    run_vsh "$LSAN_FIRST" "$asan_user" "$@"
    status=$?
    if [ "$sanitized" -eq 1 ] && grep -q -E 'LeakSanitizer|Suppressions used' "$work/$id.stderr"; then
        note="     (LeakSanitizer at work: judged on a second run with whole stacks)"
        run_vsh "$LSAN_FULL" "$ASAN_FULL" "$@"
        status=$?
    fi
    problem=""
    errors=$(grep -v '^\[vsh\] ' "$work/$id.stderr")
    lines=$(printf '%s' "$errors" | grep -c '')
    if [ "$status" -eq 0 ] && [ "$may_succeed" -eq 1 ] && [ "$lines" -eq 0 ]; then
        echo "ok   $id: succeeded within the limit"
        [ -z "$note" ] || echo "$note"
        return 3
    elif [ "$status" -eq 0 ]; then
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
        echo "FAIL $id: $problem"
        echo "     vsh $(printf '%s' "$args" | sed "s|$files/||g")"
        sed 's/^/     stderr: /' "$work/$id.stderr" | head -n 8
        [ -z "$note" ] || echo "$note"
        return 1
    fi
    echo "ok   $id: $(printf '%s' "$errors" | sed "s|$files/||g")"
    [ -z "$note" ] || echo "$note"
    return 0
}

# One shard: every case whose number (counting case lines only, from 0) is $1 modulo $jobs;
# case number N leaves its report in $work/report.N and run_case's result in $work/result.N.
run_shard() {
    shard=$1 n=-1
    while IFS='|' read -r id subject reason command; do
        id=$(trim "$id")
        case "$id" in ''|'#'*) continue ;; esac
        n=$((n + 1))
        [ $((n % jobs)) -eq "$shard" ] || continue
        run_case "$id" "$(trim "$subject")" "$(trim "$reason")" "$command" > "$work/report.$n" 2>&1
        echo $? > "$work/result.$n"
    done <"$cases"
}

shard=0
while [ "$shard" -lt "$jobs" ]; do
    run_shard "$shard" &
    shard=$((shard + 1))
done
wait

# The reports in corpus order, and the counts; a case with no result (its shard died) fails.
total=0 failed=0 skipped=0 succeeded=0
while IFS='|' read -r id rest; do
    id=$(trim "$id")
    case "$id" in ''|'#'*) continue ;; esac
    cat "$work/report.$total" 2>/dev/null
    result=$(cat "$work/result.$total" 2>/dev/null || echo none)
    total=$((total + 1))
    case "$result" in
    0) ;;
    2) skipped=$((skipped + 1)) ;;
    3) succeeded=$((succeeded + 1)) ;;
    1) failed=$((failed + 1)) ;;
    *) failed=$((failed + 1)); echo "FAIL $id: no result (its shard of the run did not finish)" ;;
    esac
done <"$cases"

if [ "$total" -eq 0 ]; then
    echo "badinput: no cases in $cases"
    exit 1
fi
if [ "$failed" -ne 0 ]; then
    echo "badinput: $failed of $total cases FAILED ($vsh)"
    exit 1
fi
extra=""
[ "$succeeded" -ne 0 ] && extra="$extra, $succeeded of them low-memory cases that succeeded within their limit"
[ "$skipped" -ne 0 ] && extra="$extra, $skipped skipped"
reruns=$(cat "$work"/report.* 2>/dev/null | grep -c 'LeakSanitizer at work')
[ "$reruns" -ne 0 ] && extra="$extra, $reruns judged on a second run with whole stacks"
echo "badinput: all $((total - skipped)) cases run fail cleanly or, where allowed, succeed$extra${jobs:+ ($jobs at a time)} ($vsh)"
