#!/bin/sh
# size-report.sh - footprint of a firmware build: sections per object, and table bytes.
#
#   size-report.sh TARGET LIB.a CROSS_PREFIX GENTABLES
#
# GENTABLES is the host's build/host/gentables; its --sizes gives the RAM
# bytes straight from the library's size functions.
# Prints text / data / rodata / bss of every object in the library (from
# `size -A`), then the bytes each table layout needs: ROM when the const
# arrays of rom.h are linked, RAM when vsh_tables_build fills a buffer.
set -eu
target=$1
lib=$2
cross=$3
sizes=$("$4" --sizes)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
(cd "$dir" && "${cross}ar" x "$(cd "$OLDPWD" && pwd)/$lib")

echo "footprint: $target ($lib)"
printf '  %-22s %8s %8s %8s %8s\n' object text data rodata bss
for obj in "$dir"/*.o; do
    "${cross}size" -A "$obj" | awk -v name="$(basename "$obj")" '
        $1 ~ /^\.text/                 { text += $2 }
        $1 ~ /^\.(s)?data/             { data += $2 }
        $1 ~ /^\.rodata/               { rodata += $2 }
        $1 ~ /^\.(s)?bss/ || $1 == "COMMON" { bss += $2 }
        END { printf "  %-22s %8d %8d %8d %8d\n", name, text, data, rodata, bss }'
done | sort | awk '{ print; t += $2; d += $3; r += $4; b += $5 }
    END { printf "  %-22s %8d %8d %8d %8d\n", "total", t, d, r, b }'

echo "  table layouts (bytes; ROM = const array in vsh_rom_tables.o, RAM = vsh_tables_build buffer):"
printf '  %-10s %10s %10s\n' layout ROM RAM
for layout in $(printf '%s\n' "$sizes" | awk '$1 != "lut" && $1 != "material_row" { print $1 }'); do
    rom=$("${cross}nm" -S --size-sort "$dir/vsh_rom_tables.o" | awk -v s="vsh_rom_$layout" '$4 == s { print $2 }')
    rom=$(printf '%d' "0x${rom:-0}")
    ram=$(printf '%s\n' "$sizes" | awk -v l="$layout" '$1 == l { print $2 }')
    printf '  %-10s %10d %10d\n' "$layout" "$rom" "$ram"
done
printf '  %-10s %10s %10d   (per light, RAM only)\n' lut - "$(printf '%s\n' "$sizes" | awk '$1 == "lut" { print $2 }')"
echo "  material table: $(printf '%s\n' "$sizes" | awk '$1 == "material_row" { print $2 }') bytes per material row (RAM)"
