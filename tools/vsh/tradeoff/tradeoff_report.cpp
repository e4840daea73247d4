// tradeoff_report.cpp - the trade-off's text table, JSON and plot from the measured figures.
#include "tradeoff/tradeoff_report.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "base/error.hpp"
#include "base/text_table.hpp"
#include "image/plot.hpp"

namespace vsh {
namespace {

std::string cell(double v, int decimals)
{
    if (std::isnan(v))
        return "-";
    if (std::isinf(v))
        return "inf";
    return fixed(v, decimals);
}

nlohmann::json number(double v)
{
    if (std::isnan(v) || std::isinf(v))
        return nullptr;
    return v;
}

std::string bytes_text(uint64_t b)
{
    std::string s = std::to_string(b), out;
    for (size_t i = 0; i < s.size(); ++i) {
        if (i && (s.size() - i) % 3 == 0)
            out += ',';
        out += s[i];
    }
    return out;
}

// Table-size classes of the plot's markers.
struct SizeClass {
    const char *label;
    uint64_t max_bytes;
    Rgb color;
};
const SizeClass size_classes[] = {
    {"no table", 0, {0.1f, 0.1f, 0.1f}},
    {"table <= 16 KiB", 16384, {0.0f, 0.6f, 0.3f}},
    {"16-64 KiB (fits the R3000 cache)", 65536, {0.1f, 0.45f, 0.85f}},
    {"64-512 KiB", 524288, {0.95f, 0.6f, 0.0f}},
    {"over 512 KiB", ~uint64_t{0}, {0.85f, 0.15f, 0.15f}},
};
const SizeClass &size_class(uint64_t bytes)
{
    for (const SizeClass &c : size_classes)
        if (bytes <= c.max_bytes)
            return c;
    return size_classes[std::size(size_classes) - 1];
}

} // namespace

void print_tradeoff(const TradeoffRun &run, std::ostream &out)
{
    for (size_t v = 0; v < run.volumes.size(); ++v) {
        out << "\n" << run.volumes[v] << ": N.L against float shading of the exact normal; PSNR of the render"
            << " against the float render; R3000 = modelled cycles/voxel (64 KiB direct-mapped data cache, "
            << run.miss_penalty << "-cycle miss); host ns/voxel = thread CPU time, median of the interleaved"
            << " rounds (wall-clock medians in the JSON)\n\n";
        TextTable t({"config", "angle bits", "entry bits", "layout", "table bytes", "RMSE N.L", "max N.L", "PSNR dB",
                     "host ns/voxel", "R3000 core", "misses/voxel", "R3000 cycles", "mults/voxel", "host = qemu",
                     "front R3000", "front host"});
        for (const ConfigResult &r : run.results) {
            const VolumeFigures10 &f = r.volumes[v];
            t.add({r.config.name + (r.config.paper ? " (paper)" : ""),
                   r.config.angle_bits ? std::to_string(r.config.angle_bits) : "-", std::to_string(r.config.entry_bits),
                   r.config.layout, bytes_text(r.table_bytes), cell(f.rmse_nl, 6), cell(f.max_err_nl, 5),
                   cell(f.psnr_db, 2), cell(f.host_ns, 3), cell(f.core_cycles, 1), cell(f.misses_per_voxel, 3),
                   cell(f.r3000_cycles, 1), cell(f.mults_per_voxel, 2),
                   run.target ? (f.target_matches ? "yes" : "NO") : "-", f.pareto_r3000 ? "*" : "",
                   f.pareto_host ? "*" : ""});
        }
        t.print(out);
    }
    if (run.volumes.empty())
        return;
    const size_t h = run.headline;
    for (int which = 0; which < 2; ++which) {
        std::vector<const ConfigResult *> front;
        for (const ConfigResult &r : run.results)
            if (which == 0 ? r.volumes[h].pareto_r3000 : r.volumes[h].pareto_host)
                front.push_back(&r);
        std::sort(front.begin(), front.end(), [&](const ConfigResult *a, const ConfigResult *b) {
            return which == 0 ? a->volumes[h].r3000_cycles < b->volumes[h].r3000_cycles
                              : a->volumes[h].host_ns < b->volumes[h].host_ns;
        });
        out << "\nPareto front on " << run.volumes[h] << ", "
            << (which == 0 ? "modelled R3000 cycles" : "host ns") << " against RMSE N.L:";
        if (front.empty())
            out << " (not measured)";
        for (const ConfigResult *r : front)
            out << " " << r->config.name;
        out << "\n";
        for (const ConfigResult &r : run.results)
            if (r.config.paper)
                out << "the paper's configuration (" << r.config.name << ") is "
                    << ((which == 0 ? r.volumes[h].pareto_r3000 : r.volumes[h].pareto_host) ? "on" : "not on")
                    << " this front\n";
    }
    for (const std::string &n : run.notes)
        out << "note: " << n << "\n";
}

nlohmann::json tradeoff_json(const TradeoffRun &run)
{
    nlohmann::json j;
    j["headline_volume"] = run.volumes.empty() ? "" : run.volumes[run.headline];
    j["volumes"] = run.volumes;
    j["miss_penalty"] = run.miss_penalty;
    j["cache"] = "64 KiB direct-mapped, 4-byte lines, write-through no-allocate";
    j["target"] = run.target;
    j["notes"] = run.notes;
    nlohmann::json configs = nlohmann::json::array();
    for (const ConfigResult &r : run.results) {
        nlohmann::json c;
        c["name"] = r.config.name;
        c["family"] = r.config.family;
        c["angle_bits"] = r.config.angle_bits;
        c["entry_bits"] = r.config.entry_bits;
        c["layout"] = r.config.layout;
        c["table_bytes"] = r.table_bytes;
        c["paper"] = r.config.paper;
        nlohmann::json per = nlohmann::json::array();
        for (const VolumeFigures10 &f : r.volumes) {
            nlohmann::json v;
            v["volume"] = f.volume;
            v["rmse_nl"] = number(f.rmse_nl);
            v["max_err_nl"] = number(f.max_err_nl);
            v["psnr_db"] = number(f.psnr_db);
            v["host_ns_per_voxel"] = number(f.host_ns);
            v["host_ns_min"] = number(f.host_ns_min);
            v["host_ns_max"] = number(f.host_ns_max);
            v["host_wall_ns_per_voxel"] = number(f.host_wall_ns);
            v["r3000_core_cycles_per_voxel"] = number(f.core_cycles);
            v["r3000_misses_per_voxel"] = number(f.misses_per_voxel);
            v["r3000_misses_per_voxel_aligned"] = number(f.misses_aligned);
            v["r3000_cycles_per_voxel"] = number(f.r3000_cycles);
            v["multiplications_per_voxel"] = number(f.mults_per_voxel);
            v["multiplications_source"] = f.mults_source;
            v["host_equals_qemu"] = f.target_matches;
            v["pareto"] = f.pareto_r3000;
            v["pareto_host"] = f.pareto_host;
            per.push_back(v);
        }
        if (!r.volumes.empty()) {
            const nlohmann::json &hv = per[run.headline];
            for (const char *k : {"rmse_nl", "max_err_nl", "psnr_db", "host_ns_per_voxel", "r3000_cycles_per_voxel",
                                  "multiplications_per_voxel", "pareto", "pareto_host"})
                c[k] = hv[k];
        }
        c["per_volume"] = per;
        configs.push_back(c);
    }
    j["configs"] = configs;
    return j;
}

void write_tradeoff_plot(const TradeoffRun &run, const std::string &path)
{
    if (run.volumes.empty())
        throw Error(path, "no volume was measured");
    const size_t h = run.headline;
    PlotSpec spec;
    spec.title = "What accuracy costs: RMSE of N.L against time per voxel, " + run.volumes[h]
               + " (one point per configuration; dashed: the Pareto front)";
    spec.x_label = "RMSE of N.L against float shading of the exact normal (log scale)";
    spec.y_label = "time per voxel";
    spec.log2_x = true;
    double lo = 1e300, hi = 0.0;
    bool any_zero = false;
    for (const ConfigResult &r : run.results) {
        if (r.volumes[h].rmse_nl > 0.0) {
            lo = std::min(lo, r.volumes[h].rmse_nl);
            hi = std::max(hi, r.volumes[h].rmse_nl);
        } else {
            any_zero = true;
        }
    }
    if (hi <= 0.0) {
        lo = 1e-4;
        hi = 1e-1;
    }
    // An error of exactly 0 (a float baseline that matches the reference) is drawn at a tenth of
    // the smallest error and labelled "0"; without one, no such tick (it would crowd a decade's).
    const double zero_at = lo / 10.0;
    const double first_decade = std::pow(10.0, std::floor(std::log10(any_zero ? zero_at : lo)));
    for (double d = first_decade; d <= hi * 10.0; d *= 10.0) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%g", d);
        spec.x_ticks.push_back({d, buf});
    }
    if (any_zero)
        spec.x_ticks.push_back({zero_at, "0 (float)"});
    spec.columns = 2;
    for (int which = 0; which < 2; ++which) {
        PlotPanel panel;
        panel.title = which == 0 ? "modelled R3000 cycles per voxel (64 KiB direct-mapped cache)"
                                 : "host ns per voxel (thread CPU time, median of interleaved runs)";
        std::vector<std::pair<double, double>> front;
        for (const ConfigResult &r : run.results) {
            const VolumeFigures10 &f = r.volumes[h];
            const double y = which == 0 ? f.r3000_cycles : f.host_ns;
            if (std::isnan(y))
                continue;
            const double x = f.rmse_nl > 0.0 ? f.rmse_nl : zero_at;
            const SizeClass &sc = size_class(r.table_bytes);
            PlotSeries s;
            s.label = sc.label;
            s.color = sc.color;
            s.points = {{x, y}};
            panel.series.push_back(s);
            if (r.config.paper) { // a ring around the paper's choice
                PlotSeries ring;
                ring.label = "the paper's 8+8 bits, 16-bit entries, paper768 (ringed)";
                ring.color = {0.5f, 0.0f, 0.6f};
                const double dx = std::pow(2.0, 0.12), dy = y * 0.04 + 0.02;
                ring.points = {{x / dx, y}, {x, y + dy}, {x * dx, y}, {x, y - dy}, {x / dx, y}};
                panel.series.push_back(ring);
            }
            if (which == 0 ? f.pareto_r3000 : f.pareto_host)
                front.push_back({x, y});
        }
        std::sort(front.begin(), front.end());
        PlotSeries fs;
        fs.label = "Pareto front";
        fs.color = {0.3f, 0.3f, 0.3f};
        fs.dashed = true;
        for (const auto &p : front)
            fs.points.push_back({p.first, p.second});
        if (!fs.points.empty())
            panel.series.push_back(fs);
        spec.panels.push_back(panel);
    }
    std::string note = "Fronts on " + run.volumes[h] + " - R3000:";
    for (int which = 0; which < 2; ++which) {
        if (which == 1)
            note += "; host:";
        for (const ConfigResult &r : run.results)
            if (which == 0 ? r.volumes[h].pareto_r3000 : r.volumes[h].pareto_host)
                note += " " + r.config.name;
    }
    note += ".  Markers: table bytes the kernel reads (LUT: one light's).";
    spec.footnote = note;
    write_plot_png(path, spec);
}

} // namespace vsh
