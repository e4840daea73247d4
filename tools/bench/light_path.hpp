// light_path.hpp - the benchmark's lights: the headline light and the 36 directions of the light-move scenario.
#pragma once

#include <string>
#include <vector>

#include "shading/light_setup.hpp"

namespace vsh::bench {

// The demo's default light, towards (0.3, 0.5, 0.81): every per-voxel figure is measured with it.
LightSetup headline_light();

constexpr int light_moves = 36;

// The light-move scenario: the light circles the volume, azimuth 0, 10, ..., 350 degrees from +x
// towards +y at 30 degrees of elevation above the xy plane; each snapped to the code grid by the
// library like every light (so every method shades with exactly the same 36 directions).
std::vector<LightSetup> light_path();
std::string light_path_description();

} // namespace vsh::bench
