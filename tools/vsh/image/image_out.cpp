// image_out.cpp - slice extraction and PNG writing through OpenImageIO, under a temporary name then renamed.
#include "image/image_out.hpp"

#include <OpenImageIO/imageio.h>

#include "base/atomic_file.hpp"
#include "base/error.hpp"
#include "image/render_png.hpp"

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
    const std::vector<unsigned char> encoded = encode_image(path, nx, ny, pixels.data());
    file.append(encoded.data(), encoded.size());
    file.commit();
}

} // namespace vsh
