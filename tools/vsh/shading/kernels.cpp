// kernels.cpp - the kernel list and the factory that picks a family by name.
#include "shading/kernels.hpp"

#include "base/error.hpp"

namespace vsh {

const std::vector<std::string> &kernel_names()
{
    static const std::vector<std::string> names = {"trad_float", "trad_fixed", "paper768",
                                                   "paper128", "quarter", "lut", "lut_levels"};
    return names;
}

bool is_table_kernel(const std::string &name)
{
    return name == "paper768" || name == "paper128" || name == "quarter" || name == "lut"
        || name == "lut_levels";
}

std::unique_ptr<Kernel> make_kernel(const std::string &name, const KernelInputs &inputs)
{
    if (name == "trad_float")
        return make_trad_float_kernel(inputs);
    if (name == "trad_fixed")
        return make_trad_fixed_kernel(inputs);
    if (name == "paper768")
        return make_table_kernel(VSH_KERNEL_PAPER768, inputs);
    if (name == "paper128")
        return make_table_kernel(VSH_KERNEL_PAPER128, inputs);
    if (name == "quarter")
        return make_table_kernel(VSH_KERNEL_QUARTER, inputs);
    if (name == "lut")
        return make_table_kernel(VSH_KERNEL_LUT, inputs);
    if (name == "lut_levels")
        return make_table_kernel(VSH_KERNEL_LUT, inputs, true);
    throw Error("kernel", "unknown kernel '" + name + "'");
}

} // namespace vsh
