// analysis.cpp - floor fractions, the light-move model, the crossover volume size and the targets.
#include "analysis.hpp"

#include <cmath>
#include <cstdio>

#include "base/text_table.hpp"

namespace vsh::bench {
namespace {

const KernelRow *find_kernel(const Analysis &a, const std::string &volume, const std::string &name)
{
    for (const KernelRow &k : a.kernels)
        if (k.volume == volume && k.name == name)
            return &k;
    return nullptr;
}

const MoveRow *find_move(const Analysis &a, const std::string &volume, const std::string &name)
{
    for (const MoveRow &m : a.moves)
        if (m.volume == volume && m.name == name)
            return &m;
    return nullptr;
}

bool is_volshade_table(const std::string &name)
{
    return name == "paper768" || name == "paper128" || name == "quarter" || name == "lut" || name == "lut_levels";
}

// The fastest row of a volume among those `pick` accepts.
const KernelRow *fastest(const Analysis &a, const std::string &volume, bool (*pick)(const KernelRow &))
{
    const KernelRow *best = nullptr;
    for (const KernelRow &k : a.kernels)
        if (k.volume == volume && pick(k) && (!best || k.shade.per_voxel.median < best->shade.per_voxel.median))
            best = &k;
    return best;
}

std::string with_si(double voxels)
{
    char buf[64];
    if (voxels >= 1e9)
        std::snprintf(buf, sizeof buf, "%.2f G", voxels / 1e9);
    else if (voxels >= 1e6)
        std::snprintf(buf, sizeof buf, "%.2f M", voxels / 1e6);
    else if (voxels >= 1e3)
        std::snprintf(buf, sizeof buf, "%.1f k", voxels / 1e3);
    else
        std::snprintf(buf, sizeof buf, "%.0f ", voxels);
    return buf;
}

Crossover crossover(const std::string &volume, size_t voxels, const KernelRow &per_light, const MoveRow &per_light_move,
                    const KernelRow &never, const MoveRow &never_move)
{
    Crossover c;
    c.volume = volume;
    c.per_light = per_light.name;
    c.never = never.name;
    c.volume_voxels = voxels;
    c.rebuild_s = per_light_move.one_move.seconds.median - never_move.one_move.seconds.median;
    c.per_light_ns = per_light.shade.per_voxel.median;
    c.never_ns = never.shade.per_voxel.median;
    const double saved_ns = c.never_ns - c.per_light_ns; // what the per-light table saves per voxel
    char buf[400];
    if (saved_ns > 0 && c.rebuild_s > 0) {
        c.exists = true;
        c.n_star = c.rebuild_s * 1e9 / saved_ns;
        c.side = std::cbrt(c.n_star);
        const bool rebuild_wins_here = double(voxels) > c.n_star;
        std::snprintf(buf, sizeof buf,
                      "%s saves %.3f ns/voxel over %s but costs %.1f us per light move: it wins above N* = %svoxels "
                      "(a %.0f^3 cube); at this volume's %s voxels %s wins",
                      c.per_light.c_str(), saved_ns, c.never.c_str(), c.rebuild_s * 1e6, with_si(c.n_star).c_str(),
                      c.side, with_si(double(voxels)).c_str(), rebuild_wins_here ? c.per_light.c_str() : c.never.c_str());
    } else if (saved_ns <= 0) {
        std::snprintf(buf, sizeof buf,
                      "%s is not faster per voxel than %s (%.3f vs %.3f ns/voxel): never rebuilding wins at every "
                      "volume size, no crossover",
                      c.per_light.c_str(), c.never.c_str(), c.per_light_ns, c.never_ns);
    } else {
        std::snprintf(buf, sizeof buf, "%s's light move measured no dearer than %s's: %s wins at every size",
                      c.per_light.c_str(), c.never.c_str(), c.per_light.c_str());
    }
    c.verdict = buf;
    return c;
}

} // namespace

const char *family_name(Family f)
{
    switch (f) {
    case Family::floor: return "floor";
    case Family::lookup_floor: return "lookup floor";
    case Family::traditional: return "traditional";
    case Family::table: return "table (never rebuilt)";
    case Family::per_light: return "per-light table (rebuilt per move)";
    }
    return "?";
}

Analysis analyse(const std::vector<VolumeInputs> &volumes, const Collector &collector)
{
    Analysis a;
    for (const VolumeInputs &in : volumes) {
        const BenchVolume &v = *in.run->volume;
        VolumeSummary s;
        s.label = v.label;
        s.source = v.source;
        s.dims = v.scene.volume.dims_string();
        s.aspect = v.scene.volume.aspect_string();
        s.voxels = v.voxels();
        s.nonzero = v.reference.nonzero_count;
        s.quantization_rmse = v.quantization_nl.rmse;
        s.quantization_max = v.quantization_nl.max;
        s.volpack = in.volpack;
        s.notes = in.accuracy->notes;
        a.volumes.push_back(s);

        double floor_ns = 0, lookup_floor_ns = 0;
        for (const auto &m : in.run->methods) {
            const Measured *shade = collector.find(shade_name(v.label, m->name()));
            if (!shade)
                continue;
            KernelRow k;
            k.volume = v.label;
            k.name = m->name();
            k.family = family_name(m->family());
            k.timed = m->timed();
            k.shade = *shade;
            const auto acc = in.accuracy->by_method.find(m->name());
            if (acc != in.accuracy->by_method.end())
                k.accuracy = acc->second;
            if (m->family() == Family::floor)
                floor_ns = shade->per_voxel.median;
            if (m->family() == Family::lookup_floor)
                lookup_floor_ns = shade->per_voxel.median;
            a.kernels.push_back(k);

            const Measured *scenario = collector.find(move_name(v.label, m->name()));
            const Measured *one = collector.find(set_light_name(v.label, m->name()));
            if (scenario && one) {
                MoveRow r;
                r.volume = v.label;
                r.name = m->name();
                r.family = k.family;
                r.scenario = *scenario;
                r.one_move = *one;
                r.rebuilds = m->family() == Family::per_light ? light_moves : 0;
                r.model_s = light_moves * (one->seconds.median + double(v.voxels()) * shade->per_voxel.median * 1e-9);
                a.moves.push_back(r);
            }
        }
        for (KernelRow &k : a.kernels) {
            if (k.volume != v.label || k.shade.per_voxel.median <= 0)
                continue;
            if (floor_ns > 0)
                k.fraction_of_floor = floor_ns / k.shade.per_voxel.median;
            if (lookup_floor_ns > 0)
                k.fraction_of_lookup_floor = lookup_floor_ns / k.shade.per_voxel.median;
        }

        // Crossovers: each per-light method against the fastest never-rebuilt table kernel.
        const KernelRow *never = fastest(a, v.label, [](const KernelRow &k) {
            return k.name == "paper768" || k.name == "paper128" || k.name == "quarter";
        });
        const MoveRow *never_move = never ? find_move(a, v.label, never->name) : nullptr;
        for (const char *p : {"lut", "lut_levels", "volpack", "volpack_1mat"}) {
            const KernelRow *pk = find_kernel(a, v.label, p);
            const MoveRow *pm = find_move(a, v.label, p);
            if (never && never_move && pk && pm)
                a.crossovers.push_back(crossover(v.label, v.voxels(), *pk, *pm, *never, *never_move));
        }

        // Targets: judged on the fastest volshade kernel; the fastest never-rebuilt one is shown beside it.
        const KernelRow *best = fastest(a, v.label, [](const KernelRow &k) { return is_volshade_table(k.name); });
        const KernelRow *vp = find_kernel(a, v.label, "volpack");
        const KernelRow *vp1 = find_kernel(a, v.label, "volpack_1mat");
        auto beside = [&](const std::string &what) {
            return never && best && never != best ? " (fastest never-rebuilt kernel, " + never->name + ": " + what + ")"
                                                  : std::string();
        };
        if (best) {
            Target t;
            t.name = v.label + ": best volshade kernel at >= 50% of the floor's throughput";
            t.met = best->fraction_of_floor >= 0.5;
            t.measured = best->name + " at " + fixed(100.0 * best->fraction_of_floor, 1) + "% (" +
                         fixed(best->shade.per_voxel.median, 3) + " vs floor " + fixed(floor_ns, 3) + " ns/voxel)";
            if (never)
                t.measured += beside(fixed(100.0 * never->fraction_of_floor, 1) + "%");
            a.targets.push_back(t);

            if (lookup_floor_ns > 0) {
                Target l;
                l.name = v.label + ": best volshade kernel at >= 80% of the lookup floor's throughput (issue 19)";
                l.met = best->fraction_of_lookup_floor >= 0.8;
                l.measured = best->name + " at " + fixed(100.0 * best->fraction_of_lookup_floor, 1) + "% (" +
                             fixed(best->shade.per_voxel.median, 3) + " vs lookup floor " + fixed(lookup_floor_ns, 3) +
                             " ns/voxel)";
                if (never)
                    l.measured += beside(fixed(100.0 * never->fraction_of_lookup_floor, 1) + "%");
                a.targets.push_back(l);
            }
        }
        if (best && vp) {
            Target t;
            t.name = v.label + ": best volshade kernel within 1.5x of VolPack's per-voxel lookup time";
            const double r = best->shade.per_voxel.median / vp->shade.per_voxel.median;
            t.met = r <= 1.5;
            t.measured = best->name + " " + fixed(best->shade.per_voxel.median, 3) + " ns vs volpack " +
                         fixed(vp->shade.per_voxel.median, 3) + " ns/voxel: " + fixed(r, 2) + "x";
            if (never)
                t.measured += beside(fixed(never->shade.per_voxel.median / vp->shade.per_voxel.median, 2) + "x");
            if (vp1) {
                const double r1 = best->shade.per_voxel.median / vp1->shade.per_voxel.median;
                t.measured += "; against VolPack's 1-material lower bound " + fixed(vp1->shade.per_voxel.median, 3) +
                              " ns: " + fixed(r1, 2) + "x (" + (r1 <= 1.5 ? "also within" : "not within") + " 1.5x)";
            }
            a.targets.push_back(t);

            Target acc;
            acc.name = v.label + ": best volshade kernel at least 3x more accurate than VolPack (RMS of max(0, N.L))";
            const double ours = best->accuracy.nl.rmse, theirs = in.volpack.nl.rmse;
            acc.met = ours > 0 && theirs / ours >= 3.0;
            acc.measured = best->name + " " + fixed(ours, 5) + " vs VolPack 13-bit " + fixed(theirs, 5) + ": " +
                           fixed(ours > 0 ? theirs / ours : 0.0, 2) + "x (every table kernel has the same N.L bits)";
            a.targets.push_back(acc);
        }
        const MoveRow *vpm = find_move(a, v.label, "volpack");
        if (vpm) {
            Target t;
            t.name = v.label + ": light move (36 moves, rebuilds included): every table kernel faster in total than VolPack";
            t.met = true;
            std::string m;
            for (const char *k : {"paper768", "paper128", "quarter"}) {
                const MoveRow *r = find_move(a, v.label, k);
                if (!r)
                    continue;
                const Spread &a_s = r->scenario.seconds, &b_s = vpm->scenario.seconds;
                const bool faster = a_s.median < b_s.median;
                const bool overlap = a_s.min <= b_s.max && b_s.min <= a_s.max;
                t.met = t.met && faster;
                m += std::string(m.empty() ? "" : ", ") + k + " " + fixed(a_s.median * 1e3, 1) + " ms" +
                     (overlap ? " (min-max overlaps VolPack's)" : "");
            }
            t.measured = m + " vs volpack " + fixed(vpm->scenario.seconds.median * 1e3, 1) + " ms";
            t.informative = !in.is_head;
            a.targets.push_back(t);
        }
    }
    return a;
}

} // namespace vsh::bench
