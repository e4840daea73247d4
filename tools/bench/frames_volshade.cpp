// frames_volshade.cpp - volshade set up for the frame benchmark: classification table, run-length volume, plan or shader.
#include "frames_volshade.hpp"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

#include "base/error.hpp"
#include "base/fixed_point.hpp"
#include "base/thread_clock.hpp"
#include "frames_volpack.hpp"
#include "progress_line.hpp"

namespace vsh::bench {
namespace {


// A voxel VolPack keeps (its opacity reaches VP_MIN_VOXEL_OPACITY) is kept here, nothing else.
bool volpack_keeps(const FrameVolume &v, uint32_t m, uint32_t g) { return v.opacity(m, g) >= frames_min_opacity; }

double thread_ms()
{
    return 1e3 * thread_cpu_seconds();
}

// Wraps a span function: passes every call on and records it, so the frame's shading can be
// replayed alone afterwards (same voxels, same counts).
// Each call's voxels are copied: the renderer hands over its own workspace, which the next
// slice overwrites.
struct SpanRecorder {
    vsh_rle_span_fn inner;
    void *ctx;
    std::vector<std::vector<uint32_t>> calls;
};

vsh_status record_span(void *ctx, uint32_t k, const uint32_t *voxels, uint32_t *rgba, size_t n)
{
    SpanRecorder *r = static_cast<SpanRecorder *>(ctx);
    r->calls.emplace_back(voxels, voxels + n);
    return r->inner(r->ctx, k, voxels, rgba, n);
}

} // namespace

VolshadeFrames::VolshadeFrames(const FrameVolume &v, FrameShading shading, const LayoutTables &tables,
                               const std::vector<FrameCamera> &cameras, uint32_t copies)
    : v_(v), shading_(shading)
{
    tables_ = tables.data(VSH_LAYOUT_PAPER128);
    table_bytes_ = tables.bytes(VSH_LAYOUT_PAPER128);
    opacity_.assign(256 * 256, 0);
    if (shading == FrameShading::plan) {
        // material = value; opacity table = the plan's alpha where VolPack keeps the voxel, else 0.
        words_ = v.packed;
        for (uint32_t m = 0; m < 256; ++m)
            for (uint32_t g = 0; g < 256; ++g)
                if (volpack_keeps(v, m, g)) {
                    const uint8_t a = v.plan_alpha(m, g);
                    if (a == 0)
                        throw Error(v.label, "plan alpha 0 for a kept voxel (material " + std::to_string(m) + ")");
                    opacity_[m * 256 + g] = a;
                }
        build_plan_scene();
    } else {
        // material = the classified opacity (0 for every voxel VolPack drops); the table keeps material > 0.
        words_.resize(v.packed.size());
        for (size_t i = 0; i < v.packed.size(); ++i) {
            const uint32_t w = v.packed[i], m = vsh_voxel_material(w), g = vsh_voxel_magnitude(w);
            const uint32_t a = volpack_keeps(v, m, g) ? v.plan_alpha(m, g) : 0u;
            words_[i] = (w & 0x00FFFFFFu) | a << VSH_VOXEL_MATERIAL_SHIFT;
        }
        for (uint32_t m = 1; m < 256; ++m)
            std::memset(&opacity_[m * 256], int(m), 256);
        build_table_shader(tables);
    }

    const Volume &vol = v.volume;
    copies_ = copies != 0u ? copies : copies_for(cameras);
    progress_line(v.label + " (" + name() + "): vsh_rle_measure + vsh_rle_build (the copies the cameras use)");
    size_t all = 0;
    check(vsh_rle_measure(words_.data(), words_.size(), vol.nx, vol.ny, vol.nz, opacity_.data(), 256, VSH_RLE_ALL,
                          &all),
          "vsh_rle_measure", v.label);
    all_copies_bytes_ = all;
    const auto t0 = std::chrono::steady_clock::now();
    size_t bytes = 0;
    check(vsh_rle_measure(words_.data(), words_.size(), vol.nx, vol.ny, vol.nz, opacity_.data(), 256, copies_,
                          &bytes),
          "vsh_rle_measure", v.label);
    rle_memory_.assign((bytes + 3) / 4, 0);
    check(vsh_rle_build(&rle_, words_.data(), words_.size(), vol.nx, vol.ny, vol.nz, opacity_.data(), 256,
                        copies_, rle_memory_.data(), rle_memory_.size() * 4),
          "vsh_rle_build", v.label);
    build_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    image_.assign(size_t(v.width) * v.height * 3, 0);
}

void VolshadeFrames::build_plan_scene()
{
    plan_materials_.resize(256);
    for (uint32_t m = 0; m < 256; ++m) {
        vsh_scene_material &s = plan_materials_[m];
        std::memset(&s, 0, sizeof s);
        s.ka = to_uq15(frame_ka);
        s.kd = to_uq15(frame_kd);
        s.ks = 0;
        s.shininess = 1;
        s.r = frame_colour[0];
        s.g = frame_colour[1];
        s.b = frame_colour[2];
        s.a = v_.value_alpha(m);
        s.mag_lo = uint8_t(v_.ramps.grad_lo);
        s.mag_hi = uint8_t(v_.ramps.grad_hi);
    }
    plan_light_.colour[0] = plan_light_.colour[1] = plan_light_.colour[2] = VSH_UQ15_ONE;
    plan_light_.intensity = VSH_UQ15_ONE;
    plan_light_.dir[2] = 1;
    std::memset(&scene_, 0, sizeof scene_);
    scene_.layout = VSH_LAYOUT_PAPER128;
    scene_.tables = tables_;
    scene_.table_bytes = table_bytes_;
    scene_.lights = &plan_light_;
    scene_.n_lights = 1;
    scene_.materials = plan_materials_.data();
    scene_.n_materials = 256;
    scene_.view[2] = 1;
    scene_.ambient = VSH_UQ15_ONE;
    scene_.sides = VSH_ONE_SIDED;
    scene_.effects = VSH_EFFECT_DIFFUSE | VSH_EFFECT_OPACITY;
    scene_.depth_front = scene_.depth_back = VSH_UQ15_ONE;
    size_t bytes = 0;
    if (vsh_plan_workspace_size(&scene_, &bytes) != VSH_OK)
        throw Error(v_.label, "vsh_plan_workspace_size refused the frame scene");
    plan_workspace_.assign((bytes + 3) / 4, 0);
    check(vsh_plan_build(&plan_, &scene_, plan_workspace_.data(), plan_workspace_.size() * 4), "vsh_plan_build",
          v_.label);
    // The plan's own opacity rule must be the ramp product this benchmark gave VolPack.
    if (plan_.opacity == nullptr)
        throw Error(v_.label, "the frame plan has no opacity table");
    for (uint32_t m = 0; m < 256; ++m)
        for (uint32_t g = 0; g < 256; ++g)
            if (plan_.opacity[m * 256 + g] != v_.plan_alpha(m, g))
                throw Error(v_.label, "plan opacity differs from the benchmark's ramp at material " +
                                          std::to_string(m) + ", code " + std::to_string(g));
}

void VolshadeFrames::build_table_shader(const LayoutTables &tables)
{
    std::vector<vsh_material> m(256);
    for (uint32_t i = 0; i < 256; ++i) {
        m[i].ka = to_uq15(frame_ka);
        m[i].kd = to_uq15(frame_kd);
        m[i].r = frame_colour[0];
        m[i].g = frame_colour[1];
        m[i].b = frame_colour[2];
        m[i].a = uint8_t(i);
    }
    const size_t bytes = vsh::size_of(vsh_material_table_size, "vsh_material_table_size", 256);
    material_table_.assign((bytes + 3) / 4, 0);
    check(vsh_material_table_build(m.data(), 256, material_table_.data(), bytes), "vsh_material_table_build",
          v_.label);
    vsh_shader_config c{};
    c.kernel = VSH_KERNEL_PAPER128;
    c.layout = VSH_LAYOUT_PAPER128;
    c.tables = tables.data(VSH_LAYOUT_PAPER128);
    c.table_bytes = tables.bytes(VSH_LAYOUT_PAPER128);
    c.materials = material_table_.data();
    c.material_bytes = bytes;
    c.n_materials = 256;
    c.sides = VSH_ONE_SIDED;
    check(vsh_shader_init(&shader_, &c), "vsh_shader_init", v_.label);
}

vsh_render_params VolshadeFrames::params_for(const FrameCamera &c) const
{
    const Volume &vol = v_.volume;
    vsh_render_params p{};
    p.nx = vol.nx;
    p.ny = vol.ny;
    p.nz = vol.nz;
    const std::array<uint16_t, 3> spacing = render_spacing(vol.aspect, v_.label);
    for (int a = 0; a < 3; ++a) {
        p.spacing[a] = spacing[size_t(a)];
        p.dir[a] = c.dir[size_t(a)];
        p.up[a] = c.up[size_t(a)];
    }
    p.width = v_.width;
    p.height = v_.height;
    p.ert_threshold = VSH_RENDER_ERT_DEFAULT;
    return p;
}

uint32_t VolshadeFrames::copies_for(const std::vector<FrameCamera> &cameras) const
{
    uint32_t copies = 0;
    for (const FrameCamera &c : cameras) {
        const vsh_render_params p = params_for(c);
        vsh_render_view view{};
        check(vsh_render_view_init(&view, &p), "vsh_render_view_init", v_.label);
        // the copy the renderer reads for the view's axis when every copy is there (rle.h)
        uint32_t copy = 0;
        check(vsh_rle_copy_for_axis(view.axis, VSH_RLE_ALL, &copy), "vsh_rle_copy_for_axis", v_.label);
        copies |= copy;
    }
    return copies;
}

void VolshadeFrames::set_camera(const FrameCamera &c)
{
    const vsh_render_params p = params_for(c);
    check(vsh_render_view_init(&view_, &p), "vsh_render_view_init", v_.label);
    size_t bytes = 0, full = 0;
    check(vsh_render_rle_workspace_size(&view_, &bytes), "vsh_render_rle_workspace_size", v_.label);
    check(vsh_render_workspace_size(&view_, &full), "vsh_render_workspace_size", v_.label);
    bytes = std::max(bytes, full); // vsh_render_warp (split()) checks the full path's size
    if (workspace_.size() * 4 < bytes)
        workspace_.assign((bytes + 3) / 4, 0);
}

void VolshadeFrames::set_light(const LightSetup &l)
{
    if (shading_ == FrameShading::plan) {
        plan_light_.dir[0] = l.integer[0];
        plan_light_.dir[1] = l.integer[1];
        plan_light_.dir[2] = l.integer[2];
        check(vsh_plan_build(&plan_, &scene_, plan_workspace_.data(), plan_workspace_.size() * 4), "vsh_plan_build",
              v_.label);
    } else {
        check(vsh_shader_set_light(&shader_, l.light), "vsh_shader_set_light", v_.label);
    }
}

void VolshadeFrames::render()
{
    vsh_rle_span_fn span = shading_ == FrameShading::plan ? vsh_rle_span_plan : vsh_rle_span_shader;
    void *ctx = shading_ == FrameShading::plan ? static_cast<void *>(&plan_) : static_cast<void *>(&shader_);
    check(vsh_render_rle(&view_, &rle_, span, ctx, workspace_.data(), workspace_.size() * 4, image_.data(),
                         image_.size(), &stats_),
          "vsh_render_rle", v_.label);
}

FrameSplit VolshadeFrames::split()
{
    vsh_rle_span_fn span = shading_ == FrameShading::plan ? vsh_rle_span_plan : vsh_rle_span_shader;
    void *ctx = shading_ == FrameShading::plan ? static_cast<void *>(&plan_) : static_cast<void *>(&shader_);
    FrameSplit s;
    const double t0 = thread_ms();
    check(vsh_render_rle_composite(&view_, &rle_, span, ctx, workspace_.data(), workspace_.size() * 4, nullptr),
          "vsh_render_rle_composite", v_.label);
    const double t1 = thread_ms();
    check(vsh_render_warp(&view_, workspace_.data(), workspace_.size() * 4, image_.data(), image_.size()),
          "vsh_render_warp", v_.label);
    const double t2 = thread_ms();
    s.composite_ms = t1 - t0;
    s.warp_ms = t2 - t1;
    SpanRecorder rec{span, ctx, {}};
    check(vsh_render_rle_composite(&view_, &rle_, record_span, &rec, workspace_.data(), workspace_.size() * 4,
                                   nullptr),
          "vsh_render_rle_composite", v_.label);
    s.span_calls = double(rec.calls.size());
    // The recorded calls again, alone: the best of three replays.
    size_t longest = 0;
    for (const auto &c : rec.calls)
        longest = std::max(longest, c.size());
    std::vector<uint32_t> scratch(longest);
    s.span_ms = 1e30;
    for (int rep = 0; rep < 3; ++rep) {
        const double r0 = thread_ms();
        for (const auto &c : rec.calls)
            check(span(ctx, 0, c.data(), scratch.data(), c.size()), "span function", v_.label);
        s.span_ms = std::min(s.span_ms, thread_ms() - r0);
    }
    // The same voxels in one call: the shading without the per-call cost.
    std::vector<uint32_t> all, out;
    for (const auto &c : rec.calls)
        all.insert(all.end(), c.begin(), c.end());
    out.resize(all.size());
    s.span_bulk_ms = 1e30;
    for (int rep = 0; rep < 3 && !all.empty(); ++rep) {
        const double r0 = thread_ms();
        check(span(ctx, 0, all.data(), out.data(), all.size()), "span function", v_.label);
        s.span_bulk_ms = std::min(s.span_bulk_ms, thread_ms() - r0);
    }
    if (all.empty())
        s.span_bulk_ms = 0;
    return s;
}

RgbImage VolshadeFrames::image() const
{
    RgbImage out(v_.width, v_.height);
    out.rgb = image_;
    return out;
}

} // namespace vsh::bench
