// stats.hpp - error statistics of a kernel against the reference, and agreement of two normalizations.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace vsh {

struct ErrorStats {
    double rmse = 0.0;
    double max = 0.0;
    size_t samples = 0;
};

// Over the voxels with mask[i] != 0: N.L errors |nl[i] - ref[i]|.
ErrorStats nl_errors(const std::vector<double> &nl, const std::vector<double> &ref, const std::vector<uint8_t> &mask);

// Over the same voxels and the channels R, G, B (alpha ignored): |rgba - ref| in 0..255 steps.
ErrorStats rgb_errors(const std::vector<uint32_t> &rgba, const std::vector<uint32_t> &ref,
                      const std::vector<uint8_t> &mask);

// How two normalized volumes (packed words) agree: voxels with identical magnitude, phi and theta
// codes, and the largest code difference per field (theta measured around the circle, mod 256).
struct CodeAgreement {
    size_t identical = 0;
    size_t material_differs = 0;
    uint32_t max_magnitude = 0, max_phi = 0, max_theta = 0;
};
CodeAgreement compare_codes(const std::vector<uint32_t> &a, const std::vector<uint32_t> &b);

} // namespace vsh
