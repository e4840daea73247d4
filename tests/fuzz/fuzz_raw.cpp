// fuzz_raw.cpp - libFuzzer target: raw volumes through read_raw with header parameters decoded from the input, and the option parsers.
//
// Input: nx, ny, nz (3 x uint32, little-endian), a flags byte (bits 0-1 type u8 s8 u16 s16,
// bit 2 big-endian, bit 3 the parsers instead), a voxel limit (uint32, 0: the fuzz default),
// then the file's bytes.  Every failure must be a vsh::Error; a volume read must be the bytes.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "base/error.hpp"
#include "fuzz_support.hpp"
#include "io/raw_io.hpp"

namespace {

uint32_t le32(const uint8_t *p) { return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24; }

void fuzz_parsers(const std::string &text)
{
    try {
        const auto d = vsh::parse_dims(text, "--dims");
        if (d[0] == 0 || d[1] == 0 || d[2] == 0)
            fuzz::violated("parse_dims accepted a zero dimension");
    } catch (const vsh::Error &) {
    }
    try {
        for (double s : vsh::parse_aspect(text, "--aspect"))
            if (!(s > 0.0) || !std::isfinite(s))
                fuzz::violated("parse_aspect accepted a spacing that is not positive and finite");
    } catch (const vsh::Error &) {
    }
    try {
        const auto v = vsh::parse_vector(text, "--light");
        if (v[0] == 0.0 && v[1] == 0.0 && v[2] == 0.0)
            fuzz::violated("parse_vector accepted the zero vector");
        if (std::max({std::fabs(v[0]), std::fabs(v[1]), std::fabs(v[2])}) != 1.0)
            fuzz::violated("parse_vector did not scale the direction to a largest component of 1");
    } catch (const vsh::Error &) {
    }
    try {
        const uint64_t m = vsh::parse_max_voxels(text, "--max-voxels");
        if (m == 0 || m > (uint64_t(1) << 48))
            fuzz::violated("parse_max_voxels accepted a limit out of range");
    } catch (const vsh::Error &) {
    }
    try {
        (void)vsh::parse_scalar(text, "--type");
        (void)vsh::parse_byte_order(text, "--endian");
    } catch (const vsh::Error &) {
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 17)
        return 0;
    const std::array<uint32_t, 3> dims{le32(data), le32(data + 4), le32(data + 8)};
    const uint8_t flags = data[12];
    const uint32_t limit = le32(data + 13);
    const uint8_t *payload = data + 17;
    const size_t payload_size = size - 17;
    if (flags & 8) {
        fuzz_parsers(std::string(reinterpret_cast<const char *>(payload), payload_size));
        return 0;
    }
    static const vsh_scalar types[4] = {VSH_SCALAR_U8, VSH_SCALAR_S8, VSH_SCALAR_U16, VSH_SCALAR_S16};
    const vsh_scalar type = types[flags & 3];
    const vsh::ByteOrder order = (flags & 4) ? vsh::ByteOrder::big : vsh::ByteOrder::little;
    const std::string path = fuzz::write_input("input.raw", payload, payload_size);
    vsh::set_max_voxels(limit ? limit : uint64_t(1) << 22);
    try {
        const vsh::Volume v = vsh::read_raw(path, "fuzz", dims, type, order, {1.0, 1.0, 1.0});
        if (v.nx != dims[0] || v.ny != dims[1] || v.nz != dims[2] || v.type != type)
            fuzz::violated("read_raw returned other dimensions or type than asked");
        if (v.bytes.size() != payload_size || v.voxels() * vsh::scalar_bytes(type) != payload_size)
            fuzz::violated("read_raw accepted a file whose size does not match the dimensions");
        if (v.voxels() > vsh::max_voxels())
            fuzz::violated("read_raw accepted more voxels than the limit");
        const bool swap = vsh::scalar_bytes(type) == 2 && order != vsh::native_byte_order();
        for (size_t i = 0; i < payload_size; ++i)
            if (v.bytes[i] != payload[swap ? (i ^ 1u) : i])
                fuzz::violated("read_raw's samples are not the file's bytes");
    } catch (const vsh::Error &) {
    }
    return 0;
}
