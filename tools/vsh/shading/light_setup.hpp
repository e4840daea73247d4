// light_setup.hpp - the demo's light: a requested direction snapped to the code grid by the library.
#pragma once

#include <array>
#include <string>

#include <glm/glm.hpp>

#include "base/vsh_api.hpp"

namespace vsh {

struct LightSetup {
    glm::dvec3 requested;          // unit vector asked for
    std::array<int32_t, 3> integer; // what vsh_light_from_vector was given
    vsh_light light;               // the library's codes
    glm::dvec3 grid;               // the exact direction of those codes (the reference's light)
    double error_degrees;          // angle between requested and grid
    std::array<int16_t, 3> q14;    // vsh_light_vector_q14
};

// Throws Error(option, ...) for a zero vector or a library failure.
LightSetup make_light(const std::array<double, 3> &towards, const std::string &option);

} // namespace vsh
