// crosscheck.cpp - the cross-check's host half on one volume (counted, errors, times, the traced sample) and its checks.
#include "crosscheck/crosscheck.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <system_error>

#include "base/error.hpp"
#include "base/progress.hpp"
#include "base/text_table.hpp"
#include "crosscheck/crosscheck_cache.hpp"
#include "crosscheck/crosscheck_job.hpp"
#include "shading/kernels.hpp"
#include "shading/reference.hpp"

namespace vsh {
namespace {

// A kernel that returns noise, for the harness's own test that it fails loudly (--garbage-kernel).
class GarbageKernel final : public Kernel {
public:
    explicit GarbageKernel(size_t n) : n_(n) {}
    void shade(uint32_t *rgba) const override { fill(rgba); }
    void shade_counted(uint32_t *rgba) const override { fill(rgba); }
    void nl(std::vector<double> &out) const override
    {
        std::mt19937 gen(7);
        out.resize(n_);
        for (double &v : out)
            v = double(gen() >> 8) / double(1u << 24);
    }
    std::string note() const override { return "garbage: a deliberately broken kernel (noise), for --self-test"; }

private:
    void fill(uint32_t *rgba) const
    {
        std::mt19937 gen(7);
        for (size_t i = 0; i < n_; ++i)
            rgba[i] = gen();
    }
    size_t n_;
};

std::vector<uint32_t> normalize_volume(const Scene &s)
{
    const vsh_volume view = s.volume.view();
    const vsh_normalize_params params = s.params();
    std::vector<uint32_t> packed(s.volume.voxels());
    check(vsh_normalize(&view, &params, packed.data(), packed.size()), "vsh_normalize", s.volume.name);
    return packed;
}

// Float shading of the given N·L rounded half up to the material table's levels, I = min(1, Ka +
// Kd level), channel = round(I colour): the floor as a table kernel's colour step allows it.
std::vector<uint32_t> rgb_at_levels(const Scene &scene, const Reference &ref, std::vector<double> &nl)
{
    const double steps = double(1u << VSH_OPT_NL_BITS);
    std::vector<uint32_t> rgb(nl.size());
    for (size_t i = 0; i < nl.size(); ++i) {
        nl[i] = std::floor(nl[i] * steps + 0.5) / steps;
        const vsh_material &m = scene.materials[ref.material[i]];
        const double intensity = std::min(1.0, m.ka / double(VSH_UQ15_ONE) + m.kd / double(VSH_UQ15_ONE) * nl[i]);
        rgb[i] = vsh_rgba_pack(uint32_t(std::lround(intensity * m.r)), uint32_t(std::lround(intensity * m.g)),
                               uint32_t(std::lround(intensity * m.b)), 255u);
    }
    return rgb;
}

uint32_t sample_fnv(const std::vector<uint32_t> &rgba, const std::vector<size_t> &sample)
{
    std::vector<uint32_t> picked(sample.size());
    for (size_t j = 0; j < sample.size(); ++j)
        picked[j] = rgba[sample[j]];
    return vsh_fnv1a_words(VSH_FNV_OFFSET, picked.data(), picked.size());
}

// The traced sample and a one-voxel copy (light moves and material tables need no voxels).
void write_target_files(const Scene &scene, const std::vector<uint32_t> &packed, const std::vector<size_t> &sample,
                        const HostSetup &setup, VolumeFigures &v)
{
    const Volume &vol = scene.volume;
    const vsh_volume view = vol.view();
    const vsh_normalize_params params = scene.params();
    std::vector<vsh_trad_voxel> trad(vol.voxels());
    std::vector<vsh_float_voxel> floats(vol.voxels());
    check(vsh_trad_voxels_q15(&view, &params, trad.data(), trad.size()), "vsh_trad_voxels_q15", vol.name);
    check(vsh_trad_voxels_float(&view, &params, floats.data(), floats.size()), "vsh_trad_voxels_float", vol.name);

    const uint32_t nm = static_cast<uint32_t>(scene.materials.size());
    const size_t bytes = vsh::size_of(vsh_trad_float_materials_size, "vsh_trad_float_materials_size", nm);
    std::vector<vsh_trad_float_material> rows(bytes / sizeof(vsh_trad_float_material));
    check(vsh_trad_float_materials_build(scene.materials.data(), nm, rows.data(), bytes),
          "vsh_trad_float_materials_build", vol.name);
    vsh_trad_float_shader shader{};
    check(vsh_trad_float_shader_init(&shader, &setup.light->light, setup.sides, rows.data(), bytes, nm),
          "vsh_trad_float_shader_init", vol.name);

    const std::filesystem::path dir = setup.work_dir / vol.name;
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec)
        throw Error(dir.string(), "cannot create the work folder: " + ec.message());
    v.sample_file = dir / "sample.vshn";
    v.job_file = dir / "sample.job";
    v.setup_sample_file = dir / "setup.vshn";
    v.setup_job_file = dir / "setup.job";
    const uint32_t nrows = static_cast<uint32_t>(rows.size());
    write_job_files({scene, packed, trad, floats, sample, setup.light->light, setup.sides, shader, nrows},
                    v.sample_file, v.job_file);
    const std::vector<size_t> one(sample.begin(), sample.begin() + 1);
    write_job_files({scene, packed, trad, floats, one, setup.light->light, setup.sides, shader, nrows},
                    v.setup_sample_file, v.setup_job_file);
}

} // namespace

