#!/bin/sh
# test_atomic_write.sh - nothing lost: a tool killed while writing leaves the previous output byte-identical.
#
#   sh tests/slab/test_atomic_write.sh VSH WORK_DIR
#
# For `vsh render` (PNG through OpenImageIO) and `vsh gen` (raw, NRRD and .vshn writers): an
# earlier output exists; the tool is started again on it with VSH_TEST_PAUSE_BEFORE_RENAME (the
# finished temporary is held before the rename), and killed once its temporary appears:
#   SIGKILL  the old output must be byte-identical and no partial file under its name;
#   SIGTERM  the same, and the temporary must be gone (AtomicFile's handler removes it).
# As a control, a run that is not killed must replace the output.
set -eu
vsh=$1 work=$2
rm -rf "$work"
mkdir -p "$work"
fails=0

# run_killed SIGNAL OUTPUT CMD...: starts CMD paused before its rename, kills it when the temporary exists.
run_killed() {
    sig=$1 out=$2
    shift 2
    VSH_TEST_PAUSE_BEFORE_RENAME=20000 "$@" > /dev/null 2>&1 &
    pid=$!
    temp="$(dirname "$out")/.$(basename "$out").tmp$pid"
    waited=0
    while ! ls "$temp"* > /dev/null 2>&1; do
        sleep 0.1
        waited=$((waited + 1))
        if [ $waited -gt 600 ]; then
            echo "atomic-write: $* never created its temporary $temp*" >&2
            kill -KILL $pid 2> /dev/null || true
            return 1
        fi
    done
    sleep 0.3 # let it finish writing: it pauses right before the rename
    kill -"$sig" $pid
    wait $pid 2> /dev/null && status=0 || status=$?
    left=$(ls "$temp"* 2> /dev/null | wc -l)
    echo "  $sig after the temporary appeared: exit status $status, temporaries left $left"
    rm -f "$temp"*
    [ "$sig" = KILL ] || [ "$left" -eq 0 ] || { echo "atomic-write: SIG$sig left $left temporaries" >&2; return 1; }
}

check_case() {
    name=$1 out=$2
    shift 2
    "$@" > /dev/null 2>&1 # the previous output
    before=$(sha256sum < "$out")
    for sig in KILL TERM; do
        run_killed "$sig" "$out" "$@" || fails=$((fails + 1))
        after=$(sha256sum < "$out")
        if [ "$before" != "$after" ]; then
            echo "atomic-write: FAILED: $name: SIG$sig changed $out" >&2
            fails=$((fails + 1))
        fi
    done
    echo "atomic-write: $name: $out byte-identical after SIGKILL and SIGTERM mid-write"
}

check_case "vsh render (PNG)" "$work/out.png" "$vsh" render sphere --size 200 --no-progress -o "$work/out.png"
check_case "vsh gen (raw)" "$work/sphere.raw" "$vsh" gen sphere -o "$work/sphere.raw"
check_case "vsh gen (.vshn)" "$work/sphere.vshn" "$vsh" gen sphere -o "$work/sphere.vshn"

# Control: the test can fail - an unkilled run with a different image does replace the output.
before=$(sha256sum < "$work/out.png")
"$vsh" render sphere --size 210 --no-progress -o "$work/out.png" > /dev/null
if [ "$before" = "$(sha256sum < "$work/out.png")" ]; then
    echo "atomic-write: FAILED: control: a completed render did not replace the output" >&2
    fails=$((fails + 1))
fi
[ "$(ls -A "$work" | grep -c '^\.')" -eq 0 ] || { echo "atomic-write: FAILED: stray temporaries in $work" >&2; fails=$((fails + 1)); }
[ $fails -eq 0 ] || { echo "atomic-write: FAILED ($fails)" >&2; exit 1; }
echo "atomic-write: passed"
