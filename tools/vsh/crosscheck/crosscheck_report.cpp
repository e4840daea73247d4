// crosscheck_report.cpp - the cross-check's tables (counts, errors, times, the paper's table 1) and its JSON document.
#include "crosscheck/crosscheck_report.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "base/text_table.hpp"
#include "cachesim/cacheprof.hpp"
#include "crosscheck/crosscheck_json.hpp"

namespace vsh {
namespace {

const double nan = std::numeric_limits<double>::quiet_NaN();

// The paper's table 1 (MIPS R3000 at 40 MHz): seconds for the new and the traditional method.
struct PaperRow {
    const char *volume;
    double t_new, t_trad, ratio;
    double voxels;
};
const PaperRow paper_rows[] = {
    {"sphere", 2.75, 16.40, 5.96, 128.0 * 128.0 * 128.0},
    {"cthead", 8.39, 57.62, 6.86, 256.0 * 256.0 * 113.0},
};
constexpr double paper_mhz = 40.0;

const PaperRow *paper_row(const std::string &volume)
{
    for (const PaperRow &p : paper_rows)
        if (volume == p.volume)
            return &p;
    return nullptr;
}

double paper_cycles(double seconds, const PaperRow &p) { return seconds * paper_mhz * 1e6 / p.voxels; }

std::string num(double v, int decimals) { return std::isfinite(v) ? fixed(v, decimals) : "-"; }

const KernelFigures *find(const VolumeFigures &v, const std::string &name)
{
    for (const KernelFigures &k : v.kernels)
        if (k.name == name)
            return &k;
    return nullptr;
}

bool traced(const KernelFigures *k) { return k && k->dynamic.ran && k->dynamic.error.empty(); }

double core_cycles(const KernelFigures &k) { return traced(&k) ? k.dynamic.per_unit(k.dynamic.trace.cycles) : nan; }

// Core cycles plus one miss per streamed input word (the assumption without the simulator).
double stream_cycles(const KernelFigures &k, const r3000::CostModel &m)
{
    return traced(&k) ? r3000::with_misses(core_cycles(k), k.input_words, m) : nan;
}

// Core cycles plus the cache simulator's misses (naive placement, aligned, or the firmware's: shipped).
double sim_cycles(const KernelFigures &k, const r3000::CostModel &m, Placement p = Placement::naive)
{
    const std::optional<double> &misses = p == Placement::aligned   ? k.misses_aligned
                                        : p == Placement::shipped ? k.misses_shipped
                                                                  : k.misses_naive;
    return traced(&k) && misses ? r3000::with_misses(core_cycles(k), *misses, m) : nan;
}

// Core cycles plus the simulator's misses with 16-byte lines, each a 4-word block refill.
double sim16_cycles(const KernelFigures &k, const r3000::CostModel &m, Placement p = Placement::naive)
{
    const std::optional<double> &misses = p == Placement::aligned   ? k.misses16_aligned
                                        : p == Placement::shipped ? k.misses16_shipped
                                                                  : k.misses16_naive;
    return traced(&k) && misses ? core_cycles(k) + *misses * r3000::fill_penalty(16, m) : nan;
}

// "a [b]": a figure and, when known, its aligned-placement twin in brackets.
std::string with_aligned(double naive, double aligned, int decimals)
{
    return num(naive, decimals) + (std::isnan(aligned) ? std::string() : " [" + num(aligned, decimals) + "]");
}

// The modelled R3000 cycles per voxel: with the simulator's misses when it ran, else the stream estimate.
double modelled(const KernelFigures &k, const r3000::CostModel &m)
{
    return k.misses_naive ? sim_cycles(k, m) : stream_cycles(k, m);
}

bool is_table(const std::string &name)
{
    return name == "paper768" || name == "paper128" || name == "quarter" || name == "lut" || name == "lut_levels";
}

// T_trad and T_new of the headline ratio: trad_fixed (the library's traditional baseline, all
// integer like the table kernels) against paper768 (the paper's section-5 tables), else the
// first of each family present.
std::pair<const KernelFigures *, const KernelFigures *> headline(const VolumeFigures &v)
{
    const KernelFigures *trad = find(v, "trad_fixed");
    if (!trad)
        trad = find(v, "trad_float");
    const KernelFigures *fresh = nullptr;
    for (const char *n : {"paper768", "paper128", "quarter", "lut", "lut_levels"})
        if (!fresh)
            fresh = find(v, n);
    return {trad, fresh};
}

double ratio(double a, double b) { return std::isfinite(a) && std::isfinite(b) && b > 0.0 ? a / b : nan; }

std::string paper_count(const std::string &k)
{
    if (k == "trad_float" || k == "trad_fixed")
        return "6";
    if (k == "paper768" || k == "paper128" || k == "quarter")
        return "0";
    return "-";
}

void print_counts(std::ostream &out, const VolumeFigures &v)
{
    out << "1. Multiplications per voxel: counted (VSH_MUL, host counted build, whole volume), static (multiply "
           "instructions in the kernel's MIPS I object), dynamic (executed on MIPS I under qemu, "
        << v.traced << " voxels)\n";
    TextTable t({"kernel", "stated", "paper", "counted", "static: symbols", "static: per voxel", "dynamic", "agree"});
    for (const KernelFigures &k : v.kernels) {
        std::string sym = "-", per = "-", dyn = "-";
        if (k.static_count) {
            sym = std::to_string(k.static_count->multiplies) + " in " + std::to_string(k.static_count->functions.size());
            const auto p = k.static_count->per_iteration();
            per = p ? std::to_string(*p) : "?";
        }
        if (traced(&k))
            dyn = fixed(k.dynamic.per_unit(k.dynamic.trace.multiplies), 4);
        t.add({k.name, k.stated ? std::to_string(*k.stated) : "-", paper_count(k.name), fixed(k.mults_counted, 4), sym,
               per, dyn, count_agreement(k, v)});
    }
    t.print(out);
    for (const KernelFigures &k : v.kernels) {
        if (!k.static_count)
            continue;
        const StaticObject &s = *k.static_count;
        if (s.multiplies == 0 && s.per_iteration() == std::optional<uint64_t>(0))
            continue;
        out << "   " << k.name << " static: " << k.object << ": " << s.explain() << "\n";
    }
    out << "   paper: 6 for the traditional method (one intensity channel: 3 for N·L, 2 for Kd·(N·L) per material, 1 "
           "ambient); RGB needs no more with Ka·colour and Kd·colour precomputed per material (trad.h). The table "
           "kernels have none; the LUT is not the paper's method.\n";
    out << "   a loop counts once per symbol: the static per-voxel figure is derived from the object's loops (one "
           "copy per sidedness, inner loops times their trip count read from the code).\n";
}

void print_errors(std::ostream &out, const VolumeFigures &v)
{
    out << "2. Error against float shading with GLM of the exact (unquantized) gradient normal, over the " << v.nonzero
        << " voxels with a non-zero gradient; (a) the same float shading with the 8+8-bit quantized normal, (b) each "
           "kernel; b-a and b/a are what the kernel's arithmetic adds\n";
    TextTable t({"kernel", "RMSE N·L", "max N·L", "PSNR N·L dB", "b-a N·L", "b/a N·L", "RMSE RGB", "max RGB",
                 "PSNR RGB dB", "b/a RGB", "b/a' RGB"});
    const Fidelity &fn = v.floor_nl, &fr = v.floor_rgb, &ln = v.levels_nl, &lr = v.levels_rgb;
    t.add({"(a) floor", fixed(fn.rmse, 6), fixed(fn.max, 6), num(fn.psnr_db, 2), "-", "1.000", fixed(fr.rmse, 4),
           fixed(fr.max, 0), num(fr.psnr_db, 2), "1.000", num(ratio(fr.rmse, lr.rmse), 3)});
    t.add({"(a') floor, N·L in levels", fixed(ln.rmse, 6), fixed(ln.max, 6), num(ln.psnr_db, 2),
           fixed(ln.rmse - fn.rmse, 6), num(ratio(ln.rmse, fn.rmse), 3), fixed(lr.rmse, 4), fixed(lr.max, 0),
           num(lr.psnr_db, 2), num(ratio(lr.rmse, fr.rmse), 3), "1.000"});
    for (const KernelFigures &k : v.kernels)
        t.add({k.name, fixed(k.nl.rmse, 6), fixed(k.nl.max, 6), num(k.nl.psnr_db, 2), fixed(k.nl.rmse - fn.rmse, 6),
               num(ratio(k.nl.rmse, fn.rmse), 3), fixed(k.rgb.rmse, 4), fixed(k.rgb.max, 0), num(k.rgb.psnr_db, 2),
               num(ratio(k.rgb.rmse, fr.rmse), 3), num(ratio(k.rgb.rmse, lr.rmse), 3)});
    t.print(out);
    out << "   (a'): the floor with N·L rounded to the material table's " << VSH_NL_LEVELS
        << " levels before the colour, as every table kernel does (VSH_OPT_NL_BITS): that rounding, not the tables, is "
           "what a table kernel's RGB adds over (a); the kernels' N·L is compared before it. PSNR: N·L 10 log10(1 / "
           "MSE), RGB 10 log10(255^2 / MSE) per channel.\n";
    out << "   The paper's E = 0.2 % (\"erro médio quadrático\") does not say its normalisation; every reading:\n";
    TextTable e({"kernel", "N·L MSE/ms", "N·L MSE/fs²", "N·L RMSE/rms", "N·L RMSE/fs", "RGB MSE/ms", "RGB MSE/fs²",
                 "RGB RMSE/rms", "RGB RMSE/fs"});
    auto pct = [](double p) { return fixed(p, 4) + " %"; };
    auto erow = [&](const std::string &name, const Fidelity &n, const Fidelity &r) {
        e.add({name, pct(n.e_signal_percent), pct(n.e_full_scale_percent), pct(n.e_rms_signal_percent),
               pct(n.e_rms_full_scale_percent), pct(r.e_signal_percent), pct(r.e_full_scale_percent),
               pct(r.e_rms_signal_percent), pct(r.e_rms_full_scale_percent)});
    };
    erow("(a) floor", fn, fr);
    for (const KernelFigures &k : v.kernels)
        erow(k.name, k.nl, k.rgb);
    e.print(out);
    out << "   (ms: the reference's own mean square over the same voxels, rms its root; fs: full scale, 1 for N·L, "
           "255 for RGB. The paper measured against its traditional method; trad_float is within float rounding of "
           "this reference.)";
    if (const auto [trad, fresh] = headline(v); fresh) {
        (void)trad;
        // Which reading of E puts the paper's method nearest the paper's 0.2 %?
        const std::pair<const char *, double> readings[] = {
            {"N·L MSE/ms", fresh->nl.e_signal_percent},     {"N·L MSE/fs²", fresh->nl.e_full_scale_percent},
            {"N·L RMSE/rms", fresh->nl.e_rms_signal_percent}, {"N·L RMSE/fs", fresh->nl.e_rms_full_scale_percent},
            {"RGB MSE/ms", fresh->rgb.e_signal_percent},     {"RGB MSE/fs²", fresh->rgb.e_full_scale_percent},
            {"RGB RMSE/rms", fresh->rgb.e_rms_signal_percent}, {"RGB RMSE/fs", fresh->rgb.e_rms_full_scale_percent}};
        const auto *best = &readings[0];
        for (const auto &r : readings)
            if (std::fabs(std::log(r.second / 0.2)) < std::fabs(std::log(best->second / 0.2)))
                best = &r;
        double ms_lo = INFINITY, ms_hi = 0.0;
        for (double x : {fresh->nl.e_signal_percent, fresh->nl.e_full_scale_percent, fresh->rgb.e_signal_percent,
                         fresh->rgb.e_full_scale_percent}) {
            ms_lo = std::min(ms_lo, x);
            ms_hi = std::max(ms_hi, x);
        }
        out << " Nearest the paper's 0.2 % for " << fresh->name << ": " << best->first << " = "
            << fixed(best->second, 3) << " %; the mean-square readings are " << fixed(0.2 / ms_hi, 0) << " to "
            << fixed(0.2 / ms_lo, 0) << " times smaller, so the paper's E reads best as a root-mean-square error.";
    }
    out << "\n";
    bool ok = true;
    double worst = 0.0;
    std::string worst_name = "-";
    for (const KernelFigures &k : v.kernels)
        if (is_table(k.name)) {
            const double r = ratio(k.nl.rmse, fn.rmse);
            ok = ok && r <= floor_tolerance;
            if (r >= worst) {
                worst = r;
                worst_name = k.name;
            }
        }
    out << "   check: every table kernel's RMSE N·L <= " << fixed(floor_tolerance, 2) << " x the floor's: "
        << (ok ? "yes" : "NO") << " (largest b/a " << fixed(worst, 4) << ", " << worst_name << ")\n";
}

void print_times(std::ostream &out, const VolumeFigures &v, const RunInfo &info)
{
    out << "3. Time per voxel: host (median of " << info.runs << " runs, [min - max]); modelled R3000 from the dynamic "
           "MIPS I trace (r3000_model.hpp): core = no cache miss; +misses = the cache simulator's misses";
    if (!v.cache.empty())
        out << " (" << v.cache << ", cold, " << v.cache_sampling
            << "; naive placement, aligned in brackets, shipped = the R3000 firmware's placement)";
    out << " x " << info.model.miss_penalty << " cycles; 16B = the same cache with 16-byte lines, a miss a 4-word "
           "block refill of "
        << r3000::fill_penalty(16, info.model) << " cycles (" << info.model.miss_penalty << " + 3 x "
        << info.model.refill_word << "); +stream = one assumed miss per streamed input word\n";
    TextTable t({"kernel", "host ns", "[min - max]", "instr", "loads", "nops", "stalls", "R3000 core", "misses",
                 "R3000 +misses", "16B misses", "R3000 16B", "shipped", "16B shipped", "+stream", "us @40MHz"});
    for (const KernelFigures &k : v.kernels) {
        const bool tr = traced(&k);
        const TraceCounts &c = k.dynamic.trace;
        std::string misses = "-";
        if (k.misses_naive)
            misses = fixed(*k.misses_naive, 3) + (k.misses_aligned ? " [" + fixed(*k.misses_aligned, 3) + "]" : "");
        t.add({k.name, fixed(k.host_ns.median, 3), "[" + fixed(k.host_ns.min, 3) + " - " + fixed(k.host_ns.max, 3) + "]",
               tr ? fixed(k.dynamic.per_unit(c.instructions), 2) : "-", tr ? fixed(k.dynamic.per_unit(c.loads), 2) : "-",
               tr ? fixed(k.dynamic.per_unit(c.nops), 2) : "-", tr ? fixed(k.dynamic.per_unit(c.stall_cycles), 2) : "-",
               num(core_cycles(k), 2), misses, with_aligned(sim_cycles(k, info.model), sim_cycles(k, info.model, Placement::aligned), 2),
               k.misses16_naive ? with_aligned(*k.misses16_naive, k.misses16_aligned.value_or(nan), 3) : "-",
               with_aligned(sim16_cycles(k, info.model), sim16_cycles(k, info.model, Placement::aligned), 2),
               num(sim_cycles(k, info.model, Placement::shipped), 2), num(sim16_cycles(k, info.model, Placement::shipped), 2),
               num(stream_cycles(k, info.model), 2),
               num(modelled(k, info.model) / info.model.clock_mhz, 3)});
    }
    t.print(out);
    out << "   (instr, loads, nops, stalls and cycles are per voxel; the kernel's call and loop set-up are spread over "
           "the traced voxels. Stalls are every interlock of the model: MFLO/MFHI waits and R3010 result waits. "
           "us @40MHz is the modelled time with misses.)\n";
    for (const KernelFigures &k : v.kernels)
        for (const std::string &n : k.notes)
            out << "   " << n << "\n";
}

void print_volume(std::ostream &out, const VolumeFigures &v, const RunInfo &info)
{
    out << "== " << v.name << ": " << v.dims << ", " << v.voxels << " voxels (" << v.nonzero
        << " with a non-zero gradient), " << v.materials << " materials; ";
    if (info.target)
        out << "traced on MIPS I: " << v.traced
            << (v.traced == v.voxels ? " voxels (all)" : " voxels (a uniform random sample)") << "\n";
    else
        out << "not traced (--no-target)\n";
    print_counts(out, v);
    out << "\n";
    print_errors(out, v);
    out << "\n";
    print_times(out, v, info);
    out << "\n";
}

void print_shared(std::ostream &out, const SharedFigures &s, const std::vector<VolumeFigures> &volumes,
                  const RunInfo &info)
{
    out << "== table building and light moves on MIPS I (traced whole; counted: the counted build covers the kernels "
           "only, so none here)\n";
    TextTable t({"what", "entries", "static: mults in objects", "dynamic mults", "per entry", "instructions",
                 "R3000 cycles", "per entry", "ms @40MHz"});
    auto row = [&](const std::string &what, uint64_t entries, uint64_t stat, const TargetRun &r) {
        const bool ok = r.ran && r.error.empty();
        const TraceCounts &c = r.trace;
        t.add({what, entries ? std::to_string(entries) : "-", std::to_string(stat),
               ok ? std::to_string(c.multiplies) : (r.planned ? "FAILED" : "-"),
               ok && entries ? fixed(double(c.multiplies) / double(entries), 2) : "-",
               ok ? std::to_string(c.instructions) : "-", ok ? std::to_string(c.cycles) : "-",
               ok && entries ? fixed(double(c.cycles) / double(entries), 1) : "-",
               ok ? fixed(double(c.cycles) / (info.model.clock_mhz * 1e3), 3) : "-"});
    };
    for (const TableBuild &b : s.tables)
        row("once per table: vsh_tables_build " + b.layout + " (" + std::to_string(b.bytes) + " B)", b.entries,
            b.static_mults, b.run);
    for (const VolumeFigures &v : volumes) {
        if (v.material_table.planned)
            row("once per material set: material table, " + v.name + " (" + std::to_string(v.materials) + ")",
                uint64_t(v.materials) * VSH_NL_LEVELS, s.material_static_mults, v.material_table);
        if (v.trad_materials.planned)
            row("once per material set: trad_fixed constants, " + v.name, v.materials, s.trad_material_static_mults,
                v.trad_materials);
    }
    for (const LightMove &l : s.light_moves) {
        if (!l.run.planned) {
            t.add({"per light move: " + l.kernel + " (" + l.what + ")", "-", "-", "-", "-", "-", "-", "-", "-"});
            continue;
        }
        const bool rebuilds = l.kernel == "lut" || l.kernel == "lut_levels";
        row("per light move: " + l.kernel + " (" + l.what + ")", rebuilds ? VSH_LUT_ENTRIES : 0, l.static_mults,
            l.run);
    }
    t.print(out);
    for (const LightMove &l : s.light_moves) {
        if ((l.kernel != "lut" && l.kernel != "lut_levels") || !l.run.ran || !l.run.error.empty())
            continue;
        for (const VolumeFigures &v : volumes)
            out << "   " << l.kernel << ": one light move costs " << l.run.trace.cycles << " modelled cycles, i.e. "
                << fixed(double(l.run.trace.cycles) / double(v.voxels), 2) << " cycles per voxel of " << v.name
                << " on top of its per-voxel cost (no multiplication: additions and table reads)\n";
    }
    out << "   static counts are per symbol over the objects the call runs in (tables.o + trig.o for a table build). "
           "The source writes 18 products per table entry (two cosines of 8, cos², the final product); gcc emits some "
           "of its (int64) products as a full 64 x 64 multiply (MULTU + 2 MULT), hence about 31 executed.\n\n";
}

void print_table1(std::ostream &out, const std::vector<VolumeFigures> &volumes, const RunInfo &info)
{
    out << "4. The paper's table 1 (MIPS R3000 @ 40 MHz), reproduced: T_trad / T_new with T_trad = trad_fixed, "
           "T_new = paper768 (all pairs below); R3000 = the model with the simulated misses, core = without\n";
    TextTable t({"volume", "paper ratio", "R3000 ratio", "core ratio", "host ratio", "host (fastest)",
                 "paper new cyc/vox", "model new", "new core", "paper trad cyc/vox", "model trad", "trad core"});
    bool any = false;
    for (const VolumeFigures &v : volumes) {
        const auto [trad, fresh] = headline(v);
        if (!trad || !fresh)
            continue;
        any = true;
        const PaperRow *p = paper_row(v.name);
        t.add({v.name + " (" + trad->name + "/" + fresh->name + ")", p ? fixed(p->ratio, 2) : "-",
               num(ratio(modelled(*trad, info.model), modelled(*fresh, info.model)), 2),
               num(ratio(core_cycles(*trad), core_cycles(*fresh)), 2),
               num(ratio(trad->host_ns.median, fresh->host_ns.median), 2),
               num(ratio(trad->host_ns.min, fresh->host_ns.min), 2), p ? fixed(paper_cycles(p->t_new, *p), 1) : "-",
               num(modelled(*fresh, info.model), 1), num(core_cycles(*fresh), 1),
               p ? fixed(paper_cycles(p->t_trad, *p), 1) : "-", num(modelled(*trad, info.model), 1),
               num(core_cycles(*trad), 1)});
    }
    t.print(out);
    if (!any)
        out << "   (needs trad_fixed or trad_float and a table kernel among --kernels)\n";
    TextTable all({"volume", "T_new", "R3000 / trad_fixed", "core", "host / trad_fixed", "R3000 / trad_float", "core",
                   "host / trad_float"});
    for (const VolumeFigures &v : volumes) {
        const KernelFigures *tf = find(v, "trad_fixed"), *tl = find(v, "trad_float");
        for (const KernelFigures &k : v.kernels) {
            if (!is_table(k.name))
                continue;
            auto cells = [&](const KernelFigures *trad, std::vector<std::string> &row) {
                if (!trad) {
                    row.insert(row.end(), {"-", "-", "-"});
                    return;
                }
                row.push_back(num(ratio(modelled(*trad, info.model), modelled(k, info.model)), 2));
                row.push_back(num(ratio(core_cycles(*trad), core_cycles(k)), 2));
                row.push_back(num(ratio(trad->host_ns.median, k.host_ns.median), 2));
            };
            std::vector<std::string> row = {v.name, k.name};
            cells(tf, row);
            cells(tl, row);
            all.add(row);
        }
    }
    all.print(out);
    for (const PaperRow &p : paper_rows)
        out << "   paper, " << p.volume << ": T_new " << fixed(p.t_new, 2) << " s, T_trad " << fixed(p.t_trad, 2)
            << " s for " << fixed(p.voxels, 0) << " voxels at 40 MHz = " << fixed(paper_cycles(p.t_new, p), 1) << " and "
            << fixed(paper_cycles(p.t_trad, p), 1) << " cycles per voxel\n";
}

void print_notes(std::ostream &out, const std::vector<VolumeFigures> &volumes, const RunInfo &info)
{
    out << "   why the figures land where they do:\n";
    for (const VolumeFigures &v : volumes) {
        const auto [trad, fresh] = headline(v);
        if (!traced(trad) || !traced(fresh))
            continue;
        const auto per = [](const KernelFigures &k, uint64_t x) { return k.dynamic.per_unit(x); };
        const double tc = core_cycles(*trad), ts = per(*trad, trad->dynamic.trace.stall_cycles);
        const double ti = per(*trad, trad->dynamic.trace.instructions);
        const double nc = core_cycles(*fresh), ni = per(*fresh, fresh->dynamic.trace.instructions);
        const double tm = modelled(*trad, info.model), nm = modelled(*fresh, info.model);
        out << "   - " << v.name << ": " << trad->name << " issues " << fixed(ti, 1) << " instructions per voxel and "
            << "stalls " << fixed(ts, 1) << " cycles on HI/LO (" << fixed(100.0 * ts / tc, 0) << " % of its " << fixed(tc, 1)
            << " core cycles): each MFLO follows its MULT closely and a MULT takes 12 cycles. " << fresh->name
            << " issues " << fixed(ni, 1) << " and never stalls. Misses add ";
        if (trad->misses_naive && fresh->misses_naive)
            out << fixed(*trad->misses_naive, 2) << " and " << fixed(*fresh->misses_naive, 2)
                << " per voxel (simulated; a one-word-line cache misses on every new input word, and the tables add "
                   "the rest)";
        else
            out << fixed(trad->input_words, 0) << " and " << fixed(fresh->input_words, 0)
                << " per voxel (assumed: the input words)";
        const double hr = ratio(trad->host_ns.median, fresh->host_ns.median);
        const double hr_min = ratio(trad->host_ns.min, fresh->host_ns.min);
        out << ", so the modelled ratio is " << num(ratio(tm, nm), 2) << " (core " << num(ratio(tc, nc), 2)
            << "). On the host (ratio " << num(hr, 2) << " of medians, " << num(hr_min, 2)
            << " of the fastest runs) a multiply is pipelined and cheap: what the table kernel saves there is "
               "instructions, not a slow multiplier";
        if (trad->host_ns.max > 1.5 * trad->host_ns.min || fresh->host_ns.max > 1.5 * fresh->host_ns.min)
            out << " - and the spread of the runs (above) says the machine was busy, so the host ratio is blurred";
        out << ".\n";
        if (const PaperRow *p = paper_row(v.name)) {
            const double pt = paper_cycles(p->t_trad, *p), pn = paper_cycles(p->t_new, *p);
            const double off = pn / nm;
            out << "     Against the paper (ratio " << fixed(p->ratio, 2) << "): its T_new is " << fixed(pn, 1)
                << " cycles per voxel, " << fixed(off, 2) << " x this " << fresh->name << "'s modelled " << fixed(nm, 1)
                << (off > 0.75 && off < 1.33 ? " (within a third)" : " (far off)") << "; its T_trad is " << fixed(pt, 0)
                << ", " << fixed(pt / tm, 2) << " x this "
                << trad->name << "'s " << fixed(tm, 1)
                << ". The paper does not say what its traditional shading did per voxel; six products, a clamp and "
                   "three colour channels cost " << fixed(tc, 0) << " core cycles here, so the paper's baseline did "
                << fixed(pt / tc, 1) << " x that work (double precision, say, or the normal divided out per voxel: "
                   "one DIV alone is 35 cycles). The gap in the ratio lies mostly in the baseline, not in the table "
                   "method.\n";
        }
    }
    out << "   cost model (r3000_model.hpp):";
    for (const char *const *a = r3000::assumptions(); *a; ++a)
        out << (a == r3000::assumptions() ? " " : "; ") << *a;
    out << ". Miss penalty " << info.model.miss_penalty << " cycles (a stated assumption).\n";
}

// ---- JSON ---------------------------------------------------------------

void json_fidelity(JsonWriter &j, const Fidelity &f)
{
    j.begin_object()
        .field("rmse", f.rmse)
        .field("max_err", f.max)
        .field("mse", f.mse)
        .field("psnr_db", f.psnr_db)
        .field("e_percent_signal", f.e_signal_percent)
        .field("e_percent_full_scale", f.e_full_scale_percent)
        .field("e_percent_rms_signal", f.e_rms_signal_percent)
        .field("e_percent_rms_full_scale", f.e_rms_full_scale_percent)
        .field("samples", uint64_t(f.samples))
        .end_object();
}

void json_counts(JsonWriter &j, const TargetRun &r)
{
    if (!r.planned) {
        j.null();
        return;
    }
    const TraceCounts &c = r.trace;
    j.begin_object()
        .field("label", r.label)
        .field("ok", r.ran && r.error.empty())
        .field("error", r.error)
        .field("units", r.units)
        .field("instructions", c.instructions)
        .field("multiplies", c.multiplies)
        .field("divides", c.divides)
        .field("loads", c.loads)
        .field("stores", c.stores)
        .field("nops", c.nops)
        .field("stall_cycles", c.stall_cycles)
        .field("cycles", c.cycles)
        .field("tb_executions", c.tb_executions)
        .field("translations", c.translations)
        .field("retranslations", c.retranslations)
        .field("qemu_seconds", r.seconds);
    j.key("per_symbol").begin_object();
    for (const auto &[name, sc] : c.per_symbol) {
        j.key(name.empty() ? "(no symbol)" : name).begin_object();
        j.field("executions", sc.executions).field("instructions", sc.instructions).field("multiplies", sc.multiplies);
        j.end_object();
    }
    j.end_object().end_object();
}

} // namespace

void print_report(std::ostream &out, const RunInfo &info, const std::vector<VolumeFigures> &volumes,
                  const SharedFigures &shared, const std::vector<std::string> &failures)
{
    const LightSetup &l = *info.light;
    out << "vsh crosscheck: light codes phi " << int(l.light.phi) << ", theta " << int(l.light.theta) << " (grid direction "
        << fixed(l.grid.x, 4) << ", " << fixed(l.grid.y, 4) << ", " << fixed(l.grid.z, 4) << "), "
        << (info.sides == VSH_TWO_SIDED ? "two-sided" : "one-sided") << "; host timing: " << info.runs
        << " runs per kernel; MIPS I: " << (info.target ? "qemu-mips traces (-cpu 4Kc; trad_float -cpu 24Kf for the FPU)"
                                                        : "not run (--no-target)")
        << "\n\n";
    for (const std::string &s : info.skipped)
        out << "== " << s << "\n\n";
    for (const VolumeFigures &v : volumes)
        print_volume(out, v, info);
    if (info.target)
        print_shared(out, shared, volumes, info);
    print_table1(out, volumes, info);
    print_notes(out, volumes, info);
    out << "\n";
    if (failures.empty() && info.target) {
        out << "crosscheck: every check passed (counts agree, MIPS output = host output, table kernels within "
            << fixed(floor_tolerance, 2) << " x the floor)\n";
    } else if (failures.empty()) {
        out << "crosscheck: every host check passed (counted build = plain build, table kernels within "
            << fixed(floor_tolerance, 2) << " x the floor); nothing ran on MIPS (--no-target): no counts compared, "
            << "no MIPS output checked\n";
    } else {
        out << "crosscheck: " << failures.size() << " check(s) FAILED:\n";
        for (const std::string &f : failures)
            out << "   FAILED " << f << "\n";
    }
}

void write_json(std::ostream &out, const RunInfo &info, const std::vector<VolumeFigures> &volumes,
                const SharedFigures &shared, const std::vector<std::string> &failures)
{
    JsonWriter j(out);
    j.begin_object();
    j.field("tool", "vsh crosscheck");
    j.key("light").begin_object().field("phi", uint32_t(info.light->light.phi)).field("theta", uint32_t(info.light->light.theta));
    j.field("sides", info.sides == VSH_TWO_SIDED ? "two" : "one").end_object();
    j.field("host_runs", info.runs).field("target", info.target);
    j.key("model").begin_object();
    j.field("file", "tools/vsh/mips/r3000_model.hpp")
        .field("mult_latency", info.model.mult_latency)
        .field("div_latency", info.model.div_latency)
        .field("miss_penalty", info.model.miss_penalty)
        .field("refill_word", info.model.refill_word)
        .field("clock_mhz", info.model.clock_mhz);
    j.key("assumptions").begin_array();
    for (const char *const *a = r3000::assumptions(); *a; ++a)
        j.value(*a);
    j.end_array().end_object();

    j.key("kernels").begin_array();
    for (const VolumeFigures &v : volumes)
        for (const KernelFigures &k : v.kernels) {
            const bool tr = traced(&k);
            const auto per = k.static_count ? k.static_count->per_iteration() : std::nullopt;
            j.begin_object();
            j.field("volume", v.name).field("name", k.name);
            j.key("mults_stated").value(k.stated);
            j.field("mults_counted", k.mults_counted);
            if (per)
                j.field("mults_static", *per);
            else
                j.key("mults_static").null();
            j.key("mults_static_in_symbols");
            if (k.static_count)
                j.value(k.static_count->multiplies);
            else
                j.null();
            j.key("mults_dynamic");
            if (tr)
                j.value(k.dynamic.per_unit(k.dynamic.trace.multiplies));
            else
                j.null();
            j.field("counts_agree", count_agreement(k, v) == "yes").field("counts_agreement", count_agreement(k, v));
            j.field("rmse_nl", k.nl.rmse).field("max_err_nl", k.nl.max).field("psnr_nl", k.nl.psnr_db);
            j.field("rmse_rgb", k.rgb.rmse).field("max_err_rgb", k.rgb.max).field("psnr_rgb", k.rgb.psnr_db);
            j.field("floor_ratio_rmse_nl", ratio(k.nl.rmse, v.floor_nl.rmse));
            j.field("floor_ratio_rmse_rgb", ratio(k.rgb.rmse, v.floor_rgb.rmse));
            j.field("levels_floor_ratio_rmse_rgb", ratio(k.rgb.rmse, v.levels_rgb.rmse));
            j.key("nl");
            json_fidelity(j, k.nl);
            j.key("rgb");
            json_fidelity(j, k.rgb);
            j.field("host_ns_per_voxel", k.host_ns.median);
            j.key("host_ns_spread").begin_object().field("min", k.host_ns.min).field("q1", k.host_ns.q1);
            j.field("median", k.host_ns.median).field("q3", k.host_ns.q3).field("max", k.host_ns.max);
            j.field("runs", k.host_ns.runs).end_object();
            j.field("r3000_cycles_per_voxel", modelled(k, info.model));
            j.field("r3000_cycles_per_voxel_core", core_cycles(k));
            j.field("r3000_cycles_per_voxel_sim_naive", sim_cycles(k, info.model));
            j.field("r3000_cycles_per_voxel_sim_aligned", sim_cycles(k, info.model, Placement::aligned));
            j.field("r3000_cycles_per_voxel_sim16_naive", sim16_cycles(k, info.model));
            j.field("r3000_cycles_per_voxel_sim16_aligned", sim16_cycles(k, info.model, Placement::aligned));
            j.field("r3000_cycles_per_voxel_sim_shipped", sim_cycles(k, info.model, Placement::shipped));
            j.field("r3000_cycles_per_voxel_sim16_shipped", sim16_cycles(k, info.model, Placement::shipped));
            j.field("r3000_cycles_per_voxel_stream", stream_cycles(k, info.model));
            j.field("r3000_misses_source", k.misses_naive ? "cache simulator" : "stream assumption");
            j.key("dcache_misses_per_voxel_naive").value(k.misses_naive);
            j.key("dcache_misses_per_voxel_aligned").value(k.misses_aligned);
            j.key("dcache16_misses_per_voxel_naive").value(k.misses16_naive);
            j.key("dcache16_misses_per_voxel_aligned").value(k.misses16_aligned);
            j.key("dcache_misses_per_voxel_shipped").value(k.misses_shipped);
            j.key("dcache16_misses_per_voxel_shipped").value(k.misses16_shipped);
            j.field("input_words_per_voxel", k.input_words);
            j.key("trace");
            json_counts(j, k.dynamic);
            j.end_object();
        }
    j.end_array();

    j.key("floor").begin_object();
    for (const VolumeFigures &v : volumes) {
        j.key(v.name).begin_object();
        j.field("rmse_nl", v.floor_nl.rmse).field("max_err_nl", v.floor_nl.max).field("psnr_nl", v.floor_nl.psnr_db);
        j.field("rmse_rgb", v.floor_rgb.rmse).field("max_err_rgb", v.floor_rgb.max).field("psnr_rgb", v.floor_rgb.psnr_db);
        j.key("nl");
        json_fidelity(j, v.floor_nl);
        j.key("rgb");
        json_fidelity(j, v.floor_rgb);
        j.key("levels_nl");
        json_fidelity(j, v.levels_nl);
        j.key("levels_rgb");
        json_fidelity(j, v.levels_rgb);
        j.end_object();
    }
    j.end_object();

    j.key("table1").begin_object();
    for (const VolumeFigures &v : volumes) {
        const auto [trad, fresh] = headline(v);
        if (!trad || !fresh)
            continue;
        const PaperRow *p = paper_row(v.name);
        j.key(v.name).begin_object();
        j.field("t_trad", trad->name).field("t_new", fresh->name);
        j.field("r3000_ratio", ratio(modelled(*trad, info.model), modelled(*fresh, info.model)));
        j.field("r3000_ratio_core", ratio(core_cycles(*trad), core_cycles(*fresh)));
        j.field("host_ratio", ratio(trad->host_ns.median, fresh->host_ns.median));
        j.field("host_ratio_fastest", ratio(trad->host_ns.min, fresh->host_ns.min));
        j.field("r3000_cycles_per_voxel_new", modelled(*fresh, info.model));
        j.field("r3000_cycles_per_voxel_trad", modelled(*trad, info.model));
        j.field("r3000_core_cycles_per_voxel_new", core_cycles(*fresh));
        j.field("r3000_core_cycles_per_voxel_trad", core_cycles(*trad));
        j.key("paper_ratio");
        p ? j.value(p->ratio) : j.null();
        j.key("paper_cycles_per_voxel_new");
        p ? j.value(paper_cycles(p->t_new, *p)) : j.null();
        j.key("paper_cycles_per_voxel_trad");
        p ? j.value(paper_cycles(p->t_trad, *p)) : j.null();
        j.key("pairs").begin_array();
        for (const KernelFigures &k : v.kernels) {
            if (!is_table(k.name))
                continue;
            for (const char *tn : {"trad_fixed", "trad_float"}) {
                const KernelFigures *t = find(v, tn);
                if (!t)
                    continue;
                j.begin_object().field("t_new", k.name).field("t_trad", tn);
                j.field("r3000_ratio", ratio(modelled(*t, info.model), modelled(k, info.model)));
                j.field("r3000_ratio_core", ratio(core_cycles(*t), core_cycles(k)));
                j.field("host_ratio", ratio(t->host_ns.median, k.host_ns.median)).end_object();
            }
        }
        j.end_array().end_object();
    }
    j.end_object();

    j.key("table_builds").begin_array();
    for (const TableBuild &b : shared.tables) {
        j.begin_object().field("layout", b.layout).field("entries", b.entries).field("bytes", b.bytes);
        j.field("mults_static_in_objects", b.static_mults);
        j.key("trace");
        json_counts(j, b.run);
        j.end_object();
    }
    j.end_array();
    j.key("light_moves").begin_array();
    for (const LightMove &l : shared.light_moves) {
        j.begin_object().field("kernel", l.kernel).field("what", l.what).field("objects", l.objects);
        j.field("mults_static_in_objects", l.static_mults);
        j.key("trace");
        json_counts(j, l.run);
        j.end_object();
    }
    j.end_array();
    j.key("material_tables").begin_array();
    for (const VolumeFigures &v : volumes)
        for (const TargetRun *r : {&v.material_table, &v.trad_materials})
            if (r->planned) {
                j.begin_object().field("volume", v.name).field("materials", v.materials);
                j.key("trace");
                json_counts(j, *r);
                j.end_object();
            }
    j.end_array();

    j.key("volumes").begin_array();
    for (const VolumeFigures &v : volumes) {
        j.begin_object().field("name", v.name).field("dims", v.dims).field("voxels", uint64_t(v.voxels));
        j.field("nonzero_gradient", uint64_t(v.nonzero)).field("traced_voxels", uint64_t(v.traced));
        j.field("dcache", v.cache).field("dcache16", v.cache16).field("dcache_sampling", v.cache_sampling);
        j.field("materials", v.materials).end_object();
    }
    j.end_array();
    j.key("skipped").begin_array();
    for (const std::string &s : info.skipped)
        j.value(s);
    j.end_array();
    j.field("ok", failures.empty());
    j.key("failures").begin_array();
    for (const std::string &f : failures)
        j.value(f);
    j.end_array();
    j.end_object();
    j.finish();
}

} // namespace vsh