Fidelity make_fidelity(const ErrorStats &e, double ref_mean_square, double full_scale)
{
    Fidelity f;
    f.rmse = e.rmse;
    f.max = e.max;
    f.mse = e.rmse * e.rmse;
    f.samples = e.samples;
    f.psnr_db = f.mse > 0.0 ? 10.0 * std::log10(full_scale * full_scale / f.mse) : INFINITY;
    f.e_signal_percent = ref_mean_square > 0.0 ? 100.0 * f.mse / ref_mean_square : 0.0;
    f.e_full_scale_percent = 100.0 * f.mse / (full_scale * full_scale);
    f.e_rms_signal_percent = ref_mean_square > 0.0 ? 100.0 * f.rmse / std::sqrt(ref_mean_square) : 0.0;
    f.e_rms_full_scale_percent = 100.0 * f.rmse / full_scale;
    return f;
}

double mean_square_nl(const std::vector<double> &ref, const std::vector<uint8_t> &mask)
{
    double sum = 0.0;
    size_t n = 0;
    for (size_t i = 0; i < ref.size(); ++i)
        if (mask[i]) {
            sum += ref[i] * ref[i];
            ++n;
        }
    return n ? sum / double(n) : 0.0;
}

double mean_square_rgb(const std::vector<uint32_t> &ref, const std::vector<uint8_t> &mask)
{
    double sum = 0.0;
    size_t n = 0;
    for (size_t i = 0; i < ref.size(); ++i) {
        if (!mask[i])
            continue;
        const double c[3] = {double(vsh_rgba_r(ref[i])), double(vsh_rgba_g(ref[i])), double(vsh_rgba_b(ref[i]))};
        for (double x : c)
            sum += x * x;
        n += 3;
    }
    return n ? sum / double(n) : 0.0;
}

Spread spread_of(std::vector<double> s)
{
    Spread r;
    if (s.empty())
        return r;
    std::sort(s.begin(), s.end());
    auto quantile = [&](double q) {
        const double pos = q * double(s.size() - 1);
        const size_t lo = size_t(std::floor(pos)), hi = size_t(std::ceil(pos));
        return s[lo] + (pos - double(lo)) * (s[hi] - s[lo]);
    };
    r.runs = int(s.size());
    r.min = s.front();
    r.max = s.back();
    r.median = quantile(0.5);
    r.q1 = quantile(0.25);
    r.q3 = quantile(0.75);
    return r;
}

std::optional<uint64_t> stated_multiplications(const std::string &kernel)
{
    // trad.h and host.h state 6 (3 for N·L, 3 for the RGB channels); shade.h states none for
    // every table kernel and the LUT.
    if (kernel == "trad_float" || kernel == "trad_fixed")
        return 6;
    if (kernel == "paper768" || kernel == "paper128" || kernel == "quarter" || kernel == "lut" || kernel == "lut_levels")
        return 0;
    return std::nullopt;
}

std::vector<size_t> choose_sample(size_t n, size_t m)
{
    std::vector<size_t> out;
    if (m >= n) {
        out.resize(n);
        for (size_t i = 0; i < n; ++i)
            out[i] = i;
        return out;
    }
    // Selection sampling (Knuth's algorithm S): each index kept with probability
    // (still needed) / (still left), so exactly m, uniformly, in increasing order.
    std::mt19937_64 gen(0x5EED5A3Dull);
    out.reserve(m);
    for (size_t i = 0; i < n && out.size() < m; ++i) {
        const double u = double(gen() >> 11) * (1.0 / 9007199254740992.0);
        if (double(n - i) * u < double(m - out.size()))
            out.push_back(i);
    }
    return out;
}

