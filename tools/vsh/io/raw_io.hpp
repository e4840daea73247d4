// raw_io.hpp - raw (headerless) volume files: read with given dims, type and byte order; write atomically.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "base/byte_order.hpp"
#include "base/volume.hpp"

namespace vsh {

// Reads path as nx*ny*nz samples of `type` in `order` after header_bytes bytes that are skipped;
// the file size must equal header_bytes + the byte count exactly.  Throws Error(path, ...)
// saying what is wrong.
Volume read_raw(const std::string &path, const std::string &name, const std::array<uint32_t, 3> &dims,
                vsh_scalar type, ByteOrder order, const std::array<double, 3> &aspect, uint64_t header_bytes = 0);

// --raw FILE --dims --type --endian --aspect --header-bytes, as the option strings.
struct RawVolumeArgs {
    std::string raw, dims, type, endian, aspect;
    std::string header_bytes; // --header-bytes N: skipped before the samples (empty: 0)
};
// The --raw volume (checked and read), nothing without --raw; throws Error naming the option at fault.
std::optional<Volume> read_raw_option(const RawVolumeArgs &args);

// Writes the samples in `order` to a temporary file beside path, renamed to path when complete.
void write_raw(const Volume &volume, const std::string &path, ByteOrder order);

} // namespace vsh
