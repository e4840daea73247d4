#!/bin/sh
# check-contract.sh - every public function declared in include/volshade/*.h must be called in tests/test_contract.c.
#
#   sh tools/check-contract.sh [TEST_FILE]      (default tests/test_contract.c)
#
# The list comes from the declarations themselves (a line starting with a
# return type and then vsh_name( ), so a new public function without a
# contract test fails `make check`.  Exempt, with the reason:
#   vsh_kernel_*       the unchecked fast path: shade.h says they do not
#                      re-check (vsh_shade is their checked entry point)
#   vsh_trace_access   defined by the program, not by the library (it and the
#                      other instrumentation entry points now live outside
#                      include/volshade/, in src/host/vsh_instrument/)
set -eu
test_file=${1:-tests/test_contract.c}
[ -f "$test_file" ] || { echo "check-contract: $test_file: no such file" >&2; exit 1; }
names=$(grep -hE '^(static inline )?(const )?(unsigned )?[a-z_][a-z0-9_]* \**vsh_[a-z0-9_]+\(' include/volshade/*.h \
        | sed -E 's/^[^(]*[^a-z0-9_](vsh_[a-z0-9_]+)\(.*/\1/' | sort -u)
count=$(printf '%s\n' "$names" | grep -c . || true)
if [ "$count" -lt 50 ]; then
    echo "check-contract: found only $count public functions in include/volshade/*.h: the pattern is broken" >&2
    exit 1
fi
missing=0 exempt=0 covered=0
for n in $names; do
    case "$n" in
    vsh_kernel_*|vsh_trace_access) exempt=$((exempt + 1)); continue ;;
    esac
    if grep -qE "(^|[^a-z0-9_])$n\(" "$test_file"; then
        covered=$((covered + 1))
    else
        echo "check-contract: $n (include/volshade/) has no contract test in $test_file" >&2
        missing=$((missing + 1))
    fi
done
if [ "$missing" -ne 0 ]; then
    echo "check-contract: FAILED: $missing public functions without a contract test" >&2
    exit 1
fi
echo "check-contract: $covered public functions called in $test_file, $exempt exempt (vsh_kernel_*, vsh_trace_access)"