VolumeFigures measure_host(const Scene &scene, const HostSetup &setup)
{
    const Volume &vol = scene.volume;
    const std::string &name = vol.name;
    const size_t n = vol.voxels();
    VolumeFigures v;
    v.name = name;
    v.dims = vol.dims_string();
    v.voxels = n;
    v.materials = static_cast<uint32_t>(scene.materials.size());
    v.material_defs = scene.materials;

    progress(name + ": float reference (GLM, double, exact gradients)");
    const Reference ref = compute_reference(scene, setup.light->grid, setup.sides);
    v.nonzero = ref.nonzero_count;
    const double ms_nl = mean_square_nl(ref.exact.nl, ref.nonzero);
    const double ms_rgb = mean_square_rgb(ref.exact.rgb, ref.nonzero);

    progress(name + ": vsh_normalize and the quantization floor");
    const std::vector<uint32_t> packed = normalize_volume(scene);
    {
        FloatShading fl = compute_floor(scene, ref, packed, setup.light->grid, setup.sides);
        v.floor_nl = make_fidelity(nl_errors(fl.nl, ref.exact.nl, ref.nonzero), ms_nl, 1.0);
        v.floor_rgb = make_fidelity(rgb_errors(fl.rgb, ref.exact.rgb, ref.nonzero), ms_rgb, 255.0);
        const std::vector<uint32_t> level_rgb = rgb_at_levels(scene, ref, fl.nl);
        v.levels_nl = make_fidelity(nl_errors(fl.nl, ref.exact.nl, ref.nonzero), ms_nl, 1.0);
        v.levels_rgb = make_fidelity(rgb_errors(level_rgb, ref.exact.rgb, ref.nonzero), ms_rgb, 255.0);
    }

    const std::vector<size_t> sample = choose_sample(n, setup.trace_voxels);
    v.traced = sample.size();

    const uint32_t nm = v.materials;
    const size_t material_bytes = vsh::size_of(vsh_material_table_size, "vsh_material_table_size", nm);
    std::vector<uint32_t> material_table((material_bytes + 3) / 4);
    check(vsh_material_table_build(scene.materials.data(), nm, material_table.data(), material_bytes),
          "vsh_material_table_build", name);

    const KernelInputs inputs{scene, packed, material_table, *setup.tables, setup.light->light, setup.sides, setup.runs};
    std::vector<uint32_t> rgba(n), rgba_counted(n);
    std::vector<double> nl;
    for (const std::string &k : setup.kernels) {
        progress(name + ": " + k + " (counted build, " + std::to_string(setup.runs) + " timed runs, errors)");
        KernelFigures f;
        f.name = k;
        f.stated = stated_multiplications(k);
        const std::unique_ptr<Kernel> kernel = k == "garbage" ? std::make_unique<GarbageKernel>(n) : make_kernel(k, inputs);

        vsh_mul_count = 0;
        kernel->shade_counted(rgba_counted.data());
        f.counted_total = vsh_mul_count;
        f.mults_counted = double(f.counted_total) / double(n);

        std::vector<double> ns;
        for (int r = 0; r < std::max(1, setup.runs); ++r) {
            const auto t0 = std::chrono::steady_clock::now();
            kernel->shade(rgba.data());
            const auto t1 = std::chrono::steady_clock::now();
            ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / double(n));
        }
        f.host_ns = spread_of(ns);
        if (rgba != rgba_counted) {
            size_t differ = 0;
            for (size_t i = 0; i < n; ++i)
                differ += rgba[i] != rgba_counted[i];
            f.counted_matches_plain = false;
            f.notes.push_back("counted and plain builds differ in " + std::to_string(differ) + " voxels");
        }
        kernel->nl(nl);
        f.nl = make_fidelity(nl_errors(nl, ref.exact.nl, ref.nonzero), ms_nl, 1.0);
        f.rgb = make_fidelity(rgb_errors(rgba, ref.exact.rgb, ref.nonzero), ms_rgb, 255.0);
        f.sample_fnv = sample_fnv(rgba, sample);
        if (!kernel->note().empty())
            f.notes.push_back(kernel->note());
        v.kernels.push_back(std::move(f));
    }

    if (setup.simulate_cache) {
        std::vector<std::string> names;
        for (const KernelFigures &k : v.kernels)
            names.push_back(k.name);
        const CacheMisses m = simulate_r3000_misses(scene, *setup.light, setup.sides, *setup.tables, names,
                                                    setup.cache_slices);
        v.cache = m.cache;
        v.cache16 = m.cache16;
        v.cache_sampling = m.sampling;
        for (KernelFigures &k : v.kernels) {
            if (const auto it = m.naive.find(k.name); it != m.naive.end())
                k.misses_naive = it->second;
            if (const auto it = m.aligned.find(k.name); it != m.aligned.end())
                k.misses_aligned = it->second;
            if (const auto it = m.naive16.find(k.name); it != m.naive16.end())
                k.misses16_naive = it->second;
            if (const auto it = m.aligned16.find(k.name); it != m.aligned16.end())
                k.misses16_aligned = it->second;
            if (const auto it = m.shipped.find(k.name); it != m.shipped.end())
                k.misses_shipped = it->second;
            if (const auto it = m.shipped16.find(k.name); it != m.shipped16.end())
                k.misses16_shipped = it->second;
        }
    }

    if (setup.write_target_files) {
        progress(name + ": writing the traced sample (" + std::to_string(sample.size()) + " voxels) and its job");
        write_target_files(scene, packed, sample, setup, v);
    }
    return v;
}

