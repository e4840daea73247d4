// volume.cpp - the Volume type: allocation, typed sample access, the library view, spacing to gradient weights.
#include "base/volume.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "base/error.hpp"

namespace vsh {

size_t scalar_bytes(vsh_scalar type)
{
    switch (type) {
    case VSH_SCALAR_U8:
    case VSH_SCALAR_S8: return 1;
    case VSH_SCALAR_U16:
    case VSH_SCALAR_S16: return 2;
    }
    return 0;
}

bool scalar_is_signed(vsh_scalar type) { return type == VSH_SCALAR_S8 || type == VSH_SCALAR_S16; }

int32_t scalar_min(vsh_scalar type)
{
    switch (type) {
    case VSH_SCALAR_S8: return -128;
    case VSH_SCALAR_S16: return -32768;
    default: return 0;
    }
}

int32_t scalar_max(vsh_scalar type)
{
    switch (type) {
    case VSH_SCALAR_U8: return 255;
    case VSH_SCALAR_S8: return 127;
    case VSH_SCALAR_U16: return 65535;
    case VSH_SCALAR_S16: return 32767;
    }
    return 0;
}

const char *scalar_name(vsh_scalar type)
{
    switch (type) {
    case VSH_SCALAR_U8: return "u8";
    case VSH_SCALAR_S8: return "s8";
    case VSH_SCALAR_U16: return "u16";
    case VSH_SCALAR_S16: return "s16";
    }
    return "?";
}

Volume::Volume(std::string volume_name, uint32_t x, uint32_t y, uint32_t z, vsh_scalar scalar,
               std::array<double, 3> spacing)
    : name(std::move(volume_name)), nx(x), ny(y), nz(z), type(scalar), aspect(spacing)
{
    if (nx == 0 || ny == 0 || nz == 0)
        throw Error(name, "every dimension must be at least 1, got " + dims_string());
    const size_t bytes_per = scalar_bytes(type);
    if (bytes_per == 0)
        throw Error(name, "unknown scalar type");
    const unsigned long long count = static_cast<unsigned long long>(nx) * ny * nz;
    // Four bytes per voxel are needed later for the packed words: keep that within size_t too.
    if (count > std::numeric_limits<size_t>::max() / 16)
        throw Error(name, "volume " + dims_string() + " is too large for this host");
    bytes.assign(static_cast<size_t>(count) * bytes_per, 0);
}

int32_t Volume::get(size_t i) const
{
    switch (type) {
    case VSH_SCALAR_U8: return bytes[i];
    case VSH_SCALAR_S8: return static_cast<int8_t>(bytes[i]);
    case VSH_SCALAR_U16: {
        uint16_t v;
        std::memcpy(&v, &bytes[2 * i], 2);
        return v;
    }
    case VSH_SCALAR_S16: {
        int16_t v;
        std::memcpy(&v, &bytes[2 * i], 2);
        return v;
    }
    }
    return 0;
}

void Volume::set(size_t i, int32_t value)
{
    value = std::clamp(value, scalar_min(type), scalar_max(type));
    switch (type) {
    case VSH_SCALAR_U8:
    case VSH_SCALAR_S8: bytes[i] = static_cast<uint8_t>(value & 0xFF); break;
    case VSH_SCALAR_U16: {
        const uint16_t v = static_cast<uint16_t>(value);
        std::memcpy(&bytes[2 * i], &v, 2);
        break;
    }
    case VSH_SCALAR_S16: {
        const int16_t v = static_cast<int16_t>(value);
        std::memcpy(&bytes[2 * i], &v, 2);
        break;
    }
    }
}

std::vector<int32_t> Volume::values() const
{
    std::vector<int32_t> out(voxels());
    for (size_t i = 0; i < out.size(); ++i)
        out[i] = get(i);
    return out;
}

vsh_volume Volume::view() const
{
    vsh_volume v;
    v.data = bytes.data();
    v.type = type;
    v.nx = nx;
    v.ny = ny;
    v.nz = nz;
    return v;
}

std::string Volume::dims_string() const
{
    return std::to_string(nx) + "x" + std::to_string(ny) + "x" + std::to_string(nz);
}

std::string Volume::aspect_string() const
{
    std::ostringstream s;
    s << aspect[0] << ':' << aspect[1] << ':' << aspect[2];
    return s.str();
}

namespace {

// The largest spacing, after checking every one is positive and the ratio is in range.
double checked_largest(const std::array<double, 3> &aspect, const std::string &subject)
{
    for (double a : aspect)
        if (!(a > 0.0) || !std::isfinite(a))
            throw Error(subject, "every voxel spacing must be a positive number");
    const double largest = std::max({aspect[0], aspect[1], aspect[2]});
    const double smallest = std::min({aspect[0], aspect[1], aspect[2]});
    if (largest > max_spacing_ratio * smallest)
        throw Error(subject, "the largest voxel spacing may be at most 16 times the smallest, got "
                                 + std::to_string(largest / smallest) + " times");
    return largest;
}

} // namespace

std::array<uint16_t, 3> gradient_weights(const std::array<double, 3> &aspect, const std::string &subject)
{
    const double largest = checked_largest(aspect, subject);
    std::array<uint16_t, 3> w{};
    for (size_t a = 0; a < 3; ++a)
        w[a] = static_cast<uint16_t>(
            std::clamp(std::lround(VSH_WEIGHT_ONE * largest / aspect[a]), 1L, static_cast<long>(VSH_WEIGHT_MAX)));
    return w;
}

std::array<uint16_t, 3> render_spacing(const std::array<double, 3> &aspect, const std::string &subject)
{
    const double largest = checked_largest(aspect, subject);
    std::array<uint16_t, 3> s{};
    for (size_t a = 0; a < 3; ++a)
        s[a] = static_cast<uint16_t>(std::clamp(std::lround(32768.0 * aspect[a] / largest), 1L, 32768L));
    return s;
}

std::string q8_triple(const std::array<uint16_t, 3> &v)
{
    std::ostringstream s;
    for (size_t a = 0; a < 3; ++a)
        s << (a ? "," : "") << static_cast<double>(v[a]) / 256.0;
    return s.str();
}

} // namespace vsh
