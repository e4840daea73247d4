// fuzz_stack.cpp - libFuzzer target: the input as a slice image (PNG, TIFF, PGM, BMP, JPEG, TGA by its first byte) through read_slice_stack (OpenImageIO).
//
// Byte 0: bits 0-2 the file type, bit 3 read it twice as a two-slice stack; the rest is the
// file.  Every failure must be a vsh::Error; a volume read must be 2-D slices within the limit.
#include "base/error.hpp"
#include "fuzz_support.hpp"
#include "io/stack_io.hpp"

// OpenImageIO 2.4's PNG reader leaks one std::string when libpng longjmps out of its read
// callback on a truncated file (see tests/test_volume_io.cpp): that library frame only.
extern "C" const char *__lsan_default_suppressions()
{
    return "leak:OpenImageIO_v2_4::PNGInput::PngReadCallback\n";
}
extern "C" const char *__asan_default_options() { return "fast_unwind_on_malloc=0"; }

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1)
        return 0;
    static const char *const ext[8] = {"png", "tif", "pgm", "bmp", "jpg", "tga", "png", "tif"};
    const std::string path = fuzz::write_input(std::string("slice.") + ext[data[0] & 7], data + 1, size - 1);
    std::vector<std::string> files{path};
    if (data[0] & 8)
        files.push_back(path);
    try {
        const vsh::Volume v = vsh::read_slice_stack(files, "fuzz", {1.0, 1.0, 1.0});
        if (v.voxels() == 0 || v.voxels() > vsh::max_voxels())
            fuzz::violated("read_slice_stack returned an empty volume or one over the voxel limit");
        if (v.bytes.size() != v.voxels() * vsh::scalar_bytes(v.type))
            fuzz::violated("read_slice_stack's samples do not match its dimensions");
        if (files.size() == 2 && v.nz != 2)
            fuzz::violated("a stack of two files did not give two slices");
    } catch (const vsh::Error &) {
    }
    return 0;
}