std::string count_agreement(const KernelFigures &k, const VolumeFigures &v)
{
    if (!k.has_target)
        return "no MIPS build";
    if (!k.dynamic.ran)
        return "not traced";
    // counted_total / voxels == dynamic / traced, exactly, in integers.
    const uint64_t dyn = k.dynamic.trace.multiplies;
    const bool counted_dynamic = k.counted_total * v.traced == dyn * v.voxels;
    const std::optional<uint64_t> per = k.static_count ? k.static_count->per_iteration() : std::nullopt;
    const uint64_t per_value = per.value_or(0);
    const bool whole = k.counted_total % v.voxels == 0;
    const bool counted_static = per && whole && per_value == k.counted_total / v.voxels;
    const bool stated = !k.stated || (whole && *k.stated == k.counted_total / v.voxels);
    if (counted_dynamic && counted_static && stated)
        return "yes";
    std::string s = "NO:";
    if (!counted_dynamic)
        s += " counted " + fixed(k.mults_counted, 4) + " != dynamic " + fixed(k.dynamic.per_unit(dyn), 4) + ";";
    if (!counted_static)
        s += per ? " static " + std::to_string(per_value) + " per loop iteration != counted;"
                 : " static per-iteration count not derivable (" + (k.static_count ? k.static_count->explain() : std::string("no object")) + ");";
    if (!stated)
        s += " stated " + std::to_string(*k.stated) + " != counted;";
    s.pop_back();
    return s;
}

std::optional<std::string> run_failure(const TargetRun &r)
{
    if (!r.planned)
        return std::nullopt;
    if (!r.error.empty())
        return r.label + ": " + r.error;
    if (!r.ran)
        return r.label + ": planned but never run";
    if (r.expected_key.empty())
        return std::nullopt;
    const auto it = r.report.find(r.expected_key);
    char want[16];
    std::snprintf(want, sizeof want, "0x%08x", r.expected);
    if (it == r.report.end())
        return r.label + ": the runner reported no " + r.expected_key;
    if (it->second != want)
        return r.label + ": MIPS output " + r.expected_key + " " + it->second + " differs from the host's " + want
             + " (the traced code computed something else)";
    return std::nullopt;
}

std::vector<std::string> failed_checks(const std::vector<VolumeFigures> &volumes, const SharedFigures &shared,
                                       bool target)
{
    std::vector<std::string> fail;
    auto run_failed = [&](const TargetRun &r) {
        if (const auto f = run_failure(r))
            fail.push_back(*f);
    };
    for (const VolumeFigures &v : volumes) {
        for (const KernelFigures &k : v.kernels) {
            const std::string who = v.name + ": " + k.name;
            if (!k.counted_matches_plain)
                fail.push_back(who + ": the counted build's output differs from the plain build's");
            if (!(k.nl.rmse <= floor_tolerance * v.floor_nl.rmse))
                fail.push_back(who + ": RMSE N·L " + fixed(k.nl.rmse, 6) + " is " + fixed(k.nl.rmse / v.floor_nl.rmse, 2)
                               + " x the quantization floor's " + fixed(v.floor_nl.rmse, 6) + " (limit "
                               + fixed(floor_tolerance, 2) + " x): the kernel's output is wrong");
            if (!target)
                continue;
            if (!k.has_target) {
                fail.push_back(who + ": no MIPS build in the harness: add it to tools/crosscheck/trace_runner.c and "
                                     "tools/vsh/crosscheck/crosscheck_target.cpp");
                continue;
            }
            run_failed(k.dynamic);
            if (k.dynamic.ran && k.dynamic.error.empty()) {
                const std::string a = count_agreement(k, v);
                if (a != "yes")
                    fail.push_back(who + ": the multiplication counts disagree: " + a);
            }
            if (k.static_count && !k.static_count->calls_out().empty()) {
                std::string calls;
                for (const std::string &c : k.static_count->calls_out())
                    calls += " " + c;
                fail.push_back(who + ": the kernel's object calls out of itself (" + calls.substr(1)
                               + "): the dynamic trace, filtered to the object, would miss that code");
            }
        }
    }
    for (const VolumeFigures &v : volumes) {
        run_failed(v.material_table);
        run_failed(v.trad_materials);
    }
    for (const TableBuild &t : shared.tables)
        run_failed(t.run);
    for (const LightMove &l : shared.light_moves)
        run_failed(l.run);
    return fail;
}

} // namespace vsh
