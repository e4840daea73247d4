#!/bin/sh
# test_check_layers.sh - tools/check-layers.sh on small made-up trees: a good one passes, and each
# kind of violation fails with its line.  Then the real tree.
set -eu
check=${1:-tools/check-layers.sh}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0

make_tree() {  # a two-layer tree: low/a.hpp, high/b.cpp including low/a.hpp
    rm -rf "$tmp/t"; mkdir -p "$tmp/t/low" "$tmp/t/high"
    printf 'low   the bottom\nhigh  above it\n' > "$tmp/t/LAYERS"
    printf '#pragma once\n#include "volshade.h"\n' > "$tmp/t/low/a.hpp"
    printf '#include "high/b.hpp"\n#include "low/a.hpp"\n#include "../../elsewhere.h"\n' > "$tmp/t/high/b.cpp"
    printf '#pragma once\n' > "$tmp/t/high/b.hpp"
}
expect() {  # expect pass|fail NAME WANTED_TEXT
    want=$1 name=$2 text=$3
    if timeout 20 sh "$check" "$tmp/t" > "$tmp/out" 2>&1; then got=pass; else got=fail; fi
    if [ "$got" != "$want" ] || ! grep -q -- "$text" "$tmp/out"; then
        echo "FAIL $name: expected $want with '$text', got $got:"; sed 's/^/    /' "$tmp/out"; fails=$((fails + 1))
    else
        echo "ok   $name"
    fi
}

make_tree
expect pass good-tree "every one within its layer or below"
make_tree; printf '#include "high/b.hpp"\n' >> "$tmp/t/low/a.hpp"
expect fail upward-include "low includes high/b.hpp, from the higher layer high"
make_tree; printf '#include "a.hpp"\n' >> "$tmp/t/high/b.cpp"
expect fail bare-include 'names no layer'
make_tree; printf '#include "../low/a.hpp"\n' >> "$tmp/t/high/b.cpp"
expect fail relative-back-in 'by a relative path'
make_tree; printf '#include <high/b.hpp>\n' >> "$tmp/t/low/a.hpp"
expect fail angle-include 'is a tool header'
make_tree; printf '#include "../../../../x.h"\n#include "../.hidden/../low/a.hpp"\n' >> "$tmp/t/high/b.cpp"
expect fail dotted-paths 'by a relative path'
make_tree; printf '#include "low/missing.hpp"\n' >> "$tmp/t/high/b.cpp"
expect fail missing-header 'low/missing.hpp does not exist'
make_tree; mkdir "$tmp/t/stray"; printf '#pragma once\n' > "$tmp/t/stray/c.hpp"
expect fail unnamed-folder 'a folder that LAYERS does not name'
make_tree; printf 'int x;\n' > "$tmp/t/loose.cpp"
expect fail loose-file 'a file outside every layer'

if sh "$check"; then echo "ok   the real tree"; else echo "FAIL the real tree"; fails=$((fails + 1)); fi
[ $fails -eq 0 ] || { echo "check-layers tests: $fails failed"; exit 1; }
echo "check-layers tests: all passed"
