// nrrd_io.hpp - NRRD volumes (.nrrd, .nhdr) through Teem's nrrd library: read any byte order or encoding, write .nrrd.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "base/byte_order.hpp"
#include "base/volume.hpp"

namespace vsh {

// Reads a 3-D NRRD (2-D: one slice; 4-D with a first axis of size 1: that axis dropped) of
// type uchar, char, ushort or short, any encoding Teem reads; the aspect comes from the axes'
// spacings (or the lengths of their space directions), 1 where neither is given.
// Throws Error(path, ...) with Teem's explanation.
Volume read_nrrd(const std::string &path);

// What a NRRD header says of the volume, read by Teem without the samples (the same checks as
// read_nrrd up to the data): for a scene file, which needs the type and spacing before loading.
struct NrrdInfo {
    std::array<uint32_t, 3> dims{};
    vsh_scalar type = VSH_SCALAR_U8;
    std::array<double, 3> aspect{1.0, 1.0, 1.0};
};
NrrdInfo read_nrrd_info(const std::string &path);

// Writes an attached-header .nrrd (raw encoding, `order` for 16-bit samples) with the volume's
// spacing, under a temporary name renamed into place when complete.  Throws Error(path, ...).
void write_nrrd(const Volume &volume, const std::string &path, ByteOrder order);

// True when the name ends in .nrrd or .nhdr (any case).
bool is_nrrd_name(const std::string &path);

} // namespace vsh
