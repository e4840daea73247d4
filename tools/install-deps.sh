#!/bin/sh
# install-deps.sh - install the Debian packages volshade builds and tests with.
#
# As root: installs whatever is missing, naming each package first.
# Not as root: prints the exact apt-get command to run, and exits 1.
# Nothing to do: says so and exits 0.  Usage: tools/install-deps.sh [--quiet]
set -eu

# package            why
PACKAGES="
make                 build
gcc                  host C compiler (the library, the tests)
g++                  host C++17 compiler (the vsh tool)
pkg-config           finds OpenImageIO's flags
python3              the stack bound, the bad-input files, make results and its self-test
libopenimageio-dev   images in and out (PNG, TIFF, DICOM)
libglm-dev           the float reference of the host tool
libteem-dev          NRRD volumes in and out (vsh render, vsh gen)
libdcmtk-dev         DICOM series in, ordered by slice position
dcmtk                dump2dcm: tests/badinput/make_files.py writes the DICOM cases with it
libnifti2-dev        NIfTI-1/2 volumes in (.nii, .nii.gz; vsh render, vsh info)
libcli11-dev         the vsh command-line parser
nlohmann-json3-dev   JSON out of vsh (--json) and scene files in
fonts-dejavu-core    the text in vsh's plots
libbenchmark-dev     make bench (Google Benchmark)
libvolpack1-dev      make bench: VolPack, the peer it is measured against
libcmocka-dev        C unit tests
libsdl2-dev          the window of vsh view
xvfb                 make view-check: vsh view in a real window on a virtual X display (xvfb-run)
gcc-mips-linux-gnu   MIPS I big-endian cross compiler (R3000)
gcc-mipsel-linux-gnu MIPS I little-endian cross compiler (R3000, MIPS32)
qemu-user            runs the MIPS self-tests (qemu-mips, qemu-mipsel)
gxemul               make baremetal-check: boots the R3000 demo firmware (testmips machine)
qemu-system-mips     make baremetal-check: boots the MIPS32 demo firmware (Malta board, both byte orders)
clang                make fuzz: libFuzzer targets (clang++ -fsanitize=fuzzer)
libclang-rt-14-dev   make fuzz: the libFuzzer, ASan and UBSan runtimes of clang 14
"

quiet=0
[ "${1:-}" = "--quiet" ] && quiet=1

missing=""
for pkg in $(printf '%s\n' "$PACKAGES" | awk 'NF { print $1 }'); do
    if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed'; then
        missing="$missing $pkg"
    fi
done

if [ -z "$missing" ]; then
    [ "$quiet" -eq 1 ] || echo "install-deps: all Debian packages are present."
    exit 0
fi

echo "install-deps: missing Debian packages:"
for pkg in $missing; do
    printf '%s\n' "$PACKAGES" | awk -v p="$pkg" '$1 == p { $1 = ""; printf "  %-22s%s\n", p, $0 }'
done

if [ "$(id -u)" -ne 0 ]; then
    echo "install-deps: not root; run this, then try again:"
    echo "  sudo apt-get update && sudo apt-get install -y --no-install-recommends$missing"
    exit 1
fi

echo "install-deps: installing:$missing"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
# shellcheck disable=SC2086
apt-get install -y -qq --no-install-recommends $missing
echo "install-deps: done."
