#!/bin/sh
# memory_map.sh - the ROM/RAM map of a bare-metal image: each section's region, address and bytes, then what fills them.
#
#   memory_map.sh IMAGE.elf CROSS_PREFIX
#
# ROM: .text (the start code, the library, the runtime), .rodata (the ROM
# tables of volshade/rom.h, vsh_rom_*, and other constants), and the load
# image of .data.  RAM: .data, .bss (the demo's work buffers), the stack.
# The objects named under each are the largest symbols of the section.
set -eu
# mawk has no strtonum: hex digits to a number.
HEX='function hex(s,  i, v) { v = 0; s = tolower(s); for (i = 1; i <= length(s); ++i) v = v * 16 + index("0123456789abcdef", substr(s, i, 1)) - 1; return v }'
elf=$1
cross=$2
echo "memory map: $elf"
"${cross}objdump" -h "$elf" | awk "$HEX"'
    $2 ~ /^\./ {
        name = $2; size = hex($3); vma = $4; lma = $5
        region = (name == ".text" || name == ".rodata") ? "ROM" : "RAM"
        printf "  %-4s %-8s 0x%s %10d bytes", region, name, vma, size
        if (name == ".data") printf "   (its image in ROM at 0x%s)", lma
        printf "\n"
        if (region == "ROM") rom += size; else ram += size
        if (name == ".data") rom += size
    }
    END { printf "  total ROM %d bytes, RAM %d bytes\n", rom, ram }'
# Largest symbols per section (nm -S: address size type name).
"${cross}nm" -S --size-sort "$elf" | awk "$HEX"'
    NF == 4 {
        size = hex($2); t = tolower($3)
        kind = (t == "t") ? ".text" : (t == "r") ? ".rodata" : (t == "d") ? ".data" : (t == "b") ? ".bss" : ""
        if (kind == "") next
        if (kind == ".text") { text_total += size; next }
        n[kind]++; name[kind, n[kind]] = $4; sz[kind, n[kind]] = size
    }
    END {
        printf "  code (.text symbols): %d bytes\n", text_total
        split(".rodata .data .bss", kinds, " ")
        for (k = 1; k <= 3; ++k) {
            kind = kinds[k]
            for (i = n[kind]; i >= 1 && i > n[kind] - 6; --i)
                printf "  %-8s %-32s %10d bytes\n", kind, name[kind, i], sz[kind, i]
        }
    }'
