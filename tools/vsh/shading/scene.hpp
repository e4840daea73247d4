// scene.hpp - a volume with its classification map, materials and normalization parameters.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "base/volume.hpp"

namespace vsh {

struct Scene {
    Volume volume;
    std::string classification;       // a short description of the map, for the report
    std::vector<uint8_t> classify;    // vsh_classify_map_length(type, classify_shift) entries
    uint32_t classify_shift = 0;
    std::array<uint16_t, 3> weights{256, 256, 256}; // UQ8.8
    uint8_t mag_shift = 0;
    std::vector<vsh_material> materials;
    std::vector<std::string> material_names;

    // Points into this Scene: valid while it lives unchanged.
    vsh_normalize_params params() const;
    // The material index of a sample value, as the library computes it from the map.
    uint8_t material_of(int32_t value) const;
};

// 8-bit volumes: value <= 0 is air (black, transparent), anything else one white material
// (Ka 0.1, Kd 0.9).  16-bit volumes: CT-like air / soft tissue / bone with a 2^(bits-4) map.
// mag_shift 0 for 8-bit, 4 for 16-bit; weights from the volume's spacing.
Scene make_scene(Volume volume);

} // namespace vsh
