// volume.hpp - a scalar volume held by the tool: dimensions, scalar type, voxel spacing, native-order samples.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "base/vsh_api.hpp"

namespace vsh {

// Bytes per sample, signedness and value range of a library scalar type.
size_t scalar_bytes(vsh_scalar type);
bool scalar_is_signed(vsh_scalar type);
int32_t scalar_min(vsh_scalar type);
int32_t scalar_max(vsh_scalar type);
const char *scalar_name(vsh_scalar type); // "u8", "s8", "u16", "s16"

struct Volume {
    std::string name;
    uint32_t nx = 0, ny = 0, nz = 0;
    vsh_scalar type = VSH_SCALAR_U8;
    std::array<double, 3> aspect{1.0, 1.0, 1.0}; // voxel spacing x : y : z
    std::optional<std::array<std::array<double, 3>, 3>> patient_axes; // column a: unit direction of index axis a in LPS patient space (x left, y posterior, z superior); unset: unknown
    std::string units;                           // the values' units as the header states them ("HU", ...); empty: not stated
    std::vector<uint8_t> bytes;                  // samples, x fastest, native byte order

    Volume() = default;
    // Allocates zeroed samples; throws Error(name, ...) on a zero or oversized dimension.
    Volume(std::string volume_name, uint32_t x, uint32_t y, uint32_t z, vsh_scalar scalar,
           std::array<double, 3> spacing);

    size_t voxels() const { return static_cast<size_t>(nx) * ny * nz; }
    size_t index(uint32_t x, uint32_t y, uint32_t z) const
    {
        return (static_cast<size_t>(z) * ny + y) * nx + x;
    }
    int32_t get(size_t i) const;
    void set(size_t i, int32_t value); // clamps to the type's range
    std::vector<int32_t> values() const;

    // The library's view of the samples (valid while this Volume lives unchanged).
    vsh_volume view() const;

    std::string dims_string() const;   // "256x256x113"
    std::string aspect_string() const; // "1:1:2"
};

// The largest spacing over the smallest may be at most this (the gradient weights' range).
constexpr double max_spacing_ratio = 16.0;

// Gradient weights for a voxel spacing, UQ8.8 (normalize.h): w_a = round(256 max spacing /
// spacing_a), 256 .. 4096 (1:1:2 -> 512, 512, 256; 0.957:0.957:1.5 -> 401, 401, 256).  Throws
// Error(subject, ...) for a spacing that is not a positive number or a ratio above 16.
std::array<uint16_t, 3> gradient_weights(const std::array<double, 3> &aspect, const std::string &subject);

// The renderer's spacing, UQ8.8 (render.h): round(32768 spacing_a / max spacing), so the largest
// is 32768 and every ratio is kept to within 2^-12; the same checks as gradient_weights.
std::array<uint16_t, 3> render_spacing(const std::array<double, 3> &aspect, const std::string &subject);

// Three UQ8.8 values as decimals, e.g. weights 512, 512, 256 -> "2,2,1", 401 -> "1.566".
std::string q8_triple(const std::array<uint16_t, 3> &v);

} // namespace vsh
