#!/bin/sh
# check-readme-example.sh - the C example in README.md must be the code that make check compiles and runs.
# Compares the README's ```c block after "<!-- example: shade_span -->" with the
# lines between README-BEGIN and README-END in tools/examples/shade_span.c.
set -eu
readme=${1:-README.md}
example=${2:-tools/examples/shade_span.c}
a=$(mktemp)
b=$(mktemp)
trap 'rm -f "$a" "$b"' EXIT
awk '/<!-- example: shade_span -->/ { on = 1; next } on && /^```c/ { grab = 1; next } grab && /^```/ { exit } grab { print }' "$readme" > "$a"
awk '/README-BEGIN/ { on = 1; next } /README-END/ { on = 0 } on { print }' "$example" > "$b"
if [ ! -s "$a" ]; then
    echo "check-readme-example: $readme has no example block after <!-- example: shade_span -->"
    exit 1
fi
if ! diff -u "$b" "$a"; then
    echo "check-readme-example: $readme's example differs from $example (diff above: - file, + README)"
    exit 1
fi
echo "check-readme-example: README example matches $example"
