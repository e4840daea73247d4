// light_setup.cpp - scaling the requested light to integers, snapping it with the library, measuring the snap.
#include "shading/light_setup.hpp"

#include <cmath>

#include "base/error.hpp"
#include "shading/reference.hpp"

namespace vsh {

LightSetup make_light(const std::array<double, 3> &towards, const std::string &option)
{
    const glm::dvec3 v(towards[0], towards[1], towards[2]);
    const double len = glm::length(v);
    if (!(len > 0.0) || !std::isfinite(len))
        throw Error(option, "the light needs a non-zero, finite direction");

    LightSetup s{};
    s.requested = v / len;
    // A million steps per unit: well inside the encoder's [-2^24, 2^24] and far finer than a code step.
    for (int a = 0; a < 3; ++a)
        s.integer[static_cast<size_t>(a)] = static_cast<int32_t>(std::lround(s.requested[a] * 1e6));
    check(vsh_light_from_vector(s.integer[0], s.integer[1], s.integer[2], &s.light), "vsh_light_from_vector", option);
    check(vsh_light_vector_q14(&s.light, s.q14.data()), "vsh_light_vector_q14", option);
    s.grid = code_direction(s.light.phi, s.light.theta);
    s.error_degrees = std::atan2(glm::length(glm::cross(s.requested, s.grid)), glm::dot(s.requested, s.grid))
                    * 180.0 / std::acos(-1.0);
    return s;
}

} // namespace vsh
