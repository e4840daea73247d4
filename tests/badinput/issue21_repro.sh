#!/bin/sh
# issue21_repro.sh - runs each command-line reproduction of issue 21 against the vsh given and prints a table row per case: what it printed (its error line, or "exit 0" and the output's state), the exit status.
#
# Usage: tests/badinput/issue21_repro.sh VSH   (prints Markdown rows for docs/bad-input.md)
# Cases needing root (a 512 KiB tmpfs, a character device) are skipped with a note when not root.
set -u
vsh=$(cd "$(dirname "${1:?usage: issue21_repro.sh VSH}")" && pwd)/$(basename "$1")
files=$(cd "$(dirname "$0")" && pwd)/files
work=$(mktemp -d /tmp/vsh_issue21_XXXXXX)
trap 'umount "$work/full" 2>/dev/null; rm -rf "$work"' EXIT
cd "$work" || exit 2
export VSH_SHARED_DIR=/nonexistent

# row CASE TIMEOUT ARGS...: runs vsh, prints "| CASE | the last non-progress stderr line | status |".
row() {
    name=$1 limit=$2
    shift 2
    timeout "$limit" "$vsh" "$@" >out.txt 2>err.txt </dev/null
    status=$?
    line=$(grep -v '^\[vsh\] ' err.txt | tail -n 1 | sed "s|$files/||g; s|$work/||g" | cut -c1-150)
    [ "$status" -eq 124 ] && line="(timed out after $limit)"
    [ -z "$line" ] && line="(no error line)"
    echo "| $name | \`$line\` | $status |"
}

echo "| case | what vsh prints now | exit |"
echo "|---|---|---|"
# 1 nesting
python3 -c 'print("{\"volume\": " + "[" * 100000 + "]" * 100000 + "}")' >deep.json
row "1 scene JSON 10^5 deep" 60 render deep.json -o o.png --no-progress
row "1 DICOM 10^4 nested sequences" 60 render "$files/dicom_deep_nesting.dcm" -o o.png --no-progress
# 2 NRRD pre-check walk-arounds
mkfifo fifo.raw
printf 'NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\ndata file:  fifo.raw\n' >fifo.nhdr
row "2 data file (two spaces) is a FIFO" 20 render fifo.nhdr -o o.png --no-progress
row "2 data file (two spaces) is /dev/zero" 20 render "$files/nrrd_data_file_two_spaces.nhdr" -o o.png --no-progress
row "2 64 KiB padding hides sizes" 20 render "$files/nrrd_padded_sizes.nrrd" -o o.png --no-progress
python3 -c 'import sys; sys.stdout.write("NRRD0004\n" + "k:=v\n" * 400000 + "type: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n\nxxxxxxxx")' >kv.nrrd
row "2 2 MB of k:=v lines" 30 render kv.nrrd -o o.png --no-progress
# 3 output
if [ "$(id -u)" -eq 0 ] && mkdir full && mount -t tmpfs -o size=512k tmpfs full 2>/dev/null; then
    "$vsh" render sphere --size 64 -o full/out.png --no-progress >/dev/null 2>&1
    cp full/out.png good.png
    "$vsh" gen noise -o noise.raw >/dev/null 2>&1
    row "3 PNG on a full 512 KiB disk" 60 render noise.raw --dims 64x64x64 --type u8 --size 4096 -o full/out.png --no-progress
    cmp -s good.png full/out.png && echo "| (the old out.png is byte-identical; files on the disk: $(ls -A full | tr '\n' ' ')) | | |"
else
    echo "| 3 PNG on a full disk | (skipped: needs root to mount a tmpfs) | |"
fi
if [ "$(id -u)" -eq 0 ] && mknod node c 1 3 2>/dev/null; then
    row "3 gen -o a character device" 20 gen noise -o node
    [ -c node ] && echo "| (node is still a character device) | | |"
else
    echo "| 3 gen -o a character device | (skipped: needs root for mknod) | |"
fi
row "3 -o and --write-vshn the same file" 20 render sphere -o a.png --write-vshn a.png --no-progress
# 4 low memory
for kb in 392000 404000 420000 450000; do
    (ulimit -v "$kb" && exec "$vsh" --help) >out.txt 2>err.txt
    status=$?
    line=$(grep -v '^\[vsh\] ' err.txt | tail -n 1 | cut -c1-150)
    echo "| 4 vsh --help under ulimit -v $kb | \`${line:-(no error line)}\` | $status |"
done
# 5 messages
head -c 100000000 /dev/zero >r5000.raw
row "5 an axis over 4096 (raw 5000x100x200)" 30 render r5000.raw --dims 5000x100x200 --type u8 -o o.png --no-progress
row "5 space direction of 1e308" 20 render "$files/nrrd_huge_space_direction.nrrd" -o o.png --no-progress
row "5 --aspect 1:1:17 on a built-in" 20 render sphere --aspect 1:1:17 -o o.png --no-progress
row "5 --aspect 1e30:1:1 on a built-in" 20 render sphere --aspect 1e30:1:1 -o o.png --no-progress
row "5 --view 1e308,1e308,1e308" 60 render sphere --view 1e308,1e308,1e308 --size 64 -o v.png --no-progress
[ -s v.png ] && echo "| (it renders: v.png written) | | |"
{ printf 'NRRD0004\ntype: uchar\ndimension: 3\nsizes: 00000000000000000008 8 8\nencoding: raw\n\n'; head -c 512 /dev/zero; } >zeros.nrrd
row "5 NRRD sizes 00000000000000000008 8 8" 60 render zeros.nrrd -o z.png --no-progress
[ -s z.png ] && echo "| (it renders: z.png written) | | |"
row "5 DICOM NumberOfFrames 99999999999" 20 render "$files/dicom_frames_huge.dcm" -o o.png --no-progress
row "5 DICOM pixel data truncated to 2 bytes" 20 render "$files/dicom_pixels_truncated.dcm" -o o.png --no-progress
mkdir ro && chmod 555 ro
if [ "$(id -u)" -eq 0 ]; then
    echo "| 5 -o in a read-only folder | (root writes anyway: shown by test_volume_io's checked writes instead) | |"
else
    row "5 -o in a read-only folder" 20 render sphere -o ro/o.png --no-progress
fi
long=$(printf 'n%.0s' $(seq 1 246)).png
row "5 a legal 250-character -o name" 60 render sphere --size 64 -o "$long" --no-progress
[ -s "$long" ] && echo "| (it renders: the 250-character file is written) | | |"
mkdir loop && ln -s b loop/a.png && ln -s a.png loop/b
row "5 a symlink loop in a stack" 20 render loop/a.png -o o.png --no-progress
# 6 latent UB
row "6 scene NRRD byte skip: 1e300" 20 render "$files/scene_nrrd_byte_skip.json" -o o.png --no-progress
echo
echo "left behind in the work folder (expected: only the inputs and the outputs named above): $(ls -A | grep -v -e '^full$' | tr '\n' ' ')"
