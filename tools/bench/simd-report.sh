# simd-report.sh - which SIMD instructions trad_float's object uses (objdump), and what GCC's vectorizer says of its loop.
#
# Usage: tools/bench/simd-report.sh OBJECT SOURCE CC [CFLAGS...]
#   OBJECT  the library's trad_float object as built (build/host/obj/host/kernel_trad_float.o)
#   SOURCE  its source (src/host/kernel_trad_float.c), recompiled once with -O3 -march=native
#           -fopt-info-vec to a scratch object to show whether the vectorizer would take the loop
#           when allowed everything; CC and CFLAGS are the library's compiler and include flags.
set -eu

if [ $# -lt 3 ]; then
    echo "usage: $0 OBJECT SOURCE CC [CFLAGS...]" >&2
    exit 2
fi
obj=$1
src=$2
shift 2
cc=$1
shift

func=vsh_shade_trad_float
if ! command -v objdump >/dev/null 2>&1; then
    echo "   objdump not found (binutils): no report"
    exit 0
fi

# The function's instructions, one "mnemonic operands" per line.
body=$(objdump -d --no-show-raw-insn "$obj" | awk -v f="<$func>:" '
    index($0, f) { on = 1; next }
    on && /^$/ { exit }
    on { sub(/^[ \t]*[0-9a-f]+:[ \t]*/, ""); print }')
if [ -z "$body" ]; then
    echo "   $func not found in $obj"
    exit 0
fi

echo "$body" | awk -v obj="$obj" -v func_name="$func" '
    {
        m = $1
        total++
        ops = $0
        if (ops ~ /%zmm/) zmm = 1
        if (ops ~ /%ymm/) ymm = 1
        if (ops ~ /%xmm/) xmm = 1
        base = m
        sub(/^v/, "", base)
        if (base ~ /^(mov|add|sub|mul|div|min|max|sqrt|comi|ucomi|cvt|cvtt|fmadd|fmsub|fnmadd|rcp|rsqrt|round).*(ss|sd|ss2si|ss2usi|sd2si|si2ss|si2sd|2ss|2sd)$/ || base ~ /^(u?comiss|u?comisd)$/) {
            scalar[m]++; nscalar++
        } else if (base ~ /^(and|andn|or|xor)(ps|pd)$/) {
            # Bitwise on a whole register: sign flips (-x) and zeroing of a scalar, not vector work.
            bitwise[m]++; nbitwise++
        } else if (base ~ /^(movaps|movapd|movups|movupd)$/) {
            moves[m]++; nmoves++
        } else if (base ~ /(ps|pd)$/) {
            packed[m]++; npacked++
        } else if (base ~ /^p[a-z]/ && ops ~ /%[xyz]mm/) {
            # pxor of a register with itself is the zeroing idiom, not vector work.
            split($2, r, ",")
            if (base == "pxor" && r[1] == r[2]) { zeroing++; next }
            pint[m]++; npint++
        }
    }
    function list(a,   k, s) { s = ""; for (k in a) s = s (s == "" ? "" : ", ") k " " a[k]; return s == "" ? "none" : s }
    END {
        printf "   %s in %s: %d instructions\n", func_name, obj, total
        printf "     scalar SSE floating point: %s\n", list(scalar)
        printf "     packed floating-point arithmetic (ps/pd): %s\n", list(packed)
        printf "     bitwise ops on a scalar in a vector register (sign flip, zeroing): %s\n", list(bitwise)
        printf "     packed integer on vector registers: %s\n", list(pint)
        printf "     register moves (movaps/movups): %d; pxor reg,reg zeroing idioms: %d\n", nmoves + 0, zeroing + 0
        printf "     vector registers named: %s%s%s\n", xmm ? "xmm " : "", ymm ? "ymm " : "", zmm ? "zmm" : ""
        if (npacked == 0 && npint == 0)
            printf "     verdict: NOT vectorized - one voxel at a time in scalar SSE (the x86-64 float unit)\n"
        else
            printf "     verdict: vectorized - %d packed floating-point and %d packed integer instructions\n", npacked, npint
    }'

# What the vectorizer says when it may use everything this CPU has.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
if "$cc" "$@" -O3 -march=native -fopt-info-vec-all -c "$src" -o "$tmp/probe.o" >"$tmp/log" 2>&1; then
    line=$(grep -m1 -E 'missed: not vectorized|optimized: loop vectorized' "$tmp/log" || true)
    reason=$(grep -m1 -E 'not vectorized: ' "$tmp/log" | sed 's/.*not vectorized: //' || true)
    if grep -q 'optimized: loop vectorized' "$tmp/log"; then
        echo "     GCC at -O3 -march=native: the loop IS vectorized there ($line)"
    else
        echo "     GCC at -O3 -march=native: still not vectorized; its reason: \"$reason\""
        echo "       (that load is the normal inside the 16-byte array-of-structs voxel; the material row is an indexed load)"
    fi
    packed_native=$(objdump -d --no-show-raw-insn "$tmp/probe.o" | awk '{print $2}' |
        grep -c -E '^v?(add|sub|mul|div|min|max|fmadd[0-9]*|vfmadd[0-9]*)(ps|pd)$' || true)
    echo "       (packed floating-point instructions in that -O3 -march=native object: $packed_native)"
else
    echo "     (could not recompile $src with -O3 -march=native: $(head -n 1 "$tmp/log"))"
fi
