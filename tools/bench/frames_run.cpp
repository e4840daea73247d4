// frames_run.cpp - timing the light orbit and the view orbit of one volume, frame by frame, renderers interleaved.
#include "frames_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>

#include "base/error.hpp"
#include "progress_line.hpp"
#include "base/text_table.hpp"
#include "base/thread_clock.hpp"

namespace vsh::bench {
namespace {

double wall_seconds()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double median_of(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// One renderer's frame: `setup` moves the light or the view, `render` draws.
struct Stage {
    std::function<void(int frame)> setup;
    std::function<void()> render;
    std::vector<double> total, setup_ms, render_ms, wall;
};

void time_frame(Stage &s, int frame)
{
    const double w0 = wall_seconds(), t0 = thread_cpu_seconds();
    s.setup(frame);
    const double t1 = thread_cpu_seconds();
    s.render();
    const double t2 = thread_cpu_seconds(), w1 = wall_seconds();
    s.total.push_back((t2 - t0) * 1e3);
    s.setup_ms.push_back((t1 - t0) * 1e3);
    s.render_ms.push_back((t2 - t1) * 1e3);
    s.wall.push_back((w1 - w0) * 1e3);
}

FrameSplit median_split(const std::vector<FrameSplit> &all)
{
    std::vector<double> c, w, n, sh, b;
    for (const FrameSplit &s : all) {
        b.push_back(s.span_bulk_ms);
        c.push_back(s.composite_ms);
        w.push_back(s.warp_ms);
        n.push_back(s.span_calls);
        sh.push_back(s.span_ms);
    }
    return {median_of(c), median_of(w), median_of(n), median_of(sh), median_of(b)};
}

RendererTimes times_of(const Stage &s)
{
    return {frame_spread(s.total), frame_spread(s.setup_ms), frame_spread(s.render_ms), frame_spread(s.wall)};
}

// Mean absolute difference per channel, and the share of pixels where some channel differs by more than 32.
std::string compare_note(const std::string &what, const RgbImage &a, const RgbImage &b)
{
    double sum = 0;
    size_t far = 0;
    for (size_t p = 0; p < a.rgb.size(); p += 3) {
        int worst = 0;
        for (size_t c = 0; c < 3; ++c) {
            const int d = std::abs(int(a.rgb[p + c]) - int(b.rgb[p + c]));
            sum += d;
            worst = std::max(worst, d);
        }
        far += worst > 32;
    }
    return what + ": mean |volshade - VolPack| " + fixed(sum / double(a.rgb.size()), 2) + " levels, " +
           fixed(100.0 * double(far) / double(a.rgb.size() / 3), 2) + " % of pixels differ by more than 32";
}

} // namespace

// "x+xy+y"-style names of the run copies built (rle.h's flags).
std::string copy_names(uint32_t copies)
{
    std::string out;
    const std::pair<uint32_t, const char *> names[] = {{VSH_RLE_X_RUNS, "x"}, {VSH_RLE_XY_RUNS, "x_by_y"}, {VSH_RLE_Y_RUNS, "y"}};
    for (const auto &n : names)
        if (copies & n.first)
            out += (out.empty() ? "" : "+") + std::string(n.second);
    return out;
}

FrameSpread frame_spread(std::vector<double> ms)
{
    FrameSpread s;
    s.count = ms.size();
    if (ms.empty())
        return s;
    s.min = *std::min_element(ms.begin(), ms.end());
    s.max = *std::max_element(ms.begin(), ms.end());
    s.median = median_of(std::move(ms));
    return s;
}

VolumeFrames run_volume_frames(const FrameVolume &v, const LayoutTables &tables, int rounds, bool two_copies)
{
    VolumeFrames out;
    VolpackFrames vp(v);
    const std::vector<LightSetup> lights = light_orbit(v);
    const std::vector<FrameCamera> cameras = view_orbit(v);
    const FrameCamera still_camera = fixed_camera(v);
    const LightSetup still_light = fixed_light(v);
    std::vector<FrameCamera> every_camera = cameras;
    every_camera.push_back(still_camera);
    const uint32_t copies = two_copies ? VSH_RLE_BOTH : 0u;
    VolshadeFrames plan(v, FrameShading::plan, tables, every_camera, copies),
        table(v, FrameShading::table, tables, every_camera, copies);
    out.volpack_classify_s = vp.classify_seconds();
    out.rle_build_s = table.build_seconds();
    out.volpack_raw_bytes = vp.raw_bytes();
    if (plan.kept() != table.kept() || plan.rle_bytes() != table.rle_bytes())
        throw Error(v.label, "the plan and table classifications keep different voxels");

    constexpr int light_picture = 4, view_picture = 9;

    for (int scenario = 0; scenario < 2; ++scenario) {
        const bool light_orbit = scenario == 0;
        std::vector<vsh_rle_stats> counts(frames_per_orbit);
        Stage s_vp, s_plan, s_table;
        if (light_orbit) {
            vp.set_camera(still_camera);
            plan.set_camera(still_camera);
            table.set_camera(still_camera);
            s_vp.setup = [&](int f) { vp.set_light(lights[size_t(f)]); vp.shade_table(); };
            s_plan.setup = [&](int f) { plan.set_light(lights[size_t(f)]); };
            s_table.setup = [&](int f) { table.set_light(lights[size_t(f)]); };
        } else {
            vp.set_light(still_light);
            plan.set_light(still_light);
            table.set_light(still_light);
            s_vp.setup = [&](int f) { vp.set_camera(cameras[size_t(f)]); vp.shade_table(); };
            s_plan.setup = [&](int f) { plan.set_camera(cameras[size_t(f)]); };
            s_table.setup = [&](int f) { table.set_camera(cameras[size_t(f)]); };
        }
        s_vp.render = [&] { vp.render(); };
        s_plan.render = [&] { plan.render(); };
        s_table.render = [&] { table.render(); };
        Stage *stages[3] = {&s_vp, &s_plan, &s_table};

        progress_line(v.label + ": " + (light_orbit ? "light" : "view") + " orbit, warm-up pass");
        for (int f = 0; f < frames_per_orbit; ++f)
            for (Stage *s : stages) {
                s->setup(f);
                s->render();
            }
        for (Stage *s : stages)
            s->total.clear(), s->setup_ms.clear(), s->render_ms.clear(), s->wall.clear();

        progress_line(v.label + ": " + (light_orbit ? "light" : "view") + " orbit, " + std::to_string(rounds) +
                      " timed passes of 36 frames");
        for (int r = 0; r < rounds; ++r)
            for (int f = 0; f < frames_per_orbit; ++f) {
                const int first = (f + r) % 3;
                for (int i = 0; i < 3; ++i) {
                    Stage &s = *stages[(first + i) % 3];
                    time_frame(s, f);
                    if (&s == &s_table && r == 0)
                        counts[size_t(f)] = table.stats();
                }
                // Same kept voxels and opacities: both shadings must composite the same samples.
                if (plan.stats().samples != table.stats().samples || plan.stats().shaded != table.stats().shaded)
                    throw Error(v.label, "plan and table composited different samples in frame " + std::to_string(f));
                if (r == 0 && f == (light_orbit ? light_picture : view_picture)) {
                    // Re-render this frame for the pictures (outside any timing).
                    for (Stage *s : stages) {
                        s->setup(f);
                        s->render();
                    }
                    if (light_orbit) {
                        out.pictures.push_back(plan.image());
                        out.pictures.push_back(table.image());
                        out.pictures.push_back(vp.image());
                        out.captions.push_back("volshade plan, light " + std::to_string(10 * f) + " deg");
                        out.captions.push_back("volshade table, light " + std::to_string(10 * f) + " deg");
                        out.captions.push_back("VolPack, light " + std::to_string(10 * f) + " deg");
                        out.image_notes.push_back(compare_note("light orbit frame 4, plan", plan.image(), vp.image()));
                        out.image_notes.push_back(compare_note("light orbit frame 4, table", table.image(), vp.image()));
                    } else {
                        out.pictures.push_back(plan.image());
                        out.pictures.push_back(vp.image());
                        out.captions.push_back("volshade plan, view " + std::to_string(10 * f) + " deg");
                        out.captions.push_back("VolPack, view " + std::to_string(10 * f) + " deg");
                        out.image_notes.push_back(compare_note("view orbit frame 9, plan", plan.image(), vp.image()));
                    }
                }
            }

        // Diagnostic pass, untimed in the figures above: where a volshade frame's time goes.
        progress_line(v.label + ": " + (light_orbit ? "light" : "view") + " orbit, composite / warp split");
        std::vector<FrameSplit> plan_splits, table_splits;
        for (int f = 0; f < frames_per_orbit; ++f) {
            s_plan.setup(f);
            plan_splits.push_back(plan.split());
            s_table.setup(f);
            table_splits.push_back(table.split());
        }

        FrameRow row;
        row.plan_split = median_split(plan_splits);
        row.table_split = median_split(table_splits);
        row.volume = v.label;
        row.scenario = light_orbit ? "light_orbit" : "view_orbit";
        row.width = v.width;
        row.height = v.height;
        row.volpack = times_of(s_vp);
        row.plan = times_of(s_plan);
        row.table = times_of(s_table);
        std::vector<double> vis, sh, sa, sk;
        for (const vsh_rle_stats &c : counts) {
            vis.push_back(double(c.visited));
            sh.push_back(double(c.shaded));
            sa.push_back(double(c.samples));
            sk.push_back(double(c.skipped));
        }
        const FrameSpread fv = frame_spread(vis), fs = frame_spread(sh), fa = frame_spread(sa);
        row.visited = fv.median, row.visited_min = fv.min, row.visited_max = fv.max;
        row.shaded = fs.median, row.shaded_min = fs.min, row.shaded_max = fs.max;
        row.samples = fa.median, row.samples_min = fa.min, row.samples_max = fa.max;
        row.skipped = median_of(sk);
        row.rle_bytes = table.rle_bytes();
        row.rle_bytes_all = table.all_copies_bytes();
        row.rle_copies = copy_names(table.copies());
        row.volpack_bytes = vp.classified_bytes();
        row.kept = table.kept();
        row.voxels = v.volume.voxels();
        row.rounds = rounds;
        out.rows.push_back(row);
    }
    return out;
}

} // namespace vsh::bench
