// volshade_methods.cpp - the floors and volshade's kernels (trad_float, trad_fixed, paper768, paper128, quarter, lut, lut_levels, the reference loops *_ref, the x86 SIMD loops *_sse2 / *_avx2) as Methods.
#include <algorithm>

#include "../../src/host/kernel_lut_x86.h"

#include "floor_pass.hpp"
#include "lookup_floor.hpp"
#include "method.hpp"

namespace vsh::bench {
namespace {

constexpr size_t nl_batch = 65536;

// One n.l entry as a double: the float kernel's as it is, a Q1.14 one scaled to 1.0.
double nl_value(float v) { return v; }
double nl_value(vsh_q14 v) { return v / double(VSH_Q14_ONE); }

// Every voxel's n.l into out, nl_batch voxels at a time: shade_batch(first, count, batch) fills
// batch[0, count) with the n.l of voxels [first, first + count).
template <class Entry, class ShadeBatch>
void nl_in_batches(size_t voxels, std::vector<double> &out, ShadeBatch shade_batch)
{
    out.resize(voxels);
    std::vector<Entry> batch(nl_batch);
    for (size_t i = 0; i < voxels; i += nl_batch) {
        const size_t m = std::min(nl_batch, voxels - i);
        shade_batch(i, m, batch.data());
        for (size_t j = 0; j < m; ++j)
            out[i + j] = nl_value(batch[j]);
    }
}

class FloorMethod final : public Method {
public:
    explicit FloorMethod(const BenchVolume &v)
        : Method("floor", Family::floor,
                 "reads the packed voxel word, ORs in an alpha byte, writes the RGBA word (SSE2 16-byte loads/stores)"),
          in_(v.packed.data()), n_(v.voxels()) {}

    void set_light(const LightSetup &) override {}
    void shade(uint32_t *rgba) override { floor_pass(in_, rgba, n_, 0xFF000000u); }
    bool nl(std::vector<double> &) override { return false; }

private:
    const uint32_t *in_;
    size_t n_;
};

class TradFloatMethod final : public Method {
public:
    explicit TradFloatMethod(const BenchVolume &v)
        : Method("trad_float", Family::traditional,
                 "16-byte voxel (float normal): n.l in float (3 mul), per channel KaC + KdC*N.L (3 mul), round to RGBA8; the library's object, instructions below"),
          v_(v)
    {
        const uint32_t nm = v.n_materials();
        bytes_ = vsh::size_of(vsh_trad_float_materials_size, "vsh_trad_float_materials_size", nm);
        materials_.resize((bytes_ + sizeof(vsh_trad_float_material) - 1) / sizeof(vsh_trad_float_material));
        check(vsh_trad_float_materials_build(v.scene.materials.data(), nm, materials_.data(), bytes_),
              "vsh_trad_float_materials_build", v.label);
    }

    void set_light(const LightSetup &light) override
    {
        check(vsh_trad_float_shader_init(&shader_, &light.light, VSH_ONE_SIDED, materials_.data(), bytes_,
                                         v_.n_materials()),
              "vsh_trad_float_shader_init", v_.label);
    }
    void shade(uint32_t *rgba) override
    {
        check(vsh_shade_trad_float(&shader_, v_.float_voxels.data(), rgba, v_.voxels()), "vsh_shade_trad_float");
    }
    bool nl(std::vector<double> &out) override
    {
        nl_in_batches<float>(v_.voxels(), out, [&](size_t first, size_t m, float *batch) {
            check(vsh_shade_nl_trad_float(&shader_, v_.float_voxels.data() + first, batch, m),
                  "vsh_shade_nl_trad_float");
        });
        return true;
    }

private:
    const BenchVolume &v_;
    size_t bytes_ = 0;
    std::vector<vsh_trad_float_material> materials_;
    vsh_trad_float_shader shader_{};
};

class TradFixedMethod final : public Method {
public:
    explicit TradFixedMethod(const BenchVolume &v)
        : Method("trad_fixed", Family::traditional,
                 "8-byte voxel (Q15 normal): n.l in int32 (3 mul), per channel KaC + KdC*N.L (3 mul), round to RGBA8"),
          v_(v)
    {
        const uint32_t nm = v.n_materials();
        bytes_ = vsh::size_of(vsh_trad_materials_size, "vsh_trad_materials_size", nm);
        materials_.resize((bytes_ + sizeof(vsh_trad_material) - 1) / sizeof(vsh_trad_material));
        check(vsh_trad_materials_build(v.scene.materials.data(), nm, materials_.data(), bytes_),
              "vsh_trad_materials_build", v.label);
    }

