// image_out.hpp - PNG output of one z slice of a shaded volume (OpenImageIO, RGB8, written atomically).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vsh {

// Writes slice z of the nx*ny*nz RGBA words (vsh_rgba_pack order) as an opaque RGB8 PNG: alpha is
// dropped, row 0 of the image is y = 0.  Throws Error(path, ...) on failure.
void write_slice_png(const std::string &path, const std::vector<uint32_t> &rgba, uint32_t nx, uint32_t ny,
                     uint32_t z);

} // namespace vsh
