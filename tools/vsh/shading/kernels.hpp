// kernels.hpp - one interface over every shading kernel of the library, for measuring them side by side.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "shading/layout_tables.hpp"
#include "shading/scene.hpp"

namespace vsh {

// What a kernel is set up from.  The references must outlive the kernel.
struct KernelInputs {
    const Scene &scene;
    const std::vector<uint32_t> &packed;         // vsh_normalize output, one word per voxel
    const std::vector<uint32_t> &material_table; // vsh_material_table_build output
    const LayoutTables &tables;
    vsh_light light;
    vsh_sides sides;
    int runs; // for timing the LUT's per-light rebuild
};

// A kernel bound to one volume, its materials and the light; it owns the per-voxel data it needs
// (trad kernels build their own normals from the scalar volume).
class Kernel {
public:
    virtual ~Kernel() = default;
    // Shades every voxel of the volume into rgba (voxels() words).
    virtual void shade(uint32_t *rgba) const = 0;
    // The same with the _counted build of the kernel (mulcount.h): bumps vsh_mul_count.
    virtual void shade_counted(uint32_t *rgba) const = 0;
    // The N.L each voxel is shaded with, as a double (Q1.14 / 2^14 for the fixed-point kernels).
    virtual void nl(std::vector<double> &out) const = 0;
    // An extra report line (empty if none).
    virtual std::string note() const { return {}; }
};

// "trad_float", "trad_fixed", "paper768", "paper128", "quarter", "lut", "lut_levels", in that order
// ("lut_levels": the LUT kernel with its level table attached, vsh_shader_attach_lut_levels).
const std::vector<std::string> &kernel_names();
bool is_table_kernel(const std::string &name);

// Throws Error on an unknown name or a library failure.
std::unique_ptr<Kernel> make_kernel(const std::string &name, const KernelInputs &inputs);

// The two families (kernel_trad.cpp, kernel_table.cpp).
std::unique_ptr<Kernel> make_trad_float_kernel(const KernelInputs &inputs);
std::unique_ptr<Kernel> make_trad_fixed_kernel(const KernelInputs &inputs);
// levels (VSH_KERNEL_LUT only): attach the LUT kernel's level table.
std::unique_ptr<Kernel> make_table_kernel(vsh_kernel kernel, const KernelInputs &inputs, bool levels = false);

// Voxels shaded per batch when a kernel's N.L is converted to doubles.
constexpr size_t nl_batch = 65536;

} // namespace vsh
