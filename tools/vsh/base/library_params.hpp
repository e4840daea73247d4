// library_params.hpp - the library's vsh_normalize_params and vsh_material built from the tool's tables and double coefficients.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "base/vsh_api.hpp"

namespace vsh {

// The parameters vsh_normalize takes: classify (vsh_classify_map_length entries) indexed by
// (value - type minimum) >> classify_shift, gradient weights in UQ8.8 (256 = 1.0), mag_shift.
// The result points into classify: valid while that vector lives unchanged.
vsh_normalize_params normalize_params(const std::vector<uint8_t> &classify, uint32_t classify_shift,
                                      const std::array<uint16_t, 3> &weights_q8, uint8_t mag_shift);

// A library material: ka and kd (doubles, clamped to [0, 1]) rounded to nearest UQ1.15 by
// to_uq15 (0 .. VSH_UQ15_ONE, no overflow), colour and alpha as given.  ka + kd is not limited
// here: a caller that wants ka + kd <= 1 reduces kd itself.
vsh_material library_material(double ka, double kd, uint8_t r, uint8_t g, uint8_t b, uint8_t a);

} // namespace vsh
