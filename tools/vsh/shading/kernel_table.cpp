// kernel_table.cpp - the table kernels behind the Kernel interface: paper768, paper128, quarter and the per-light LUT (with or without its level table).
#include <algorithm>
#include <cstdio>

#include "base/error.hpp"
#include "base/timing.hpp"
#include "shading/kernels.hpp"

namespace vsh {
namespace {

using KernelFn = void (*)(const vsh_shader *, const uint32_t *, uint32_t *, size_t);

// The LUT is built from tables of any layout; the smallest one is used.
constexpr vsh_layout lut_source_layout = VSH_LAYOUT_QUARTER;

class TableKernel final : public Kernel {
public:
    TableKernel(vsh_kernel kernel, const KernelInputs &in, bool levels)
        : voxels_(in.packed.data()), n_(in.packed.size())
    {
        const std::string &name = in.scene.volume.name;
        vsh_shader_config config{};
        config.kernel = kernel;
        switch (kernel) {
        case VSH_KERNEL_PAPER768:
            config.layout = VSH_LAYOUT_PAPER768;
            plain_ = vsh_kernel_paper768;
            counted_ = vsh_kernel_paper768_counted;
            break;
        case VSH_KERNEL_PAPER128:
            config.layout = VSH_LAYOUT_PAPER128;
            plain_ = vsh_kernel_paper128;
            counted_ = vsh_kernel_paper128_counted;
            break;
        case VSH_KERNEL_QUARTER:
            config.layout = VSH_LAYOUT_QUARTER;
            plain_ = vsh_kernel_quarter;
            counted_ = vsh_kernel_quarter_counted;
            break;
        case VSH_KERNEL_LUT:
            config.layout = lut_source_layout;
            plain_ = vsh_kernel_lut;
            counted_ = vsh_kernel_lut_counted;
            lut_.assign(VSH_LUT_ENTRIES, 0);
            config.lut = lut_.data();
            config.lut_bytes = VSH_LUT_BYTES;
            break;
        }
        config.tables = in.tables.data(config.layout);
        config.table_bytes = in.tables.bytes(config.layout);
        config.materials = in.material_table.data();
        config.material_bytes = in.material_table.size() * sizeof(uint32_t);
        config.n_materials = static_cast<uint32_t>(in.scene.materials.size());
        config.sides = in.sides;
        check(vsh_shader_init(&shader_, &config), "vsh_shader_init", name);
        if (levels) {
            levels_.assign(VSH_LUT_ENTRIES, 0);
            check(vsh_shader_attach_lut_levels(&shader_, levels_.data(), VSH_LUT_LEVELS_BYTES),
                  "vsh_shader_attach_lut_levels", name);
        }

        if (kernel == VSH_KERNEL_LUT) {
            vsh_status status = VSH_OK;
            rebuild_seconds_ = median_seconds(std::max(in.runs, 3), [&] {
                const vsh_status s = vsh_shader_set_light(&shader_, in.light);
                if (s != VSH_OK)
                    status = s;
            });
            check(status, "vsh_shader_set_light", name);
            const char *layout_name = vsh_layout_name(lut_source_layout);
            char line[200];
            std::snprintf(line, sizeof line,
                          "%s: per-light rebuild %.1f us (%u entries from %s tables, %u bytes%s), "
                          "i.e. +%.3f ns/voxel for one light over this volume",
                          levels ? "lut_levels" : "lut", rebuild_seconds_ * 1e6, VSH_LUT_ENTRIES,
                          layout_name ? layout_name : "?", VSH_LUT_BYTES,
                          levels ? ", and the level table" : "", n_ ? rebuild_seconds_ * 1e9 / double(n_) : 0.0);
            note_ = line;
        } else {
            check(vsh_shader_set_light(&shader_, in.light), "vsh_shader_set_light", name);
        }
    }

    void shade(uint32_t *rgba) const override { plain_(&shader_, voxels_, rgba, n_); }
    void shade_counted(uint32_t *rgba) const override { counted_(&shader_, voxels_, rgba, n_); }
    void nl(std::vector<double> &out) const override
    {
        out.resize(n_);
        std::vector<vsh_q14> batch(nl_batch);
        for (size_t i = 0; i < n_; i += nl_batch) {
            const size_t m = std::min(nl_batch, n_ - i);
            check(vsh_shade_nl(&shader_, voxels_ + i, batch.data(), m), "vsh_shade_nl");
            for (size_t j = 0; j < m; ++j)
                out[i + j] = batch[j] / double(VSH_Q14_ONE);
        }
    }
    std::string note() const override { return note_; }

private:
    const uint32_t *voxels_;
    size_t n_;
    std::vector<vsh_q14> lut_;
    std::vector<uint16_t> levels_;
    vsh_shader shader_{};
    KernelFn plain_ = nullptr;
    KernelFn counted_ = nullptr;
    double rebuild_seconds_ = 0.0;
    std::string note_;
};

} // namespace

std::unique_ptr<Kernel> make_table_kernel(vsh_kernel kernel, const KernelInputs &inputs, bool levels)
{
    if (levels && kernel != VSH_KERNEL_LUT)
        throw Error("kernel", "a level table belongs to the lut kernel only");
    return std::make_unique<TableKernel>(kernel, inputs, levels);
}

} // namespace vsh
