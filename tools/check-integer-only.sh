#!/bin/sh
# check-integer-only.sh - proves a firmware library is integer-only and needs no libc.
#
#   check-integer-only.sh LIB.a CROSS_PREFIX   check one library (exit 1 on a violation)
#   check-integer-only.sh --prove-it-fails     show that the check catches a float:
#                                              builds two probes that use one, expects both rejected
#
# A library passes when
#  1. every symbol it leaves undefined is on the allowlist below (no soft-float
#     helper such as __mulsf3 or __fixsfsi, no libm, no other libc), and
#  2. its disassembly holds no coprocessor-1 (FPU) instruction.
set -eu

# Symbols firmware may have to supply.  GCC may emit calls to these four for
# aggregate copies and clears even with -ffreestanding (the C standard asks a
# freestanding environment to provide them); today the library calls none.
ALLOW="memcpy memmove memset memcmp"

check() {
    lib=$1
    cross=$2
    bad=0
    defined=$("${cross}nm" -g --defined-only "$lib" 2>/dev/null | awk 'NF == 3 { print $3 }' | sort -u)
    undefined=$("${cross}nm" -u "$lib" | awk 'NF == 2 { print $2 }' | sort -u)
    external=""
    for sym in $undefined; do
        if ! printf '%s\n' "$defined" | grep -qx "$sym"; then
            external="$external $sym"
        fi
    done
    echo "integer-only: $lib"
    echo "  external symbols:${external:- none}"
    for sym in $external; do
        case " $ALLOW " in
        *" $sym "*) ;;
        *)
            case "$sym" in
            __*sf* | __*df* | __*tf* | __*sf | __*df) why="soft-float helper" ;;
            sqrt* | sin* | cos* | tan* | atan* | acos* | asin* | exp* | log* | pow* | floor* | ceil* | fabs* | round* | lround* | hypot*) why="libm function" ;;
            *) why="not on the allowlist ($ALLOW)" ;;
            esac
            echo "  FAIL: $sym: $why"
            bad=1
            ;;
        esac
    done
    fpu=$("${cross}objdump" -d "$lib" | awk -F'\t' 'NF >= 3 { print $3 }' \
        | grep -E '^([ls][wd]c1|[mc][tf]c1|bc1[tf]l?|[a-z]+(\.[a-z]+)*\.(s|d|w|l|ps))([ \t]|$)' | sort | uniq -c || true)
    if [ -n "$fpu" ]; then
        echo "  FAIL: coprocessor-1 (FPU) instructions:"
        printf '%s\n' "$fpu" | sed 's/^/    /'
        bad=1
    else
        echo "  coprocessor-1 instructions: none"
    fi
    [ "$bad" -eq 0 ] && echo "  ok" || echo "  REJECTED"
    return "$bad"
}

prove_it_fails() {
    dir=$(mktemp -d)
    trap 'rm -rf "$dir"' EXIT
    cat > "$dir/probe.c" <<'PROBE'
/* a float sneaked into the firmware path */
int vsh_probe_scale(int v) { float f = (float)v * 0.5f; return (int)f; }
PROBE
    cc=mips-linux-gnu-gcc
    $cc -EB -march=r3000 -mfp32 -msoft-float -ffreestanding -mno-abicalls -fno-pic -O2 -c "$dir/probe.c" -o "$dir/soft.o"
    mips-linux-gnu-ar rcs "$dir/soft.a" "$dir/soft.o"
    $cc -EB -march=r3000 -mfp32 -mhard-float -ffreestanding -mno-abicalls -fno-pic -O2 -c "$dir/probe.c" -o "$dir/hard.o"
    mips-linux-gnu-ar rcs "$dir/hard.a" "$dir/hard.o"
    status=0
    for probe in soft hard; do
        if check "$dir/$probe.a" mips-linux-gnu- > "$dir/$probe.log" 2>&1; then
            echo "integer-only self-check: the $probe-float probe was NOT rejected:"
            cat "$dir/$probe.log"
            status=1
        else
            echo "integer-only self-check: $probe-float probe rejected as it must be ($(grep FAIL "$dir/$probe.log" | head -n 1 | sed 's/^ *//'))"
        fi
    done
    return "$status"
}

case "${1:-}" in
--prove-it-fails) prove_it_fails ;;
--help | -h | "") sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//' ;;
*) check "$1" "${2:-}" ;;
esac
