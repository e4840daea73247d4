// fixed_point.hpp - converting the tool's double settings into the library's fixed-point types.
#pragma once

#include <algorithm>
#include <cmath>

#include "base/vsh_api.hpp"

namespace vsh {

// k in [0, 1] as UQ1.15, rounded to nearest; values outside are clamped to 0 and 1 first.
inline vsh_uq15 to_uq15(double k)
{
    return static_cast<vsh_uq15>(std::lround(std::clamp(k, 0.0, 1.0) * VSH_UQ15_ONE));
}

} // namespace vsh
