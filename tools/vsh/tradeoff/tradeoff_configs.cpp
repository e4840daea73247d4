// tradeoff_configs.cpp - the configurations of `vsh tradeoff`: every build of the variant archive, the octahedral code, the baselines.
#include "tradeoff/tradeoff.hpp"

extern "C" {
VSHV_DECLARE_OPS(a6e8);
VSHV_DECLARE_OPS(a6e16);
VSHV_DECLARE_OPS(a7e8);
VSHV_DECLARE_OPS(a7e16);
VSHV_DECLARE_OPS(a8e8);
VSHV_DECLARE_OPS(a8e16);
VSHV_DECLARE_OPS(a9e8);
VSHV_DECLARE_OPS(a9e16);
VSHV_DECLARE_OPS(a10e8);
VSHV_DECLARE_OPS(a10e16);
VSHV_DECLARE_TRACED(a6e8);
VSHV_DECLARE_TRACED(a6e16);
VSHV_DECLARE_TRACED(a7e8);
VSHV_DECLARE_TRACED(a7e16);
VSHV_DECLARE_TRACED(a8e8);
VSHV_DECLARE_TRACED(a8e16);
VSHV_DECLARE_TRACED(a9e8);
VSHV_DECLARE_TRACED(a9e16);
VSHV_DECLARE_TRACED(a10e8);
VSHV_DECLARE_TRACED(a10e16);
}

namespace vsh {
namespace {

struct Build {
    const vshv_ops *ops;
    const vshv_kernel_set *traced;
};

const Build builds[] = {
    {&vshv_a6e8_ops, &vshv_a6e8_traced_kernels},   {&vshv_a6e16_ops, &vshv_a6e16_traced_kernels},
    {&vshv_a7e8_ops, &vshv_a7e8_traced_kernels},   {&vshv_a7e16_ops, &vshv_a7e16_traced_kernels},
    {&vshv_a8e8_ops, &vshv_a8e8_traced_kernels},   {&vshv_a8e16_ops, &vshv_a8e16_traced_kernels},
    {&vshv_a9e8_ops, &vshv_a9e8_traced_kernels},   {&vshv_a9e16_ops, &vshv_a9e16_traced_kernels},
    {&vshv_a10e8_ops, &vshv_a10e8_traced_kernels}, {&vshv_a10e16_ops, &vshv_a10e16_traced_kernels},
};

const Build *build_of(uint32_t a, uint32_t e)
{
    for (const Build &b : builds)
        if (b.ops->angle_bits == a && b.ops->entry_bits == e)
            return &b;
    return nullptr;
}

const char *layout_label(vshv_layout l)
{
    switch (l) {
    case VSHV_LAYOUT_PAPER768: return "paper768";
    case VSHV_LAYOUT_PAPER128: return "paper128";
    case VSHV_LAYOUT_QUARTER: return "quarter";
    case VSHV_LAYOUT_LUT: return "lut";
    }
    return "?";
}

} // namespace

const vshv_ops *variant_ops(uint32_t angle_bits, uint32_t entry_bits)
{
    const Build *b = build_of(angle_bits, entry_bits);
    return b ? b->ops : nullptr;
}

const vshv_kernel_set *variant_traced(uint32_t angle_bits, uint32_t entry_bits)
{
    const Build *b = build_of(angle_bits, entry_bits);
    return b ? b->traced : nullptr;
}

std::vector<TradeoffConfig> tradeoff_configs(bool with_octa)
{
    std::vector<TradeoffConfig> out;
    for (const Build &b : builds)
        for (int l = VSHV_LAYOUT_FIRST; l <= VSHV_LAYOUT_LAST; ++l) {
            TradeoffConfig c;
            c.layout = layout_label(static_cast<vshv_layout>(l));
            c.name = std::string(b.ops->name) + "_" + c.layout;
            c.family = "spherical";
            c.angle_bits = b.ops->angle_bits;
            c.entry_bits = b.ops->entry_bits;
            c.ops = b.ops;
            c.traced = b.traced;
            c.vlayout = static_cast<vshv_layout>(l);
            c.paper = c.angle_bits == 8 && c.entry_bits == 16 && c.vlayout == VSHV_LAYOUT_PAPER768;
            out.push_back(c);
        }
    if (with_octa) {
        TradeoffConfig c;
        c.name = "octa16_lut";
        c.family = "octahedral";
        c.angle_bits = 8;
        c.entry_bits = 16;
        c.layout = "lut";
        out.push_back(c);
    }
    for (const char *trad : {"trad_float", "trad_fixed"}) {
        TradeoffConfig c;
        c.name = trad;
        c.family = trad;
        c.entry_bits = c.name == "trad_float" ? 32 : 16;
        c.layout = "-";
        out.push_back(c);
    }
    return out;
}

} // namespace vsh
