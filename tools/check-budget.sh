#!/bin/sh
# check-budget.sh - the cache budget picks a layout that fits, and a budget nothing fits fails the build.
#
# For each port: compiles a probe against src/budget.c's choice and prints it;
# then builds budget.c with a budget smaller than the smallest layout and
# expects the compiler to refuse (the #error of budget.c).
set -eu
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cat > "$dir/probe.c" <<'PROBE'
#include <stdio.h>
#include "volshade/budget.h"
int main(void) { printf("%s %u\n", vsh_layout_name(vsh_budget_layout()), (unsigned)vsh_budget_bytes()); return 0; }
PROBE
status=0
for port in posix r3000 mips32; do
    # The choice is preprocessor arithmetic on the port's numbers: evaluate it on the host.
    defs=""
    case $port in
    r3000) defs="-D__MIPSEB__" ;;
    mips32) defs="-D__MIPSEL__" ;;
    esac
    # shellcheck disable=SC2086
    cc -std=c99 -Iinclude -Iport -Iport/$port $defs "$dir/probe.c" src/budget.c src/tables.c src/trig.c -o "$dir/probe_$port"
    echo "budget: port $port chooses $("$dir/probe_$port")"
done
if cc -std=c99 -Iinclude -Iport -Iport/r3000 -D__MIPSEB__ -DVSH_PORT_TABLE_BUDGET=30000u -c src/budget.c -o "$dir/small.o" 2> "$dir/small.log"; then
    echo "budget: a 30,000-byte budget was NOT rejected"
    status=1
else
    echo "budget: a 30,000-byte budget is rejected at compile time, as it must be ($(grep -o 'no table layout fits[^:]*' "$dir/small.log" | head -n 1))"
fi
exit "$status"