    void set_light(const LightSetup &light) override
    {
        check(vsh_trad_shader_init(&shader_, &light.light, VSH_ONE_SIDED, materials_.data(), bytes_, v_.n_materials()),
              "vsh_trad_shader_init", v_.label);
    }
    void shade(uint32_t *rgba) override
    {
        check(vsh_shade_trad_fixed(&shader_, v_.q15_voxels.data(), rgba, v_.voxels()), "vsh_shade_trad_fixed");
    }
    bool nl(std::vector<double> &out) override
    {
        nl_in_batches<vsh_q14>(v_.voxels(), out, [&](size_t first, size_t m, vsh_q14 *batch) {
            check(vsh_shade_nl_trad_fixed(&shader_, v_.q15_voxels.data() + first, batch, m), "vsh_shade_nl_trad_fixed");
        });
        return true;
    }

private:
    const BenchVolume &v_;
    size_t bytes_ = 0;
    std::vector<vsh_trad_material> materials_;
    vsh_trad_shader shader_{};
};

using KernelFn = void (*)(const vsh_shader *, const uint32_t *, uint32_t *, size_t);

// The lookup floor over a LUT shader with its level table: its offsets index row 0 of the material
// table (the material row is left out: that is arithmetic, not a load).
void lookup_floor_kernel(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n)
{
    lookup_floor_pass(in, out, n, s->lut_levels, s->materials);
}

struct TableSpec {
    const char *name;
    vsh_kernel kernel;
    vsh_layout layout;
    KernelFn fn;
    const char *timed;
    bool levels; // lut only: attach the level table (vsh_shader_attach_lut_levels)
};

const TableSpec table_specs[] = {
    {"paper768", VSH_KERNEL_PAPER768, VSH_LAYOUT_PAPER768, vsh_kernel_paper768,
     "packed voxel: F and G lookups in the paper's two 768x256 tables (786,432 B), add, clamp, material-table read", false},
    {"paper128", VSH_KERNEL_PAPER128, VSH_LAYOUT_PAPER128, vsh_kernel_paper128,
     "packed voxel: two lookups in one folded 257x256 table (131,584 B), add, clamp, material-table read", false},
    {"quarter", VSH_KERNEL_QUARTER, VSH_LAYOUT_QUARTER, vsh_kernel_quarter,
     "packed voxel: two lookups in one 129x129 quarter table (33,282 B) with sign folding, add, clamp, material-table read", false},
    {"lut", VSH_KERNEL_LUT, lut_source_layout, vsh_kernel_lut,
     "packed voxel: one lookup in the per-light 65,536-entry N.L LUT (131,072 B), material-table read", false},
    {"lut_levels", VSH_KERNEL_LUT, lut_source_layout, vsh_kernel_lut,
     "packed voxel: one lookup in the per-light level table (131,072 B, rebuilt with the LUT), material-table read",
     true},
    // The reference loops (VSH_OPT_TUNED off), beside the tuned ones above: same bits.
    {"paper768_ref", VSH_KERNEL_PAPER768, VSH_LAYOUT_PAPER768, vsh_kernel_paper768_ref,
     "reference loop of paper768", false},
    {"paper128_ref", VSH_KERNEL_PAPER128, VSH_LAYOUT_PAPER128, vsh_kernel_paper128_ref,
     "reference loop of paper128", false},
    {"quarter_ref", VSH_KERNEL_QUARTER, VSH_LAYOUT_QUARTER, vsh_kernel_quarter_ref, "reference loop of quarter", false},
    {"lut_ref", VSH_KERNEL_LUT, lut_source_layout, vsh_kernel_lut_ref, "reference loop of lut", false},
};

#if defined(VSHI_HAVE_LUT_X86)
// The LUT kernel's x86-64 SIMD loops (src/host/kernel_lut_x86.c), beside the scalar ones: same bits.
const TableSpec sse2_specs[] = {
    {"lut_sse2", VSH_KERNEL_LUT, lut_source_layout, vshi_kernel_lut_sse2,
     "lut, 4 voxels per step: index arithmetic in SSE2, the LUT and material loads scalar (pextrw / pinsrw, movd)",
     false},
    {"lut_levels_sse2", VSH_KERNEL_LUT, lut_source_layout, vshi_kernel_lut_sse2,
     "lut_levels, 4 voxels per step: index arithmetic in SSE2, the level and material loads scalar", true},
};
const TableSpec avx2_specs[] = {
    {"lut_avx2", VSH_KERNEL_LUT, lut_source_layout, vshi_kernel_lut_avx2,
     "lut, 8 voxels per step in AVX2: LUT entries and material words by vpgatherdd", false},
    {"lut_levels_avx2", VSH_KERNEL_LUT, lut_source_layout, vshi_kernel_lut_avx2,
     "lut_levels, 8 voxels per step in AVX2: level entries and material words by vpgatherdd", true},
};
// The pick between them (vshi_kernel_lut_x86: SSE2, what measured fastest), as vsh_kernel_lut calls it when no
// level table is attached (with one, vsh_kernel_lut is the portable tuned loop: the `lut_levels` method above).
const TableSpec pick_specs[] = {
    {"lut_x86", VSH_KERNEL_LUT, lut_source_layout, vshi_kernel_lut_x86, "lut through the x86 pick (SSE2)", false},
};
#endif

const TableSpec lookup_floor_spec = {
    "lookup_floor", VSH_KERNEL_LUT, lut_source_layout, lookup_floor_kernel,
    "loads the packed voxel, its entry of lut_levels' 65,536-entry offset table, the material word at that offset "
    "(row 0), stores it; indexing only, 4 voxels per iteration (the least any table kernel does)",
    true};

Family family_of(const TableSpec &spec)
{
    if (spec.fn == lookup_floor_kernel)
        return Family::lookup_floor;
    return spec.kernel == VSH_KERNEL_LUT ? Family::per_light : Family::table;
}

class TableMethod final : public Method {
public:
    TableMethod(const BenchVolume &v, const LayoutTables &tables, const TableSpec &spec)
        : Method(spec.name, family_of(spec), spec.timed),
          v_(v), fn_(spec.fn)
    {
        vsh_shader_config config{};
        config.kernel = spec.kernel;
        config.layout = spec.layout;
        config.tables = tables.data(spec.layout);
        config.table_bytes = tables.bytes(spec.layout);
        if (spec.kernel == VSH_KERNEL_LUT) {
            lut_.assign(VSH_LUT_ENTRIES, 0);
            config.lut = lut_.data();
            config.lut_bytes = VSH_LUT_BYTES;
        }
        config.materials = v.material_table.data();
        config.material_bytes = v.material_table.size() * sizeof(uint32_t);
        config.n_materials = v.n_materials();
        config.sides = VSH_ONE_SIDED;
        check(vsh_shader_init(&shader_, &config), "vsh_shader_init", v.label + " " + spec.name);
        if (spec.levels) {
            levels_.assign(VSH_LUT_ENTRIES, 0);
            check(vsh_shader_attach_lut_levels(&shader_, levels_.data(), VSH_LUT_LEVELS_BYTES),
                  "vsh_shader_attach_lut_levels", v.label + " " + spec.name);
        }
    }

