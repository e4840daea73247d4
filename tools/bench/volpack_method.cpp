// volpack_method.cpp - VolPack's 13-bit normal codes of our exact normals, vpShadeTable for our light and materials, its lookup loop.
//
// What is VolPack's and what is ours:
//   - the normal codes are vpNormalIndex() of each voxel's exact unit normal (the same gradients our
//     kernels and the reference use; vpVolumeNormals itself takes 8-bit scalars only, so it cannot
//     read the CT head); vpNormal() decodes them;
//   - the shade table is VolPack's own: vpSetLookupShader + vpSetMaterial + vpSetLight + vpShadeTable
//     on a context that describes this very volume (vpSetVolumeSize, vpSetVoxelSize, vpSetVoxelField,
//     vpSetRawVoxels on the array below);
//   - the per-voxel loop is ours, because VolPack fuses its lookup into the shear-warp compositing
//     loops (vp_compA*.c) and exports none: it does what their lookup step does per voxel (read the
//     normal and weight fields, read shade_table[normal][material][rgb], weight it by
//     weight_table[weight][material] and sum over materials), then writes the RGBA8 word our kernels
//     write, where VolPack would go on to composite the three floats.
//
// One-sided lighting: vpShadeTable picks a voxel's surface side from the sign of N.V, with V the
// viewpoint transformed into object space, and lights the "interior" side with -N.L.  A model
// matrix that translates by (0, 0, 1) makes that object-space viewpoint (0, 0, 0, 1), so N.V = 0
// for every normal, every voxel is on the exterior side and its diffuse term is max(0, N.L): the
// same one-sided rule as ours.  The light is set under the same matrix, so it reaches vpShadeTable
// unchanged.  volpack_accuracy() checks the resulting table against vpNormal decoding.
#include "volpack_method.hpp"

#include <volpack.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "base/error.hpp"

namespace vsh::bench {

// VolPack's voxel for this benchmark: the field layout of its examples, 4 bytes like ours.
struct VpVoxel {
    uint16_t normal;  // 13-bit normal code, 0 .. VP_NORM_MAX (0 and 1: zero gradient)
    uint8_t material; // weight-table index: the voxel's material
    uint8_t opacity;  // the material's alpha, copied to the output word
};
static_assert(sizeof(VpVoxel) == 4, "VpVoxel must be 4 bytes");

namespace {

constexpr int normal_field = 0, weight_field = 1, opacity_field = 2;
constexpr size_t codes = VP_NORM_MAX + 1;

void vp_check(vpResult r, const char *call)
{
    if (r != VP_OK) {
        const char *what = vpGetErrorString(r);
        throw Error(call, std::string("VolPack error ") + std::to_string(r) + ": " + (what ? what : "?"));
    }
}

// One VolPack context; destroyed with vpDestroyContext.
class Context {
public:
    Context() : vpc_(vpCreateContext())
    {
        if (!vpc_)
            throw Error("vpCreateContext", "returned NULL");
    }
    ~Context() { vpDestroyContext(vpc_); }
    Context(const Context &) = delete;
    Context &operator=(const Context &) = delete;
    vpContext *get() const { return vpc_; }

private:
    vpContext *vpc_;
};

} // namespace

class VolpackVolume {
public:
    explicit VolpackVolume(const BenchVolume &v) : v_(v)
    {
        const size_t n = v.voxels();
        voxels_.resize(n);
        for (size_t i = 0; i < n; ++i) {
            const vsh_float_voxel &f = v.float_voxels[i];
            VpVoxel &out = voxels_[i];
            out.material = v.reference.material[i];
            out.opacity = v.scene.materials[out.material].a;
            out.normal = 0;
            if (v.reference.nonzero[i])
                out.normal = static_cast<uint16_t>(vpNormalIndex(f.n[0], f.n[1], f.n[2]));
        }
        directions_[0] = directions_[1] = {0.0, 0.0, 0.0};
        for (size_t c = 2; c < codes; ++c)
            vp_check(vpNormal(static_cast<int>(c), &directions_[c][0], &directions_[c][1], &directions_[c][2]),
                     "vpNormal");
    }

    const BenchVolume &volume() const { return v_; }
    const std::vector<VpVoxel> &voxels() const { return voxels_; }
    const std::array<double, 3> &direction(size_t code) const { return directions_[code]; }

