#!/bin/sh
# sweep.sh - runs vsh render, vsh gen and vsh render --write-vshn with the Nth call of each I/O kind failing, and checks nothing is lost.
#
# Usage: tests/fault/sweep.sh VSH_FAULT_BINARY WORK_FOLDER
# For each scenario a fault-free run counts the calls of each kind (VSH_FAULT_COUNTS); then every
# N from 1 to that count (allocations: the first 12, then every count/12-th) is made to fail
# (VSH_FAULT=kind:N).  A run survives the fault when either
#   - it exits non-zero (not by a signal) with exactly one error line "vsh: ...", every output is
#     the previous file byte for byte or (a later output failing after an earlier one was
#     committed) the complete new file, and no temporary is left; or
#   - it exits 0 and every output is the complete new file (a fault the tool could absorb).
# Anything else is a loss.  Prints the count of faults injected and survived; exits 1 on a loss.
set -u
vsh=${1:?usage: sweep.sh VSH_FAULT_BINARY WORK_FOLDER}
work=${2:?usage: sweep.sh VSH_FAULT_BINARY WORK_FOLDER}
[ -x "$vsh" ] || { echo "sweep.sh: $vsh: not an executable"; exit 2; }
rm -rf "$work"
mkdir -p "$work/input"
export VSH_SHARED_DIR=/nonexistent
"$vsh" gen noise -o "$work/input/noise.raw" > /dev/null || { echo "sweep.sh: cannot make the input volume"; exit 2; }

injected=0 survived=0 lost=0

# scenario NAME OUTPUTS -- ARGS: ARGS may use @D for the scenario's output folder.
scenario() {
    name=$1 outputs=$2
    shift 3
    dir="$work/$name"
    fresh="$work/$name.fresh"
    rm -rf "$dir" "$fresh"
    mkdir -p "$dir" "$fresh"
    args=$(printf '%s ' "$@" | sed "s|@D|$fresh|g")
    # shellcheck disable=SC2086
    VSH_FAULT_COUNTS="$work/$name.counts" "$vsh" $args > /dev/null 2>&1 \
        || { echo "sweep.sh: $name: the fault-free run failed"; lost=$((lost + 1)); return; }
    args=$(printf '%s ' "$@" | sed "s|@D|$dir|g")
    while read -r kind count; do
        if [ "$kind" = alloc ] && [ "$count" -gt 12 ]; then
            step=$((count / 12))
            ns="$(seq 1 12) $(seq $((12 + step)) "$step" "$count")"
        else
            ns=$(seq 1 "$count")
        fi
        for n in $ns; do
            injected=$((injected + 1))
            for o in $outputs; do printf 'previous %s\n' "$o" > "$dir/$o"; done
            # shellcheck disable=SC2086
            VSH_FAULT="$kind:$n" "$vsh" $args > "$work/out.txt" 2> "$work/err.txt"
            status=$?
            problem=""
            errors=$(grep -v '^\[vsh\] ' "$work/err.txt")
            lines=$(printf '%s' "$errors" | grep -c '')
            if [ "$status" -ge 128 ]; then
                problem="killed by signal $((status - 128))"
            elif [ "$status" -ne 0 ] && { [ "$lines" -ne 1 ] || ! printf '%s' "$errors" | grep -q '^vsh: '; }; then
                problem="$lines error lines, not one 'vsh: ...' line"
            fi
            for o in $outputs; do
                [ -n "$problem" ] && break
                if cmp -s "$dir/$o" "$fresh/$o"; then
                    :
                elif [ "$status" -ne 0 ] && [ "$(cat "$dir/$o")" = "previous $o" ]; then
                    :
                elif [ "$status" -eq 0 ]; then
                    problem="exit 0 but $o is not the complete new file"
                else
                    problem="$o is neither the previous nor the new file"
                fi
            done
            left=$(ls -A "$dir" | grep -v -x -F "$(printf '%s\n' $outputs)")
            [ -z "$problem" ] && [ -n "$left" ] && problem="left behind: $left"
            if [ -n "$problem" ]; then
                lost=$((lost + 1))
                echo "LOST $name $kind:$n: $problem"
                sed 's/^/     stderr: /' "$work/err.txt" | head -n 4
            else
                survived=$((survived + 1))
            fi
        done
    done < "$work/$name.counts"
    echo "fault sweep: $name: $(tr '\n' ' ' < "$work/$name.counts")calls counted"
}

scenario render "out.png" -- render "$work/input/noise.raw" --dims 64x64x64 --type u8 --size 96 -o @D/out.png --no-progress
scenario gen "vol.raw" -- gen noise -o @D/vol.raw
scenario gen_vshn "vol.vshn" -- gen sphere -o @D/vol.vshn
scenario write_vshn "out.png norm.vshn" -- render "$work/input/noise.raw" --dims 64x64x64 --type u8 --size 96 -o @D/out.png --write-vshn @D/norm.vshn --no-progress

echo "fault sweep: $survived of $injected injected faults survived, $lost lost"
[ "$lost" -eq 0 ] && [ "$injected" -gt 0 ]
