// tradeoff_render.hpp - rendering a volume of already shaded RGBA8 words with the library's shear-warp renderer, for image PSNR.
#pragma once

#include <cstdint>
#include <vector>

#include "base/volume.hpp"

namespace vsh {

// Renders `rgba` (one shaded word per voxel of `volume`, x fastest) from the oblique view of
// `vsh render --view oblique` into a size x size RGB8 image.  Throws Error on a library failure.
std::vector<uint8_t> render_shaded(const Volume &volume, const std::vector<uint32_t> &rgba, uint32_t size);

} // namespace vsh
