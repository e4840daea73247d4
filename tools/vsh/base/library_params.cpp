// library_params.cpp - filling the library's normalization and material structs from the tool's values.
#include "base/library_params.hpp"

#include "base/fixed_point.hpp"

namespace vsh {

vsh_normalize_params normalize_params(const std::vector<uint8_t> &classify, uint32_t classify_shift,
                                      const std::array<uint16_t, 3> &weights_q8, uint8_t mag_shift)
{
    vsh_normalize_params p;
    p.classify = classify.data();
    p.classify_shift = classify_shift;
    p.weight_q8[0] = weights_q8[0];
    p.weight_q8[1] = weights_q8[1];
    p.weight_q8[2] = weights_q8[2];
    p.mag_shift = mag_shift;
    return p;
}

vsh_material library_material(double ka, double kd, uint8_t r, uint8_t g, uint8_t b, uint8_t a)
{
    vsh_material m;
    m.ka = to_uq15(ka);
    m.kd = to_uq15(kd);
    m.r = r;
    m.g = g;
    m.b = b;
    m.a = a;
    return m;
}

} // namespace vsh