    void set_light(const LightSetup &light) override
    {
        check(vsh_shader_set_light(&shader_, light.light), "vsh_shader_set_light", name());
    }
    void shade(uint32_t *rgba) override { fn_(&shader_, v_.packed.data(), rgba, v_.voxels()); }
    bool nl(std::vector<double> &out) override
    {
        if (family() == Family::lookup_floor)
            return false; // shades nothing
        nl_in_batches<vsh_q14>(v_.voxels(), out, [&](size_t first, size_t m, vsh_q14 *batch) {
            check(vsh_shade_nl(&shader_, v_.packed.data() + first, batch, m), "vsh_shade_nl", name());
        });
        return true;
    }

private:
    const BenchVolume &v_;
    KernelFn fn_;
    std::vector<vsh_q14> lut_;
    std::vector<uint16_t> levels_;
    vsh_shader shader_{};
};

} // namespace

std::vector<std::unique_ptr<Method>> make_volshade_methods(const BenchVolume &volume, const LayoutTables &tables)
{
    std::vector<std::unique_ptr<Method>> out;
    out.push_back(std::make_unique<FloorMethod>(volume));
    out.push_back(std::make_unique<TableMethod>(volume, tables, lookup_floor_spec));
    out.push_back(std::make_unique<TradFloatMethod>(volume));
    out.push_back(std::make_unique<TradFixedMethod>(volume));
    for (const TableSpec &spec : table_specs)
        out.push_back(std::make_unique<TableMethod>(volume, tables, spec));
#if defined(VSHI_HAVE_LUT_X86)
    for (const TableSpec &spec : sse2_specs)
        out.push_back(std::make_unique<TableMethod>(volume, tables, spec));
    if (vshi_lut_x86_has_avx2()) // a CPU without AVX2 runs no AVX2 method (the report then has no such row)
        for (const TableSpec &spec : avx2_specs)
            out.push_back(std::make_unique<TableMethod>(volume, tables, spec));
    for (const TableSpec &spec : pick_specs)
        out.push_back(std::make_unique<TableMethod>(volume, tables, spec));
#endif
    return out;
}

} // namespace vsh::bench
