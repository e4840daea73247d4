// fuzz_nrrd.cpp - libFuzzer target: the input as an attached-header .nrrd file through read_nrrd (Teem).
//
// Every failure must be a vsh::Error; a volume read must have a sample per voxel, within the limit.
#include "base/error.hpp"
#include "fuzz_support.hpp"
#include "io/nrrd_io.hpp"

// Teem 1.12 leaks its gzip stream state when gzip-encoded data fails to decode (a library leak on
// an error path, found by this target's first run); only those frames are suppressed.
extern "C" const char *__lsan_default_suppressions() { return "leak:_nrrdGzOpen\nleak:inflateInit2_\n"; }

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const std::string path = fuzz::write_input("input.nrrd", data, size);
    try {
        const vsh::Volume v = vsh::read_nrrd(path);
        if (v.voxels() == 0 || v.voxels() > vsh::max_voxels())
            fuzz::violated("read_nrrd returned an empty volume or one over the voxel limit");
        if (v.bytes.size() != v.voxels() * vsh::scalar_bytes(v.type))
            fuzz::violated("read_nrrd's samples do not match its dimensions");
    } catch (const vsh::Error &) {
    }
    return 0;
}
