// raw_slab_reader.hpp - a raw volume file read a range of slices at a time (for streaming slabs), never the whole file.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "base/byte_order.hpp"
#include "base/vsh_api.hpp"

namespace vsh {

// Opens path and checks that it holds exactly nx*ny*nz samples of `type`; throws Error(path, ...)
// saying what is wrong (missing, unreadable, wrong size, a zero dimension).
class RawSlabReader {
public:
    RawSlabReader(std::string path, const std::array<uint32_t, 3> &dims, vsh_scalar type, ByteOrder order);
    ~RawSlabReader();
    RawSlabReader(const RawSlabReader &) = delete;
    RawSlabReader &operator=(const RawSlabReader &) = delete;

    const std::string &path() const { return path_; }
    std::array<uint32_t, 3> dims() const { return dims_; }
    vsh_scalar type() const { return type_; }
    size_t slice_bytes() const { return slice_bytes_; }

    // Slices z0 .. z1-1 (z0 < z1 <= nz) in native byte order, x fastest, into out (resized to
    // (z1 - z0) * slice_bytes()).  Throws Error(path, ...) on a short or failed read.
    void read(uint32_t z0, uint32_t z1, std::vector<uint8_t> &out) const;

private:
    std::string path_;
    std::array<uint32_t, 3> dims_;
    vsh_scalar type_;
    ByteOrder order_;
    size_t sample_bytes_ = 1, slice_bytes_ = 0;
    int fd_ = -1;
};

} // namespace vsh
