// cacheprof_report.cpp - cache list, averaging over lights, the text tables, the JSON document and the misses-per-voxel plot.
#include "cachesim/cacheprof_report.hpp"

#include <algorithm>
#include <map>
#include <tuple>

#include "base/text_table.hpp"
#include "image/plot.hpp"

namespace vsh {
namespace {

CacheConfig cache(uint32_t kib, uint32_t line, uint32_t ways, WritePolicy policy)
{
    CacheConfig c;
    c.size_bytes = kib * 1024;
    c.line_bytes = line;
    c.ways = ways;
    c.policy = policy;
    return c;
}

bool is_r3000_style(const CacheConfig &c)
{
    return c.ways == 1 && c.policy == WritePolicy::write_through_no_allocate;
}

std::string kib(uint64_t bytes) { return std::to_string(bytes / 1024) + "K"; }

const char *const region_columns[] = {"voxels", "tables/LUT", "materials", "output"};

// Per-voxel misses of the four columns: voxels, tables + LUT, materials, output.
std::array<double, 4> split(const ProfileSummary &s)
{
    const auto &m = s.region_misses;
    return {m[index_of(Region::voxels)], m[index_of(Region::tables)] + m[index_of(Region::lut)],
            m[index_of(Region::materials)], m[index_of(Region::output)]};
}

const ProfileSummary *find(const std::vector<ProfileSummary> &summary, const std::string &volume, const std::string &layout,
                           Placement placement, const std::string &cache_label)
{
    for (const ProfileSummary &s : summary)
        if (s.volume == volume && s.layout == layout && s.placement == placement && s.cache.label() == cache_label)
            return &s;
    return nullptr;
}

std::vector<Placement> placements_in(const std::vector<ProfileSummary> &summary)
{
    std::vector<Placement> out;
    for (const ProfileSummary &s : summary)
        if (std::find(out.begin(), out.end(), s.placement) == out.end())
            out.push_back(s.placement);
    return out;
}

template <class T, class Key>
std::vector<T> distinct(const std::vector<ProfileSummary> &summary, Key key)
{
    std::vector<T> out;
    for (const ProfileSummary &s : summary) {
        T v = key(s);
        if (std::find(out.begin(), out.end(), v) == out.end())
            out.push_back(v);
    }
    return out;
}

std::vector<CacheConfig> caches_in(const std::vector<ProfileSummary> &summary)
{
    std::vector<CacheConfig> out;
    std::vector<std::string> labels;
    for (const ProfileSummary &s : summary)
        if (std::find(labels.begin(), labels.end(), s.cache.label()) == labels.end()) {
            labels.push_back(s.cache.label());
            out.push_back(s.cache);
        }
    return out;
}

std::string range_text(const ProfileSummary &s)
{
    return fixed(s.min_misses, 3) + "-" + fixed(s.max_misses, 3);
}

nlohmann::json region_json(const std::array<double, region_count> &m)
{
    nlohmann::json j;
    for (size_t r = 0; r < region_count; ++r)
        if (static_cast<Region>(r) != Region::other)
            j[region_name(static_cast<Region>(r))] = m[r];
    return j;
}

nlohmann::json cache_json(const CacheConfig &c)
{
    return {{"cache", c.label()},         {"cache_bytes", c.size_bytes}, {"line_bytes", c.line_bytes},
            {"assoc", c.ways},            {"write_policy", write_policy_name(c.policy)},
            {"family", cache_family(c)}};
}

} // namespace

std::vector<CacheConfig> cacheprof_caches()
{
    std::vector<CacheConfig> out;
    for (uint32_t line : {4u, 16u})
        for (uint32_t k : {16u, 32u, 64u, 128u, 256u})
            out.push_back(cache(k, line, 1, WritePolicy::write_through_no_allocate));
    out.push_back(cache(32, 64, 8, WritePolicy::write_back_allocate));
    return out;
}

std::string cache_family(const CacheConfig &c) { return is_r3000_style(c) ? "R3000-style" : "modern L1"; }

std::vector<ProfileSummary> summarize(const std::vector<ProfileRow> &rows)
{
    std::vector<ProfileSummary> out;
    std::map<std::tuple<std::string, std::string, int, std::string>, size_t> at;
    for (const ProfileRow &r : rows) {
        const auto key = std::make_tuple(r.volume, r.layout, int(r.placement), r.cache.label());
        auto it = at.find(key);
        if (it == at.end()) {
            ProfileSummary s;
            s.volume = r.volume;
            s.layout = r.layout;
            s.placement = r.placement;
            s.cache = r.cache;
            s.arena = r.arena;
            s.table_bytes = r.table_bytes;
            s.material_bytes = r.material_bytes;
            s.voxel_bytes = r.voxel_bytes;
            s.voxels = r.voxels;
            s.min_misses = 1e300;
            s.max_misses = -1e300;
            it = at.emplace(key, out.size()).first;
            out.push_back(s);
        }
        ProfileSummary &s = out[it->second];
        const double mpv = r.misses_per_voxel();
        ++s.lights;
        s.lines_touched += double(r.lines_touched);
        s.accesses += r.per_voxel(r.accesses());
        s.misses += mpv;
        s.min_misses = std::min(s.min_misses, mpv);
        s.max_misses = std::max(s.max_misses, mpv);
        s.miss_rate += r.miss_rate();
        s.write_arounds += r.per_voxel(r.write_arounds());
        s.writebacks += r.per_voxel(r.writebacks());
        for (size_t k = 0; k < region_count; ++k)
            s.region_misses[k] += r.per_voxel(r.regions[k].fills);
    }
    for (ProfileSummary &s : out) {
        const double n = double(s.lights);
        s.lines_touched /= n;
        s.accesses /= n;
        s.misses /= n;
        s.miss_rate /= n;
        s.write_arounds /= n;
        s.writebacks /= n;
        for (double &m : s.region_misses)
            m /= n;
    }
    return out;
}

void print_report(std::ostream &out, const ReportContext &ctx, const std::vector<ProfileSummary> &summary)
{
    const CycleModel &m = ctx.model;
    const auto layouts = distinct<std::string>(summary, [](const ProfileSummary &s) { return s.layout; });
    const auto placements = placements_in(summary);
    const auto caches = caches_in(summary);
    const size_t lights = ctx.light_lines.size();
    const bool sweep = lights > 1;

    out << "vsh cacheprof: each kernel's exact load/store stream (the traced builds of volshade/tracemem.h) "
           "through simulated data caches\n";
    out << "lighting: " << ctx.sides << "; " << lights << (sweep ? " lights (figures are means over them):\n" : " light:\n");
    for (const std::string &l : ctx.light_lines)
        out << "   " << l << "\n";
    out << "miss = a line fill (a load miss; with write-allocate also a store miss), what stalls an in-order CPU; "
           "stores that miss a no-allocate cache go to memory through the write buffer and are counted apart "
           "(write-around), never as misses\n";
    out << "cycles/voxel = base + misses/voxel x the fill penalty: " << fixed(m.miss_penalty, 1)
        << " cycles for a 4 B line (miss penalty), " << fixed(m.fill_penalty(16), 1) << " for a 16 B block refill ("
        << fixed(m.refill_word, 1) << " per further word); base cycles/voxel "
           "(MIPS I, all hits):";
    for (const std::string &l : layouts)
        out << " " << l << " " << fixed(m.base_of(l), 1);
    out << "\nper cache: lines touched = distinct lines of the tables/LUT and material table the kernel read; "
           "misses/voxel split by region: voxels | tables/LUT | materials | output; miss rate = misses / accesses";
    out << "\ncold caches at the start of each run; the LUT's per-light rebuild and instruction fetch are not "
           "simulated; placements: naive = regions back to back, aligned = tables resident, streams coloured "
           "into the sets the tables do not use\n\n";

    for (const VolumeSample *vs : ctx.samples) {
        out << "== " << vs->name << ": " << vs->dims << ", " << vs->voxels() << " voxels shaded per light ("
            << vs->sampling() << ")\n";

        // Overview: misses/voxel by cache.
        std::vector<std::string> head{"misses/voxel"};
        for (const CacheConfig &c : caches)
            head.push_back(is_r3000_style(c) ? kib(c.size_bytes) + "/" + std::to_string(c.line_bytes) + "B"
                                             : kib(c.size_bytes) + " " + std::to_string(c.ways) + "w/"
                                                   + std::to_string(c.line_bytes) + "B wb");
        TextTable overview(head);
        for (const std::string &l : layouts)
            for (Placement p : placements) {
                std::vector<std::string> row{l + (placements.size() > 1 ? std::string(" ") + placement_name(p) : "")};
                for (const CacheConfig &c : caches) {
                    const ProfileSummary *s = find(summary, vs->name, l, p, c.label());
                    row.push_back(s ? fixed(s->misses, 3) : "-");
                }
                overview.add(row);
            }
        out << "   misses per voxel by cache (direct-mapped write-through no-allocate unless marked; "
               "size/line):\n";
        overview.print(out);
        out << "\n";

        for (const CacheConfig &c : caches) {
            out << "-- " << vs->name << ", " << c.describe() << " (" << cache_family(c) << ")\n";
            std::vector<std::string> h{"layout", "placement", "table B", "material B", "lines touched", "accesses/voxel",
                                       "misses/voxel"};
            if (sweep)
                h.push_back("range over lights");
            for (const char *rc : region_columns)
                h.push_back(rc);
            for (const char *x : {"miss rate", "write-around/voxel", "write-backs/voxel", "cycles/voxel"})
                h.push_back(x);
            TextTable t(h);
            std::string squeezed;
            for (const std::string &l : layouts)
                for (Placement p : placements) {
                    const ProfileSummary *s = find(summary, vs->name, l, p, c.label());
                    if (!s)
                        continue;
                    std::vector<std::string> row{l, placement_name(p), std::to_string(s->table_bytes),
                                                 std::to_string(s->material_bytes), fixed(s->lines_touched, 0),
                                                 fixed(s->accesses, 2), fixed(s->misses, 3)};
                    if (sweep)
                        row.push_back(range_text(*s));
                    for (double v : split(*s))
                        row.push_back(fixed(v, 3));
                    row.push_back(fixed(100.0 * s->miss_rate, 2) + "%");
                    row.push_back(fixed(s->write_arounds, 3));
                    row.push_back(fixed(s->writebacks, 3));
                    row.push_back(fixed(s->cycles(m), 1));
                    t.add(row);
                    if (p == Placement::aligned && !s->fits() && squeezed.find(l) == std::string::npos)
                        squeezed += (squeezed.empty() ? "" : ", ") + l;
                }
            t.print(out);
            if (!squeezed.empty())
                out << "   (aligned: " << squeezed << " do not fit, so the streams only get the last "
                    << (c.way_bytes() >= 4096 ? "1 KiB" : std::to_string(c.way_bytes() / 4) + " B")
                    << " of each way)\n";
            out << "\n";
        }

        // The cache budget: the typical R3000 data cache.
        CacheConfig budget;
        budget.size_bytes = 65536;
        budget.line_bytes = 4;
        budget.ways = 1;
        budget.policy = WritePolicy::write_through_no_allocate;
        std::vector<std::string> bh{"layout", "table B", "+ material B", "fits 64 KiB"};
        for (Placement p : placements) {
            bh.push_back(std::string("misses/voxel ") + placement_name(p));
            bh.push_back(std::string("cycles/voxel ") + placement_name(p));
        }
        TextTable bt(bh);
        bool any = false;
        for (const std::string &l : layouts) {
            std::vector<std::string> row;
            for (Placement p : placements) {
                const ProfileSummary *s = find(summary, vs->name, l, p, budget.label());
                if (!s)
                    break;
                if (row.empty())
                    row = {l, std::to_string(s->table_bytes), std::to_string(s->material_bytes), s->fits() ? "yes" : "no"};
                row.push_back(fixed(s->misses, 3));
                row.push_back(fixed(s->cycles(m), 1));
            }
            if (row.size() == bh.size()) {
                bt.add(row);
                any = true;
            }
        }
        if (any) {
            out << "-- " << vs->name << ": cache budget, " << budget.describe() << " (the typical R3000 D-cache), "
                << "miss penalty " << fixed(m.miss_penalty, 1) << " cycles\n";
            bt.print(out);
            // The paper's 128 KiB layout against the one that fits: where fewer misses pay for more instructions.
            for (Placement p : placements) {
                const ProfileSummary *q = find(summary, vs->name, "quarter", p, budget.label());
                const ProfileSummary *t = find(summary, vs->name, "paper128", p, budget.label());
                if (!q || !t)
                    continue;
                const double fewer = t->misses - q->misses, extra = m.base_of("quarter") - m.base_of("paper128");
                out << "   " << placement_name(p) << ": quarter has " << fixed(fewer, 3) << " fewer misses/voxel than paper128";
                if (fewer > 0.0 && extra > 0.0)
                    out << " and " << fixed(extra, 1) << " more base cycles: it is faster above a miss penalty of "
                        << fixed(extra / fewer, 1) << " cycles";
                out << "\n";
            }
            out << "\n";
        }
    }
    out.flush();
}

nlohmann::json report_json(const ReportContext &ctx, const std::vector<ProfileRow> &rows,
                           const std::vector<ProfileSummary> &summary, const nlohmann::json &lights)
{
    const CycleModel &m = ctx.model;
    nlohmann::json doc;
    doc["tool"] = "vsh cacheprof";
    doc["sides"] = ctx.sides;
    doc["miss_penalty"] = m.miss_penalty;
    doc["refill_word"] = m.refill_word;
    doc["base_cycles"] = m.base;
    doc["definitions"] = {
        {"misses_per_voxel", "line fills per voxel: load misses, plus store misses where the cache allocates on write"},
        {"miss_rate", "misses / accesses"},
        {"write_arounds_per_voxel", "stores that missed a no-allocate cache (to memory via the write buffer, no stall)"},
        {"cycles_per_voxel", "base_cycles + misses_per_voxel * (miss_penalty + (line_bytes / 4 - 1) * refill_word)"},
        {"lines_touched", "distinct lines of the tables, LUT and material table touched, at the cache's line size"},
        {"placement", "naive: regions back to back; aligned: tables resident at a way boundary, streams coloured into "
                      "the sets the tables do not use"}};
    doc["lights"] = lights;
    nlohmann::json vols = nlohmann::json::array();
    for (const VolumeSample *v : ctx.samples)
        vols.push_back({{"name", v->name}, {"dims", v->dims}, {"volume_voxels", v->volume_voxels},
                        {"voxels_shaded", v->voxels()}, {"sampling", v->sampling()}});
    doc["volumes"] = vols;
    nlohmann::json caches = nlohmann::json::array();
    for (const CacheConfig &c : caches_in(summary))
        caches.push_back(cache_json(c));
    doc["caches"] = caches;

    nlohmann::json results = nlohmann::json::array();
    for (const ProfileRow &r : rows) {
        nlohmann::json j = cache_json(r.cache);
        std::array<double, region_count> by_region{};
        for (size_t k = 0; k < region_count; ++k)
            by_region[k] = r.per_voxel(r.regions[k].fills);
        j.update({{"volume", r.volume},
                  {"light", r.light_index},
                  {"layout", r.layout},
                  {"placement", placement_name(r.placement)},
                  {"arena", r.arena},
                  {"table_bytes", r.table_bytes},
                  {"material_bytes", r.material_bytes},
                  {"voxel_bytes", r.voxel_bytes},
                  {"fits_in_cache", r.table_bytes + r.material_bytes <= r.cache.size_bytes},
                  {"voxels", r.voxels},
                  {"lines_touched", r.lines_touched},
                  {"accesses_per_voxel", r.per_voxel(r.accesses())},
                  {"misses_per_voxel", r.misses_per_voxel()},
                  {"misses_per_voxel_by_region", region_json(by_region)},
                  {"miss_rate", r.miss_rate()},
                  {"write_arounds_per_voxel", r.per_voxel(r.write_arounds())},
                  {"writebacks_per_voxel", r.per_voxel(r.writebacks())},
                  {"base_cycles", m.base_of(r.layout)},
                  {"cycles_per_voxel", r.cycles_per_voxel(m)}});
        results.push_back(j);
    }
    doc["results"] = results;

    nlohmann::json sums = nlohmann::json::array();
    for (const ProfileSummary &s : summary) {
        nlohmann::json j = cache_json(s.cache);
        j.update({{"volume", s.volume},
                  {"layout", s.layout},
                  {"placement", placement_name(s.placement)},
                  {"lights", s.lights},
                  {"table_bytes", s.table_bytes},
                  {"material_bytes", s.material_bytes},
                  {"fits_in_cache", s.fits()},
                  {"lines_touched", s.lines_touched},
                  {"accesses_per_voxel", s.accesses},
                  {"misses_per_voxel", s.misses},
                  {"misses_per_voxel_min", s.min_misses},
                  {"misses_per_voxel_max", s.max_misses},
                  {"misses_per_voxel_by_region", region_json(s.region_misses)},
                  {"miss_rate", s.miss_rate},
                  {"write_arounds_per_voxel", s.write_arounds},
                  {"writebacks_per_voxel", s.writebacks},
                  {"cycles_per_voxel", s.cycles(m)}});
        sums.push_back(j);
    }
    doc["summary"] = sums;
    return doc;
}

void write_cacheprof_plot(const std::string &path, const ReportContext &ctx, const std::vector<ProfileSummary> &summary)
{
    static const std::map<std::string, Rgb> colors = {
        {"paper768", {0.12f, 0.47f, 0.71f}}, {"paper128", {1.00f, 0.50f, 0.05f}},   {"quarter", {0.17f, 0.63f, 0.17f}},
        {"lut", {0.84f, 0.15f, 0.16f}},      {"trad_fixed", {0.58f, 0.40f, 0.74f}}, {"trad_float", {0.55f, 0.34f, 0.29f}},
        {"lut_levels", {0.89f, 0.47f, 0.76f}}};
    const auto layouts = distinct<std::string>(summary, [](const ProfileSummary &s) { return s.layout; });
    const auto placements = placements_in(summary);
    std::vector<uint32_t> lines;
    std::vector<uint32_t> sizes;
    for (const ProfileSummary &s : summary)
        if (is_r3000_style(s.cache)) {
            if (std::find(lines.begin(), lines.end(), s.cache.line_bytes) == lines.end())
                lines.push_back(s.cache.line_bytes);
            if (std::find(sizes.begin(), sizes.end(), s.cache.size_bytes) == sizes.end())
                sizes.push_back(s.cache.size_bytes);
        }
    std::sort(sizes.begin(), sizes.end());

    PlotSpec spec;
    spec.title = "Data-cache misses per voxel against cache size (direct-mapped, write-through, no write-allocate)";
    spec.x_label = "cache size (log2 scale)";
    spec.y_label = "misses per voxel";
    spec.log2_x = true;
    for (uint32_t s : sizes)
        spec.x_ticks.push_back({double(s), s >= 1024 ? std::to_string(s / 1024) + " KiB" : std::to_string(s) + " B"});
    spec.columns = int(std::max<size_t>(1, ctx.samples.size()));
    for (uint32_t line : lines)
        for (const VolumeSample *vs : ctx.samples) {
            PlotPanel panel;
            panel.title = vs->name + ", " + std::to_string(line) + "-byte lines";
            for (const std::string &l : layouts)
                for (Placement p : placements) {
                    PlotSeries series;
                    series.label = l;
                    series.dashed = p == Placement::aligned;
                    const auto c = colors.find(l);
                    series.color = c != colors.end() ? c->second : Rgb{0.3f, 0.3f, 0.3f};
                    for (const ProfileSummary &s : summary)
                        if (s.volume == vs->name && s.layout == l && s.placement == p && is_r3000_style(s.cache)
                            && s.cache.line_bytes == line)
                            series.points.push_back({double(s.cache.size_bytes), s.misses});
                    std::sort(series.points.begin(), series.points.end());
                    if (!series.points.empty())
                        panel.series.push_back(series);
                }
            spec.panels.push_back(panel);
        }
    for (const std::string &l : layouts) {
        const auto c = colors.find(l);
        spec.legend.push_back({l, c != colors.end() ? c->second : Rgb{0.3f, 0.3f, 0.3f}, false});
    }
    const Rgb gray{0.45f, 0.45f, 0.45f};
    for (Placement p : placements)
        spec.legend.push_back({std::string(placement_name(p)) + " placement", gray, p == Placement::aligned});
    std::string note = "Each kernel's exact traced load/store stream, cold cache; miss = line fill (stores are written "
                       "around, never counted as misses). ";
    if (ctx.light_lines.size() > 1) {
        note += "Mean over " + std::to_string(ctx.light_lines.size()) + " lights.";
    } else if (!ctx.light_lines.empty()) {
        const std::string &l = ctx.light_lines[0];
        const size_t colon = l.find(": ");
        note += "Light " + (colon == std::string::npos ? l : l.substr(colon + 2)) + ".";
    }
    note += "\nSampling:";
    for (const VolumeSample *vs : ctx.samples)
        note += " " + vs->name + " " + vs->sampling() + ";";
    note += " naive = regions back to back, aligned = tables resident, streams coloured away from them.";
    spec.footnote = note;
    write_plot_png(path, spec);
}

} // namespace vsh
