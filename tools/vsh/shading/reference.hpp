// reference.hpp - the double-precision reference shading (GLM), written independently of the library's C code.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "shading/scene.hpp"

namespace vsh {

// The unit direction a (phi, theta) code pair stands for (voxel.h): phi = (p + 1/2) pi/256 from +z,
// theta = t 2pi/256 from +x towards +y.
glm::dvec3 code_direction(uint32_t phi, uint32_t theta);

// N.L after the sides rule (one-sided max(0, x), two-sided |x|), clamped to 1.
double apply_sides(double nl, vsh_sides sides);

// Per-voxel float shading of a whole volume: N.L and RGB (packed as vsh_rgba_pack, alpha 255).
struct FloatShading {
    std::vector<double> nl;
    std::vector<uint32_t> rgb;
};

struct Reference {
    FloatShading exact;              // exact gradient normals
    std::vector<uint8_t> nonzero;    // 1 where the exact gradient is not zero
    std::vector<uint8_t> material;   // material index per voxel
    size_t nonzero_count = 0;
};

// Exact gradient (central differences as normalize.h defines them, times the scene's weights),
// unit normal, N.L with the light, RGB = round(min(1, Ka + Kd N.L) colour).
Reference compute_reference(const Scene &scene, const glm::dvec3 &light, vsh_sides sides);

// The same float shading with each normal replaced by the direction of its quantized codes in
// `packed` (zero gradient: N.L = 0): what an 8+8-bit code allows at best.
FloatShading compute_floor(const Scene &scene, const Reference &reference, const std::vector<uint32_t> &packed,
                           const glm::dvec3 &light, vsh_sides sides);

} // namespace vsh
