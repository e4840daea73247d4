#!/bin/sh
# check-layers.sh - the host tool's includes point only down its layers (tools/vsh/LAYERS).
#
#   sh tools/check-layers.sh [ROOT]     ROOT: the folder holding LAYERS (default tools/vsh)
#
# Every folder of ROOT is a layer named in LAYERS, and every layer a folder.  A file in layer L
# may include "M/name.hpp" only when M is L or a layer listed before L, and the header must exist;
# a bare "name.hpp" (no layer) and a "../" path back into ROOT are refused.  Library headers
# (volshade.h, volshade/..., vsh_port.h), the instrumented builds' headers (vsh_instrument/...,
# src/host/vsh_instrument/) and "../" paths leaving ROOT are allowed.  Prints each
# violation as FILE:LINE: what is wrong, and exits 1 if there is any.
set -eu
root=${1:-tools/vsh}
layers_file="$root/LAYERS"
[ -f "$layers_file" ] || { echo "check-layers: $layers_file: missing" >&2; exit 1; }
layers=$(awk '!/^#/ && NF { print $1 }' "$layers_file")
status=0
for d in "$root"/*/; do
    [ -d "$d" ] || continue
    name=$(basename "$d")
    echo "$layers" | grep -qx "$name" || { echo "$root/$name: a folder that LAYERS does not name"; status=1; }
done
for l in $layers; do
    [ -d "$root/$l" ] || { echo "$layers_file: layer '$l' has no folder"; status=1; }
done
for f in "$root"/*; do
    [ -f "$f" ] || continue
    case $(basename "$f") in LAYERS|README.md) ;; *) echo "$f: a file outside every layer"; status=1 ;; esac
done
files=$(find "$root" -mindepth 2 -maxdepth 2 -type f \( -name '*.cpp' -o -name '*.hpp' \) | sort)
[ -n "$files" ] || { echo "check-layers: no sources under $root" >&2; exit 1; }
# One awk over every file: rank the layers, then judge each quoted include.
if ! printf '%s\n' $files | awk -v root="$root" -v layers="$layers" '
    # The path with "." and "name/.." parts taken out (a leading "../" stays).
    function normal(path,    parts, n, i, out, k) {
        n = split(path, parts, "/"); k = 0
        for (i = 1; i <= n; i++) {
            if (parts[i] == "." || parts[i] == "") continue
            if (parts[i] == ".." && k > 0 && out[k] != "..") { k--; continue }
            out[++k] = parts[i]
        }
        path = ""
        for (i = 1; i <= k; i++) path = path (i > 1 ? "/" : "") out[i]
        return path
    }
    BEGIN { n = split(layers, L, "\n"); for (i = 1; i <= n; i++) rank[L[i]] = i; bad = 0 }
    {
        file = $0; rel = substr(file, length(root) + 2); own = rel; sub(/\/.*/, "", own)
        line = 0
        while ((getline text < file) > 0) {
            line++
            if (text ~ /^[ \t]*#[ \t]*include[ \t]*</) {
                # <...> is for system and library headers; a tool header this way would dodge the rule
                inc = text; sub(/^[^<]*</, "", inc); sub(/>.*$/, "", inc)
                layer = inc; sub(/\/.*/, "", layer)
                if (inc ~ /\// && (layer in rank)) { print file ":" line ": <" inc "> is a tool header: write \"" inc "\""; bad = 1 }
                continue
            }
            if (text !~ /^[ \t]*#[ \t]*include[ \t]*"/) continue
            inc = text; sub(/^[^"]*"/, "", inc); sub(/".*$/, "", inc)
            incs++
            if (inc ~ /^volshade(\.h|\/)/ || inc ~ /^vsh_instrument\// || inc == "vsh_port.h") continue
            if (inc ~ /^\.\.\//) {
                dir = file; sub(/\/[^\/]*$/, "", dir)
                path = normal(dir "/" inc)
                if (index(path "/", normal(root) "/") == 1) { print file ":" line ": \"" inc "\" goes back into " root " by a relative path; name the layer"; bad = 1 }
                continue
            }
            layer = inc; if (sub(/\/.*/, "", layer) == 0 || !(layer in rank)) {
                print file ":" line ": \"" inc "\" names no layer (write \"LAYER/" inc "\")"; bad = 1; continue
            }
            if (rank[layer] > rank[own]) { print file ":" line ": " own " includes " inc ", from the higher layer " layer; bad = 1 }
            if ((getline probe < (root "/" inc)) < 0) { print file ":" line ": " inc " does not exist"; bad = 1 }
            else close(root "/" inc)
        }
        close(file); nfiles++
    }
    END {
        if (!bad) printf "check-layers: %d files, %d includes, every one within its layer or below (%s)\n", nfiles, incs, root
        exit bad
    }'; then
    status=1
fi
exit $status
