#!/bin/sh
# measure.sh - renders the scenes of make_scenes.py and prints each one's ring metric (vsh rings); docs/rings.md's table.
# Usage: tools/rings/measure.sh [OUT_DIR]   (default build/rings; needs build/host/vsh and ../shared/data/cthead)
set -eu
out=${1:-build/rings}
vsh=${VSH:-$(pwd)/build/host/vsh}
shared=${VSH_SHARED_DIR:-$(pwd)/../shared}
mkdir -p "$out"
[ -f "$out/phantom.raw" ] || "$vsh" gen phantom -o "$out/phantom.raw" >/dev/null
python3 tools/rings/make_scenes.py "$out" "$out/phantom.raw" "$shared/data/cthead/cthead_256x256x113_int16be.raw"
cd "$out"
for scene in *.json; do
    name=${scene%.json}
    for view in front oblique; do
        VSH_SHARED_DIR=$shared "$vsh" render "$scene" -o "$name.$view.png" --view "$view" --size 512 --no-progress >"$name.$view.log" 2>&1 \
            || { echo "$name $view: render failed:"; cat "$name.$view.log"; exit 1; }
    done
done
for volume in phantom cthead mri; do
    for view in front oblique; do
        "$vsh" rings --reference "${volume}_up2_step.$view.png" "${volume}"_*."$view".png
    done
done
