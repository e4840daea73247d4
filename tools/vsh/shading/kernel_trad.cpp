// kernel_trad.cpp - the traditional kernels behind the Kernel interface: trad_float (host.h) and trad_fixed (trad.h).
#include <algorithm>

#include "shading/kernels.hpp"

namespace vsh {
namespace {

uint32_t material_count(const Scene &scene) { return static_cast<uint32_t>(scene.materials.size()); }

class TradFloat final : public Kernel {
public:
    explicit TradFloat(const KernelInputs &in) : n_(in.scene.volume.voxels())
    {
        const std::string &name = in.scene.volume.name;
        const vsh_volume view = in.scene.volume.view();
        const vsh_normalize_params params = in.scene.params();
        voxels_.resize(n_);
        check(vsh_trad_voxels_float(&view, &params, voxels_.data(), n_), "vsh_trad_voxels_float", name);

        const uint32_t nm = material_count(in.scene);
        const size_t bytes = vsh::size_of(vsh_trad_float_materials_size, "vsh_trad_float_materials_size", nm);
        materials_.resize((bytes + sizeof(vsh_trad_float_material) - 1) / sizeof(vsh_trad_float_material));
        check(vsh_trad_float_materials_build(in.scene.materials.data(), nm, materials_.data(), bytes),
              "vsh_trad_float_materials_build", name);
        check(vsh_trad_float_shader_init(&shader_, &in.light, in.sides, materials_.data(), bytes, nm),
              "vsh_trad_float_shader_init", name);
    }

    void shade(uint32_t *rgba) const override
    {
        check(vsh_shade_trad_float(&shader_, voxels_.data(), rgba, n_), "vsh_shade_trad_float");
    }
    void shade_counted(uint32_t *rgba) const override
    {
        check(vsh_shade_trad_float_counted(&shader_, voxels_.data(), rgba, n_), "vsh_shade_trad_float_counted");
    }
    void nl(std::vector<double> &out) const override
    {
        out.resize(n_);
        std::vector<float> batch(nl_batch);
        for (size_t i = 0; i < n_; i += nl_batch) {
            const size_t m = std::min(nl_batch, n_ - i);
            check(vsh_shade_nl_trad_float(&shader_, voxels_.data() + i, batch.data(), m), "vsh_shade_nl_trad_float");
            std::copy(batch.begin(), batch.begin() + static_cast<std::ptrdiff_t>(m), out.begin() + static_cast<std::ptrdiff_t>(i));
        }
    }

private:
    size_t n_;
    std::vector<vsh_float_voxel> voxels_;
    std::vector<vsh_trad_float_material> materials_;
    vsh_trad_float_shader shader_{};
};

class TradFixed final : public Kernel {
public:
    explicit TradFixed(const KernelInputs &in) : n_(in.scene.volume.voxels())
    {
        const std::string &name = in.scene.volume.name;
        const vsh_volume view = in.scene.volume.view();
        const vsh_normalize_params params = in.scene.params();
        voxels_.resize(n_);
        check(vsh_trad_voxels_q15(&view, &params, voxels_.data(), n_), "vsh_trad_voxels_q15", name);

        const uint32_t nm = material_count(in.scene);
        const size_t bytes = vsh::size_of(vsh_trad_materials_size, "vsh_trad_materials_size", nm);
        materials_.resize((bytes + sizeof(vsh_trad_material) - 1) / sizeof(vsh_trad_material));
        check(vsh_trad_materials_build(in.scene.materials.data(), nm, materials_.data(), bytes),
              "vsh_trad_materials_build", name);
        check(vsh_trad_shader_init(&shader_, &in.light, in.sides, materials_.data(), bytes, nm),
              "vsh_trad_shader_init", name);
    }

    void shade(uint32_t *rgba) const override
    {
        check(vsh_shade_trad_fixed(&shader_, voxels_.data(), rgba, n_), "vsh_shade_trad_fixed");
    }
    void shade_counted(uint32_t *rgba) const override
    {
        check(vsh_shade_trad_fixed_counted(&shader_, voxels_.data(), rgba, n_), "vsh_shade_trad_fixed_counted");
    }
    void nl(std::vector<double> &out) const override
    {
        out.resize(n_);
        std::vector<vsh_q14> batch(nl_batch);
        for (size_t i = 0; i < n_; i += nl_batch) {
            const size_t m = std::min(nl_batch, n_ - i);
            check(vsh_shade_nl_trad_fixed(&shader_, voxels_.data() + i, batch.data(), m), "vsh_shade_nl_trad_fixed");
            for (size_t j = 0; j < m; ++j)
                out[i + j] = batch[j] / double(VSH_Q14_ONE);
        }
    }

private:
    size_t n_;
    std::vector<vsh_trad_voxel> voxels_;
    std::vector<vsh_trad_material> materials_;
    vsh_trad_shader shader_{};
};

} // namespace

std::unique_ptr<Kernel> make_trad_float_kernel(const KernelInputs &inputs)
{
    return std::make_unique<TradFloat>(inputs);
}

std::unique_ptr<Kernel> make_trad_fixed_kernel(const KernelInputs &inputs)
{
    return std::make_unique<TradFixed>(inputs);
}

} // namespace vsh