    // A context describing this volume with a lookup shader of `m` materials and `channels` colours.
    void describe(vpContext *vpc, int m, int channels, float *table, float *weights) const
    {
        const Volume &vol = v_.scene.volume;
        const int stride = static_cast<int>(sizeof(VpVoxel));
        vp_check(vpSetVolumeSize(vpc, int(vol.nx), int(vol.ny), int(vol.nz)), "vpSetVolumeSize");
        vp_check(vpSetVoxelSize(vpc, stride, 3, 2, 1), "vpSetVoxelSize");
        vp_check(vpSetVoxelField(vpc, normal_field, 2, int(offsetof(VpVoxel, normal)), VP_NORM_MAX), "vpSetVoxelField");
        vp_check(vpSetVoxelField(vpc, weight_field, 1, int(offsetof(VpVoxel, material)), std::max(m - 1, 0)),
                 "vpSetVoxelField");
        vp_check(vpSetVoxelField(vpc, opacity_field, 1, int(offsetof(VpVoxel, opacity)), 255), "vpSetVoxelField");
        vp_check(vpSetRawVoxels(vpc, const_cast<VpVoxel *>(voxels_.data()), int(voxels_.size() * sizeof(VpVoxel)),
                                stride, stride * int(vol.nx), stride * int(vol.nx) * int(vol.ny)),
                 "vpSetRawVoxels");
        vp_check(vpSetLookupShader(vpc, channels, m, normal_field, table,
                                   int(codes * size_t(m) * size_t(channels) * sizeof(float)), weight_field,
                                   m > 1 ? weights : nullptr, m > 1 ? int(size_t(m) * size_t(m) * sizeof(float)) : 0),
                 "vpSetLookupShader");
        // The model matrix that puts the object-space viewpoint at the origin (see the top of this file).
        vp_check(vpCurrentMatrix(vpc, VP_MODEL), "vpCurrentMatrix");
        vp_check(vpIdentityMatrix(vpc), "vpIdentityMatrix");
        vp_check(vpTranslate(vpc, 0.0, 0.0, 1.0), "vpTranslate");
    }

private:
    const BenchVolume &v_;
    std::vector<VpVoxel> voxels_;
    std::array<std::array<double, 3>, codes> directions_{};
};

namespace {

inline uint32_t to_u8(float x) { return static_cast<uint32_t>(x + 0.5f); }

// The lookup with several materials, as VolPack's MULTIPLE_MATERIALS compositing does it.
void lookup_materials(const VpVoxel *vox, size_t n, const float *table, const float *weights, int m_count,
                      uint32_t *out)
{
    const size_t row = 3 * size_t(m_count);
    for (size_t i = 0; i < n; ++i) {
        const VpVoxel v = vox[i];
        const float *c = table + v.normal * row;
        const float *w = weights + v.material * size_t(m_count);
        float r = 0.0f, g = 0.0f, b = 0.0f;
        for (int m = 0; m < m_count; ++m, c += 3) {
            r += c[0] * w[m];
            g += c[1] * w[m];
            b += c[2] * w[m];
        }
        out[i] = to_u8(r) | to_u8(g) << 8 | to_u8(b) << 16 | uint32_t(v.opacity) << 24;
    }
}

// VolPack's single-material RGB lookup: three floats per normal code, no weights.
void lookup_single(const VpVoxel *vox, size_t n, const float *table, uint32_t *out)
{
    for (size_t i = 0; i < n; ++i) {
        const VpVoxel v = vox[i];
        const float *c = table + v.normal * size_t(3);
        out[i] = to_u8(c[0]) | to_u8(c[1]) << 8 | to_u8(c[2]) << 16 | uint32_t(v.opacity) << 24;
    }
}

// VolPack coefficients are 0..1 and scaled by 255 inside: ambient Ka*colour/255 and diffuse
// Kd*colour/255 per channel make a table entry Ka*colour + Kd*colour*max(0, N.L), our material model.
void set_material(vpContext *vpc, int index, const vsh_material &m)
{
    const double ka = m.ka / double(VSH_UQ15_ONE), kd = m.kd / double(VSH_UQ15_ONE);
    const double r = m.r / 255.0, g = m.g / 255.0, b = m.b / 255.0;
    const int id = VP_MATERIAL0 + index;
    vp_check(vpSetMaterial(vpc, id, VP_AMBIENT, VP_BOTH_SIDES, ka * r, ka * g, ka * b), "vpSetMaterial");
    vp_check(vpSetMaterial(vpc, id, VP_DIFFUSE, VP_BOTH_SIDES, kd * r, kd * g, kd * b), "vpSetMaterial");
    vp_check(vpSetMaterial(vpc, id, VP_SPECULAR, VP_BOTH_SIDES, 0.0, 0.0, 0.0), "vpSetMaterial");
}

void vp_move_light(vpContext *vpc, const LightSetup &light)
{
    vp_check(vpSetLight(vpc, VP_LIGHT0, VP_DIRECTION, light.grid.x, light.grid.y, light.grid.z), "vpSetLight");
    vp_check(vpShadeTable(vpc), "vpShadeTable");
}

class VolpackMethod final : public Method {
public:
    VolpackMethod(std::shared_ptr<VolpackVolume> vp, bool single)
        : Method(single ? "volpack_1mat" : "volpack", Family::per_light,
                 single ? "4-byte VolPack voxel: 3 floats of shade_table[normal] (its 1-material path), round to RGBA8"
                        : "4-byte VolPack voxel: M x 3 floats of shade_table[normal][m] times weight_table[material][m], "
                          "summed (its multi-material path), round to RGBA8"),
          vp_(std::move(vp)), single_(single)
    {
        const BenchVolume &v = vp_->volume();
        m_count_ = single ? 1 : static_cast<int>(v.n_materials());
        if (m_count_ >= VP_MAX_MATERIAL)
            throw Error("volpack", "VolPack takes at most " + std::to_string(VP_MAX_MATERIAL - 1) + " materials, the "
                                       + v.label + " scene has " + std::to_string(m_count_));
        table_.assign(codes * size_t(m_count_) * 3, 0.0f);
        if (!single) {
            weights_.assign(size_t(m_count_) * size_t(m_count_), 0.0f);
            for (int m = 0; m < m_count_; ++m)
                weights_[size_t(m) * size_t(m_count_) + size_t(m)] = 1.0f;
        }
        vp_->describe(ctx_.get(), m_count_, 3, table_.data(), weights_.data());
        if (single) {
            set_material(ctx_.get(), 0, v.scene.materials.back());
        } else {
            for (int m = 0; m < m_count_; ++m)
                set_material(ctx_.get(), m, v.scene.materials[size_t(m)]);
        }
    }

