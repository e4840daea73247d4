// light_path.cpp - building the headline light and the circling light path with the library's snapping.
#include "light_path.hpp"

#include <cmath>

namespace vsh::bench {

LightSetup headline_light() { return make_light({0.3, 0.5, 0.81}, "headline light"); }

std::vector<LightSetup> light_path()
{
    const double degree = std::acos(-1.0) / 180.0;
    const double elevation = 30.0 * degree;
    std::vector<LightSetup> path;
    for (int k = 0; k < light_moves; ++k) {
        const double azimuth = 10.0 * k * degree;
        path.push_back(make_light({std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                                   std::sin(elevation)},
                                  "light path, move " + std::to_string(k)));
    }
    return path;
}

std::string light_path_description()
{
    return std::to_string(light_moves) + " directions: azimuth 0..350 degrees in steps of 10, elevation 30 degrees";
}

} // namespace vsh::bench
