#!/bin/sh
# slab_demo.sh - a raw volume larger than the address space allowed goes through `vsh render --slab`; the whole-volume path fails cleanly.
#
#   sh tests/slab/slab_demo.sh VSH MAKE_BIG_VOLUME WORK_DIR [SHARED_DIR]
#
# Writes an NX x NY x NZ u16 volume (default 512x512x1280, 640 MiB) into WORK_DIR, then, each in a
# subshell under `ulimit -v` (default 600 MiB of virtual memory - the tool and its libraries alone map about 450 MiB - less than the file):
#   - vsh render --slab 16 must succeed; its peak resident memory (VmHWM) is printed;
#   - vsh render of the whole volume must fail with exit status 1 and a "vsh: FILE: out of memory"
#     error line (not a crash, not a signal).
# The big file is deleted afterwards.  With SHARED_DIR/data/cthead present, the CT head is
# rendered both ways without a limit and the two peaks printed (same image, checked with cmp).
# The vsh given must not be an AddressSanitizer build (ASan reserves terabytes of address space).
set -eu
vsh=$1 gen=$2 work=$3 shared=${4:-}
dims=${VSH_SLAB_DEMO_DIMS:-512x512x1280}
limit_kib=${VSH_SLAB_DEMO_LIMIT_KIB:-614400}
nx=${dims%%x*} rest=${dims#*x}; ny=${rest%%x*}; nz=${rest#*x}
if nm -D "$vsh" 2>/dev/null | grep -q __asan_init || nm "$vsh" 2>/dev/null | grep -q __asan_init; then
    echo "slab-demo: $vsh is an AddressSanitizer build; it cannot run under ulimit -v" >&2
    exit 1
fi
mkdir -p "$work"
big=$work/big_${dims}_u16.raw
trap 'rm -f "$big"' EXIT INT TERM
start=$(date +%s)
"$gen" "$nx" "$ny" "$nz" "$big"
bytes=$(stat -c %s "$big")
echo "slab-demo: wrote $big: $dims u16, $((bytes / 1048576)) MiB; address-space limit $((limit_kib / 1024)) MiB (ulimit -v $limit_kib)"
[ "$bytes" -gt $((limit_kib * 1024)) ] || { echo "slab-demo: the volume must be larger than the limit" >&2; exit 1; }

set +e
(ulimit -v "$limit_kib"; exec "$vsh" render "$big" --dims "$dims" --type u16 --slab 16 --size 256 --no-progress \
    -o "$work/big_slab.png") > "$work/slab.out" 2> "$work/slab.err"
slab_status=$?
(ulimit -v "$limit_kib"; exec "$vsh" render "$big" --dims "$dims" --type u16 --size 256 --no-progress \
    -o "$work/big_whole.png") > "$work/whole.out" 2> "$work/whole.err"
whole_status=$?
set -e
if [ "$slab_status" -ne 0 ]; then
    echo "slab-demo: FAILED: --slab under the limit exited $slab_status:" >&2
    cat "$work/slab.err" >&2
    exit 1
fi
grep -E "principal axis|streamed|peak memory" "$work/slab.out" | sed 's/^ */slab-demo: --slab 16: /'
if [ "$whole_status" -ne 1 ] || ! tail -n 1 "$work/whole.err" | grep -q "^vsh: .*out of memory"; then
    echo "slab-demo: FAILED: the whole-volume path under the limit should fail with status 1 and a 'vsh: ... out of memory' error; got status $whole_status:" >&2
    cat "$work/whole.err" >&2
    exit 1
fi
echo "slab-demo: whole volume under the same limit: exit $whole_status, $(tail -n 1 "$work/whole.err")"
[ ! -e "$work/big_whole.png" ] || { echo "slab-demo: FAILED: the failed run left an output" >&2; exit 1; }
rm -f "$big"

head=$shared/data/cthead/cthead_256x256x113_int16be.raw
if [ -n "$shared" ] && [ -f "$head" ]; then
    for mode in whole slab; do
        extra=""
        [ "$mode" = slab ] && extra="--slab 8"
        # shellcheck disable=SC2086
        "$vsh" render "$head" --dims 256x256x113 --type s16 --endian big --aspect 1:1:2 --preset ct --view oblique \
            --no-progress $extra -o "$work/cthead_$mode.png" > "$work/cthead_$mode.out"
        echo "slab-demo: CT head 256x256x113, oblique, $mode: $(grep 'peak memory' "$work/cthead_$mode.out" | sed 's/^ *//')"
    done
    cmp "$work/cthead_whole.png" "$work/cthead_slab.png" \
        && echo "slab-demo: CT head: the --slab 8 PNG is byte-identical to the whole-volume PNG"
fi
echo "slab-demo: passed in $(( $(date +%s) - start )) s"
