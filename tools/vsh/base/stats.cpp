// stats.cpp - RMSE and max absolute error over masked voxels; code-by-code comparison of packed voxels.
#include "base/stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

extern "C" {
#include "volshade/voxel.h"
}

namespace vsh {
namespace {

class Accumulator {
public:
    void add(double error)
    {
        const double e = std::fabs(error);
        sum_sq_ += e * e;
        max_ = std::max(max_, e);
        ++n_;
    }
    ErrorStats result() const
    {
        ErrorStats s;
        s.samples = n_;
        s.max = max_;
        s.rmse = n_ ? std::sqrt(sum_sq_ / static_cast<double>(n_)) : 0.0;
        return s;
    }

private:
    double sum_sq_ = 0.0, max_ = 0.0;
    size_t n_ = 0;
};

uint32_t code_diff(uint32_t a, uint32_t b) { return a > b ? a - b : b - a; }

} // namespace

ErrorStats nl_errors(const std::vector<double> &nl, const std::vector<double> &ref, const std::vector<uint8_t> &mask)
{
    Accumulator acc;
    for (size_t i = 0; i < ref.size(); ++i)
        if (mask[i])
            acc.add(nl[i] - ref[i]);
    return acc.result();
}

ErrorStats rgb_errors(const std::vector<uint32_t> &rgba, const std::vector<uint32_t> &ref,
                      const std::vector<uint8_t> &mask)
{
    Accumulator acc;
    for (size_t i = 0; i < ref.size(); ++i) {
        if (!mask[i])
            continue;
        const uint32_t a = rgba[i], b = ref[i];
        acc.add(double(vsh_rgba_r(a)) - double(vsh_rgba_r(b)));
        acc.add(double(vsh_rgba_g(a)) - double(vsh_rgba_g(b)));
        acc.add(double(vsh_rgba_b(a)) - double(vsh_rgba_b(b)));
    }
    return acc.result();
}

CodeAgreement compare_codes(const std::vector<uint32_t> &a, const std::vector<uint32_t> &b)
{
    CodeAgreement c;
    for (size_t i = 0; i < a.size(); ++i) {
        const uint32_t x = a[i], y = b[i];
        const uint32_t dm = code_diff(vsh_voxel_magnitude(x), vsh_voxel_magnitude(y));
        const uint32_t dp = code_diff(vsh_voxel_phi(x), vsh_voxel_phi(y));
        const uint32_t dt_raw = code_diff(vsh_voxel_theta(x), vsh_voxel_theta(y));
        const uint32_t dt = std::min(dt_raw, 256u - dt_raw);
        if (dm == 0 && dp == 0 && dt == 0)
            ++c.identical;
        if (vsh_voxel_material(x) != vsh_voxel_material(y))
            ++c.material_differs;
        c.max_magnitude = std::max(c.max_magnitude, dm);
        c.max_phi = std::max(c.max_phi, dp);
        c.max_theta = std::max(c.max_theta, dt);
    }
    return c;
}

} // namespace vsh
