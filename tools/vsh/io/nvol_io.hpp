// nvol_io.hpp - normalized-volume files (.vshn, volshade/nvol.h): read with every check, write atomically.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "base/byte_order.hpp"

namespace vsh {

// A normalized volume: one packed voxel word (voxel.h) per voxel, x fastest, then y, then z.
struct NormalizedVolume {
    std::string name;
    uint32_t nx = 0, ny = 0, nz = 0;
    std::vector<uint32_t> words;
    ByteOrder file_order = ByteOrder::big; // the payload order the file had (reading) or gets (writing)
    // Voxel spacing x : y : z: read from a version 2 file (unset for version 1); written as
    // version 2 when set (as render_spacing's UQ8.8, so only its ratios are kept), else version 1.
    std::optional<std::array<double, 3>> aspect;

    size_t voxels() const { return static_cast<size_t>(nx) * ny * nz; }
    std::string dims_string() const;
};

// Reads and checks a .vshn file: header (magic, version, order, format, reserved bytes), the
// exact file size for its dimensions, and the payload checksum.  Throws Error(path, ...).
NormalizedVolume read_nvol(const std::string &path);

// Writes volume.words with volume.file_order under a temporary name, renamed to path when
// complete.  Throws Error(path, ...) when the words do not match the dimensions or writing fails.
void write_nvol(const NormalizedVolume &volume, const std::string &path);

} // namespace vsh
