// image_out.cpp - slice extraction and PNG writing through OpenImageIO, under a temporary name then renamed.
#include "image_out.hpp"

#include <OpenImageIO/imageio.h>

#include "atomic_file.hpp"
#include "error.hpp"

extern "C" {
#include "volshade/voxel.h"
}

namespace vsh {

void write_slice_png(const std::string &path, const std::vector<uint32_t> &rgba, uint32_t nx, uint32_t ny,
                     uint32_t z)
{
    const size_t plane = static_cast<size_t>(nx) * ny;
    if ((static_cast<size_t>(z) + 1) * plane > rgba.size())
        throw Error(path, "slice " + std::to_string(z) + " is outside the shaded volume");

    std::vector<uint8_t> pixels(plane * 3);
    const uint32_t *slice = rgba.data() + static_cast<size_t>(z) * plane;
    for (size_t i = 0; i < plane; ++i) {
        pixels[3 * i + 0] = static_cast<uint8_t>(vsh_rgba_r(slice[i]));
        pixels[3 * i + 1] = static_cast<uint8_t>(vsh_rgba_g(slice[i]));
        pixels[3 * i + 2] = static_cast<uint8_t>(vsh_rgba_b(slice[i]));
    }

    AtomicFile file(path);
    auto out = OIIO::ImageOutput::create(path);
    if (!out)
        throw Error(path, "OpenImageIO has no writer for it: " + OIIO::geterror());
    const OIIO::ImageSpec spec(static_cast<int>(nx), static_cast<int>(ny), 3, OIIO::TypeDesc::UINT8);
    if (!out->open(file.temp_path().string(), spec))
        throw Error(path, "cannot open " + file.temp_path().string() + ": " + out->geterror());
    if (!out->write_image(OIIO::TypeDesc::UINT8, pixels.data())) {
        const std::string why = out->geterror();
        out->close();
        throw Error(path, "write failed: " + why);
    }
    if (!out->close())
        throw Error(path, "close failed: " + out->geterror());
    file.commit();
}

} // namespace vsh
