#!/bin/sh
# run.sh - vsh view in a real X window (Xvfb): a scripted light drag, view turns, method switches, the difference view, a resize and a coalesced burst; every screenshot must be byte-identical to vsh render's image of the same flags.
#
# Usage: tests/view/run.sh VSH PANEL_CHECK OUT_FOLDER
# The screenshots, the script, the references and the logs are kept in OUT_FOLDER.
set -u
vsh=${1:?usage: run.sh VSH PANEL_CHECK OUT}
panel_check=${2:?usage: run.sh VSH PANEL_CHECK OUT}
out=${3:?usage: run.sh VSH PANEL_CHECK OUT}
here=$(cd "$(dirname "$0")" && pwd)
command -v xvfb-run >/dev/null || { echo "view-check: xvfb-run is missing (Debian xvfb; tools/install-deps.sh)"; exit 1; }
# A sanitizer vsh: AddressSanitizer and UBSan stay on, leak checking is off for the viewer. At
# exit SDL_Quit unloads the X11 libraries it opened, so what they keep until exit shows up as
# leaks from "<unknown module>", which no suppression can name (and full unwinding to reach
# libSDL2's frames made the run time out on this machine).  Leaks of vsh's own code are checked
# by the sanitizer runs of the unit tests (test_view_state) and of the bad-input corpus.
export ASAN_OPTIONS="detect_leaks=0:${ASAN_OPTIONS:-}"
rm -rf "$out"
mkdir -p "$out"
failed=0
fail() { echo "FAIL $*"; failed=1; }

# The sphere (preset value: one white light, so lut renders it too), every interaction the issue names.
volume=sphere
cat > "$out/script.txt" <<SCRIPT
shot $out/00_start.png
drag left 128 128 170 90 8          # the light
shot $out/01_light.png
drag right 128 128 80 128 6         # the view, right button
shot $out/02_view.png
drag shift 128 128 128 160 4        # the view, shift and left button
shot $out/03_shift.png
key m                               # table -> lut
shot $out/04_lut.png
key m                               # lut -> trad
shot $out/05_trad.png
key m                               # trad -> table
key d                               # the difference against trad
shot $out/06_difference.png
key d
resize 320 200
shot $out/07_resized.png
drag left 60 60 120 60 12 burst     # twelve motions queued at once: one frame
shot $out/08_burst.png
key r
shot $out/09_reset.png
key q
SCRIPT

timeout 300 xvfb-run -a -s "-screen 0 1024x768x24" \
    "$vsh" view "$volume" --size 256 --script "$out/script.txt" >"$out/view.log" 2>"$out/view.err"
status=$?
[ "$status" -eq 0 ] || fail "vsh view exited with status $status: $(head -c 600 "$out/view.err")"
grep -q -E 'Sanitizer|runtime error:' "$out/view.err" && fail "sanitizer report: $(head -c 600 "$out/view.err")"

shots=0
grep '^vsh view: wrote ' "$out/view.log" > "$out/shots.txt"
while IFS= read -r line; do
    shot=$(printf '%s' "$line" | sed 's/^vsh view: wrote \([^:]*\): .*/\1/')
    flags=$(printf '%s' "$line" | sed 's/^vsh view: wrote [^:]*: //')
    name=$(basename "$shot" .png)
    shots=$((shots + 1))
    # shellcheck disable=SC2086
    if ! "$vsh" render "$volume" $flags -o "$out/$name.ref.png" --no-progress >"$out/$name.ref.log" 2>&1; then
        fail "$name: vsh render $flags: $(tail -n 1 "$out/$name.ref.log")"
        continue
    fi
    case "$flags" in
    *--compare*)
        # the heat map is the third panel of A | B | heat map (gap 8, caption strip 28)
        size=$(printf '%s' "$flags" | sed 's/.*--size \([0-9]*\)x\([0-9]*\).*/\1/')
        if "$panel_check" "$shot" "$out/$name.ref.png" $((2 * size + 24)) 36 >"$out/$name.check" 2>&1; then
            echo "ok   $name: the heat map panel of vsh render $flags"
        else
            fail "$name: $(cat "$out/$name.check")"
        fi ;;
    *)
        if cmp -s "$shot" "$out/$name.ref.png"; then
            echo "ok   $name: byte-identical to vsh render $flags"
        else
            fail "$name: differs from vsh render $flags"
        fi ;;
    esac
done < "$out/shots.txt"
[ "$shots" -eq 10 ] || fail "$shots screenshots written, not 10"

# Each interaction changed the picture (a drag that did nothing would pass the checks above).
differs() { cmp -s "$out/$1.png" "$out/$2.png" && fail "$2 is the same picture as $1: $3"; }
differs 00_start 01_light "the light drag changed nothing"
differs 01_light 02_view "the right drag changed nothing"
differs 02_view 03_shift "the shift drag changed nothing"
# (lut and the quarter tables may give the same bits; the method each shot names is checked)
for pair in "04_lut:--method lut" "05_trad:--method trad" "06_difference:--compare trad,quarter"; do
    grep -q "${pair%%:*}.png: ${pair#*:} " "$out/shots.txt" || fail "${pair%%:*} was not rendered with ${pair#*:}"
done
differs 04_lut 05_trad "m changed nothing"
differs 07_resized 08_burst "the burst drag changed nothing"
# r: back to the first light, view and method (at the window's new size)
first=$(sed -n 1p "$out/shots.txt" | sed 's/^vsh view: wrote [^:]*: //; s/ --size [0-9x]*$//')
reset=$(grep '09_reset' "$out/shots.txt" | sed 's/^vsh view: wrote [^:]*: //; s/ --size [0-9x]*$//')
[ -n "$first" ] && [ "$first" = "$reset" ] || fail "r did not return to the first light, view and method"
grep -q 'drag left, 12 motion events, 1 frames' "$out/view.log" \
    || fail "the burst of 12 motion events was not coalesced into one frame"
grep -q 'drag left, 8 motion events, 8 frames' "$out/view.log" || fail "the light drag did not draw one frame per motion"

# Without a display: one line, a non-zero exit.
env -u DISPLAY -u WAYLAND_DISPLAY timeout 30 "$vsh" view "$volume" >"$out/nodisplay.log" 2>"$out/nodisplay.err"
status=$?
if [ "$status" -eq 0 ] || [ "$status" -ge 124 ]; then
    fail "without a display: exit status $status"
elif [ "$(grep -c '' "$out/nodisplay.err")" -ne 1 ] || ! grep -q '^vsh: view: no display (' "$out/nodisplay.err"; then
    fail "without a display: $(cat "$out/nodisplay.err")"
else
    echo "ok   no display: $(cat "$out/nodisplay.err")"
fi

if [ "$failed" -ne 0 ]; then
    echo "view-check: FAILED (logs in $out)"
    exit 1
fi
echo "view-check: $shots screenshots byte-identical to vsh render, and the no-display line"
