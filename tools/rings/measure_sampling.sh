#!/bin/sh
# measure_sampling.sh - the ring metric and the cost of --gradient-filter and --supersample on a few of measure.sh's scenes (docs/rings.md).
# Usage: tools/rings/measure_sampling.sh [OUT_DIR [SCENE:VIEW...]]   (default build/rings-sampling, and the five cases below;
#        needs build/host/vsh and ../shared/data/cthead)
# Every variant of one scene and view is rendered in turn, so they share the machine's load.
set -eu
out=${1:-build/rings-sampling}
[ $# -gt 0 ] && shift
cases=${*:-phantom_step:front phantom_step:oblique cthead_step:oblique mri_step:front mri_step:oblique}
vsh=${VSH:-$(pwd)/build/host/vsh}
shared=${VSH_SHARED_DIR:-$(pwd)/../shared}
mkdir -p "$out"
[ -f "$out/mri_step.json" ] || python3 tools/rings/make_scenes.py "$out"
cd "$out"
for case in $cases; do
    scene=${case%%:*}
    view=${case#*:}
    for variant in central:1 sobel:1 central:2 sobel:2; do
        filter=${variant%%:*}
        factor=${variant#*:}
        name="$scene.$view.$filter.x$factor"
        VSH_SHARED_DIR=$shared "$vsh" render "$scene.json" -o "$name.png" --view "$view" --size 512 --no-progress \
            --gradient-filter "$filter" --supersample "$factor" >"$name.log" 2>&1 \
            || { echo "$name: render failed:"; cat "$name.log"; exit 1; }
        samples=$(sed -n 's/.* \([0-9]*\) samples, \([0-9.]*\) ms$/\1 samples, render \2 ms/p' "$name.log")
        normalize=$(sed -n 's/.*normalized in \([0-9.]*\) ms.*/normalize \1 ms/p' "$name.log")
        echo "$name: $samples; $normalize"
    done
    "$vsh" rings "$scene.$view".*.png
done
