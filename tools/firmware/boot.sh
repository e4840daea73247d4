#!/bin/sh
# boot.sh - boots one bare-metal image in an emulator, bounded by a timeout; its console into a log; exits with the image's status.
#
#   boot.sh SECONDS LOG EMULATOR ARGS... ELF
#
# The console goes to LOG with carriage returns removed.  gxemul prints its
# console only to a terminal, so every emulator runs under a pty (script).
# Exit status: the N of the image's last "halt N" line (neither emulator
# passes the guest's status on); 124 when the emulator ran out of time (a
# hang); 125 when it stopped without a halt line.
set -u
seconds=$1
log=$2
shift 2
cmd=""
for arg in "$@"; do
    cmd="$cmd '$arg'"
done
timeout "$seconds" script -qefc "$cmd" /dev/null </dev/null >"$log.raw"
rc=$?
tr -d '\r' <"$log.raw" >"$log"
rm -f "$log.raw"
status=$(awk '$1 == "halt" && NF == 2 { code = $2 } END { print code }' "$log")
if [ -n "$status" ]; then
    exit "$status"
fi
if [ "$rc" -eq 124 ]; then
    echo "vsh: $log: no \"halt\" line within $seconds s (a hang)" >&2
    exit 124
fi
echo "vsh: $log: the emulator stopped (status $rc) without a \"halt\" line" >&2
exit 125