    void set_light(const LightSetup &light) override
    {
        vp_move_light(ctx_.get(), light);
        light_ = light; // for nl(); an 80-byte copy beside vpShadeTable
    }
    void shade(uint32_t *rgba) override
    {
        const std::vector<VpVoxel> &vox = vp_->voxels();
        if (single_)
            lookup_single(vox.data(), vox.size(), table_.data(), rgba);
        else
            lookup_materials(vox.data(), vox.size(), table_.data(), weights_.data(), m_count_, rgba);
    }
    bool nl(std::vector<double> &out) override
    {
        // VolPack's N.L of each voxel's code at the light last set, from a gray probe table.
        const std::vector<VpVoxel> &vox = vp_->voxels();
        const std::vector<float> probe = probe_table(*vp_, light_);
        out.resize(vox.size());
        for (size_t i = 0; i < vox.size(); ++i)
            out[i] = probe[vox[i].normal] / 255.0;
        return true;
    }

    // A gray, one-material table with ambient 0 and diffuse 1: entry = 255 max(0, N.L) per code.
    static std::vector<float> probe_table(const VolpackVolume &vp, const LightSetup &light)
    {
        Context ctx;
        std::vector<float> table(codes, 0.0f);
        vp.describe(ctx.get(), 1, 1, table.data(), nullptr);
        vp_check(vpSetMaterial(ctx.get(), VP_MATERIAL0, VP_AMBIENT, VP_BOTH_SIDES, 0.0, 0.0, 0.0), "vpSetMaterial");
        vp_check(vpSetMaterial(ctx.get(), VP_MATERIAL0, VP_DIFFUSE, VP_BOTH_SIDES, 1.0, 1.0, 1.0), "vpSetMaterial");
        vp_check(vpSetMaterial(ctx.get(), VP_MATERIAL0, VP_SPECULAR, VP_BOTH_SIDES, 0.0, 0.0, 0.0), "vpSetMaterial");
        vp_check(vpEnable(ctx.get(), VP_CLAMP_SHADE_TABLE, 0), "vpEnable");
        vp_move_light(ctx.get(), light);
        return table;
    }

private:
    std::shared_ptr<VolpackVolume> vp_;
    bool single_;
    int m_count_ = 1;
    Context ctx_;
    std::vector<float> table_, weights_;
    LightSetup light_{};
};

} // namespace

std::shared_ptr<VolpackVolume> make_volpack_volume(const BenchVolume &volume)
{
    return std::make_shared<VolpackVolume>(volume);
}

std::unique_ptr<Method> make_volpack_method(const std::shared_ptr<VolpackVolume> &vp, bool single_material)
{
    return std::make_unique<VolpackMethod>(vp, single_material);
}

VolpackAccuracy volpack_accuracy(const VolpackVolume &vp, const LightSetup &light)
{
    VolpackAccuracy a;
    const std::vector<float> probe = VolpackMethod::probe_table(vp, light);
    for (size_t c = 2; c < codes; ++c) {
        const auto &d = vp.direction(c);
        const double decoded = std::max(0.0, d[0] * light.grid.x + d[1] * light.grid.y + d[2] * light.grid.z);
        a.table_vs_decode = std::max(a.table_vs_decode, std::fabs(probe[c] / 255.0 - decoded));
    }
    const BenchVolume &v = vp.volume();
    const std::vector<VpVoxel> &vox = vp.voxels();
    std::vector<double> nl(vox.size(), 0.0);
    std::vector<uint8_t> used(codes, 0);
    for (size_t i = 0; i < vox.size(); ++i) {
        nl[i] = probe[vox[i].normal] / 255.0;
        if (v.reference.nonzero[i])
            used[vox[i].normal] = 1;
    }
    a.nl = nl_errors(nl, v.reference.exact.nl, v.reference.nonzero);
    a.codes_used = static_cast<size_t>(std::count(used.begin(), used.end(), uint8_t{1}));
    return a;
}

std::string volpack_setup_note()
{
    return "VolPack voxel {uint16 normal (vpNormalIndex of the exact unit normal), uint8 material, uint8 opacity}; "
           "shade table float[7924][materials][3] from vpShadeTable (model matrix translate(0,0,1): object-space "
           "viewpoint at the origin, so every normal is lit one-sided, max(0, N.L), like ours)";
}

} // namespace vsh::bench
