// tradeoff_measure.cpp - one volume through every configuration: codes, N.L errors, image PSNR, interleaved host times, cache misses, MIPS files.
#include "tradeoff/tradeoff_measure.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <set>

#include "base/atomic_file.hpp"
#include "base/error.hpp"
#include "base/progress.hpp"
#include "base/stats.hpp"
#include "base/thread_clock.hpp"
#include "base/vsh_api.hpp"
#include "cachesim/cacheprof.hpp"
#include "crosscheck/crosscheck.hpp"
#include "crosscheck/crosscheck_cache.hpp"
#include "crosscheck/crosscheck_job.hpp"
#include "shading/kernels.hpp"
#include "shading/layout_tables.hpp"
#include "shading/light_setup.hpp"
#include "shading/reference.hpp"
#include "tradeoff/tradeoff_render.hpp"

extern "C" {
#include "volshade/octa.h"
#include "vsh_instrument/tracemem.h"
}

namespace vsh {
namespace {

constexpr double pi = 3.14159265358979323846;

// The unit direction of A-bit codes (variant.h).
glm::dvec3 code_direction_bits(uint32_t phi, uint32_t theta, uint32_t bits)
{
    const double n = double(1u << bits);
    const double p = (phi + 0.5) * pi / n, t = theta * 2.0 * pi / n;
    return {std::sin(p) * std::cos(t), std::sin(p) * std::sin(t), std::cos(p)};
}

// The float reference of one light grid: N.L of the exact normals and their RGBA (alpha of the
// material), and its render.
struct GridReference {
    uint32_t light_phi = 0, light_theta = 0;
    Reference ref;
    std::vector<uint32_t> rgba;
    std::vector<uint8_t> image;
};

// A configuration set up on this volume: how to shade it, its N.L, where its data lives.
struct Prepared {
    std::function<void(uint32_t *)> shade;
    std::function<void(std::vector<double> &)> nl;
    const GridReference *grid = nullptr;
    const uint32_t *words = nullptr; // the voxel words it shades (nullptr: trad voxels)
    std::unique_ptr<vshv_shader> vshader;
    std::unique_ptr<vsh_shader> mshader;
    std::unique_ptr<Kernel> kernel;
    std::vector<uint8_t> table_storage; // the LUT, when the configuration owns one
    const void *table_data = nullptr;
    size_t table_bytes = 0;
};

uint32_t gathered_fnv(const std::vector<uint32_t> &rgba, const std::vector<size_t> &sample)
{
    std::vector<uint32_t> picked(sample.size());
    for (size_t j = 0; j < sample.size(); ++j)
        picked[j] = rgba[sample[j]];
    return vsh_fnv1a_words(VSH_FNV_OFFSET, picked.data(), picked.size());
}

void write_words_vshn(const std::filesystem::path &path, const std::vector<uint32_t> &words)
{
    uint8_t header[VSH_NVOL_HEADER_BYTES];
    check(vsh_nvol_make_header(uint32_t(words.size()), 1, 1, VSH_NVOL_BIG_ENDIAN, words.data(), words.size(),
                               header),
          "vsh_nvol_make_header", path.string());
    std::vector<uint8_t> payload(words.size() * 4);
    check(vsh_nvol_encode(VSH_NVOL_BIG_ENDIAN, words.data(), words.size(), payload.data(), payload.size()),
          "vsh_nvol_encode",
          path.string());
    AtomicFile file(path);
    FILE *f = std::fopen(file.temp_path().c_str(), "wb");
    if (!f)
        throw Error(path.string(), "cannot write the MIPS sample");
    const bool ok = std::fwrite(header, 1, sizeof header, f) == sizeof header
                 && std::fwrite(payload.data(), 1, payload.size(), f) == payload.size();
    if (std::fclose(f) != 0 || !ok)
        throw Error(path.string(), "cannot write the MIPS sample");
    file.commit();
}

// Misses per voxel of a traced kernel over the sampled slices, R3000 cache, naive and aligned.
std::pair<double, double> simulate(const std::function<void(const uint32_t *, uint32_t *, size_t)> &traced,
                                   const std::vector<uint32_t> &words, const void *tables, size_t table_bytes,
                                   bool is_lut, const std::vector<uint32_t> &materials)
{
    CacheConfig r3000;
    r3000.size_bytes = 65536;
    r3000.line_bytes = 4;
    r3000.ways = 1;
    r3000.policy = WritePolicy::write_through_no_allocate;
    std::vector<uint32_t> out(words.size());
    KernelMemory mem;
    mem.base[index_of(Region::voxels)] = words.data();
    mem.bytes[index_of(Region::voxels)] = words.size() * 4;
    const Region t = is_lut ? Region::lut : Region::tables;
    mem.base[index_of(t)] = tables;
    mem.bytes[index_of(t)] = table_bytes;
    mem.base[index_of(Region::materials)] = materials.data();
    mem.bytes[index_of(Region::materials)] = materials.size() * 4;
    mem.base[index_of(Region::output)] = out.data();
    mem.bytes[index_of(Region::output)] = out.size() * 4;
    SimulatorBank bank(mem, {r3000}, {Placement::naive, Placement::aligned});
    {
        TraceScope scope(bank);
        traced(words.data(), out.data(), words.size());
    }
    double miss[2] = {0.0, 0.0};
    for (const SimulatorBank::Sim &s : bank.sims()) {
        uint64_t fills = 0;
        for (const RegionCounts &c : s.counts)
            fills += c.fills;
        miss[s.placement == Placement::naive ? 0 : 1] = double(fills) / double(std::max<size_t>(1, words.size()));
    }
    return {miss[0], miss[1]};
}

} // namespace

double image_psnr(const std::vector<uint8_t> &a, const std::vector<uint8_t> &b)
{
    if (a.size() != b.size() || a.empty())
        throw Error("psnr", "images of different sizes");
    double se = 0.0;
    for (size_t i = 0; i < a.size(); ++i) {
        const double d = double(a[i]) - double(b[i]);
        se += d * d;
    }
    if (se == 0.0)
        return std::numeric_limits<double>::infinity();
    return 10.0 * std::log10(255.0 * 255.0 / (se / double(a.size())));
}

void measure_volume(const Scene &scene, const TradeoffSettings &s, std::vector<ConfigResult> &results,
                    std::vector<TargetJob> &jobs)
{
    const Volume &vol = scene.volume;
    const vsh_volume view = vol.view();
    const vsh_normalize_params params = scene.params();
    const size_t n = vol.voxels();
    const std::string &name = vol.name;
    progress(name + ": gradients and the main library's normalization (" + vol.dims_string() + ")");

    std::vector<int32_t> grad(3 * n);
    std::vector<uint8_t> material(n);
    for (uint32_t z = 0; z < vol.nz; ++z)
        for (uint32_t y = 0; y < vol.ny; ++y)
            for (uint32_t x = 0; x < vol.nx; ++x) {
                const size_t i = vol.index(x, y, z);
                check(vsh_gradient(&view, params.weight_q8, x, y, z, &grad[3 * i]), "vsh_gradient", name);
                material[i] = scene.material_of(vol.get(i));
            }
    std::vector<uint32_t> packed8(n);
    check(vsh_normalize(&view, &params, packed8.data(), n), "vsh_normalize", name);
    const uint32_t nm = uint32_t(scene.materials.size());
    std::vector<uint32_t> mtable(vsh::size_of(vsh_material_table_size, "vsh_material_table_size", nm) / 4);
    check(vsh_material_table_build(scene.materials.data(), nm, mtable.data(), mtable.size() * 4),
          "vsh_material_table_build", name);
    const LightSetup light8 = make_light(s.light, "--light");
    const LayoutTables main_tables;

    // Which angle widths the configurations need, and each one's voxel words and reference.
    std::set<uint32_t> widths = {8};
    for (const ConfigResult &r : results)
        if (r.config.family == "spherical")
            widths.insert(r.config.angle_bits);
    std::map<uint32_t, std::vector<uint32_t>> words;
    std::map<uint32_t, GridReference> grids;
    for (uint32_t a : widths) {
        const vshv_ops *ops = variant_ops(a, 16);
        if (!ops)
            throw Error("variant", "no a" + std::to_string(a) + "e16 build in the variant archive");
        progress(name + ": " + std::to_string(a) + "+" + std::to_string(a) + "-bit codes and the float reference");
        std::vector<uint32_t> &w = words[a];
        w.resize(n);
        for (size_t i = 0; i < n; ++i) {
            const int32_t g_q8[3] = {-grad[3 * i], -grad[3 * i + 1], -grad[3 * i + 2]};
            int32_t g[3];
            uint32_t m = 0, p = 0, t = 0, shift = 0;
            check(vsh_gradient_encoder_input(g_q8, params.mag_shift, g, &shift), "vsh_gradient_encoder_input", name);
            check(ops->encode_gradient(g, shift, &m, &p, &t), "encode_gradient", ops->name);
            w[i] = ops->pack(material[i], m, p, t);
        }
        GridReference &gr = grids[a];
        check(ops->light_from_vector(light8.integer[0], light8.integer[1], light8.integer[2], &gr.light_phi,
                                     &gr.light_theta),
              "light_from_vector", ops->name);
        gr.ref = compute_reference(scene, code_direction_bits(gr.light_phi, gr.light_theta, a), s.sides);
        gr.rgba.resize(n);
        for (size_t i = 0; i < n; ++i)
            gr.rgba[i] = (gr.ref.exact.rgb[i] & 0xFFFFFFu) | (uint32_t(scene.materials[material[i]].a) << 24);
        gr.image = render_shaded(vol, gr.rgba, s.render_size);
    }
    // The anchor on real data: 8 + 8-bit words and light are the main library's.
    if (words[8] != packed8)
        throw Error(name, "the a8 variant's voxel words differ from vsh_normalize's");
    if (grids[8].light_phi != light8.light.phi || grids[8].light_theta != light8.light.theta)
        throw Error(name, "the a8 variant's light codes differ from vsh_light_from_vector's");

    // Set every configuration up.
    std::map<std::string, std::vector<uint8_t>> built_tables; // "a7e16/2"
    std::vector<uint32_t> octa_words;
    std::vector<Prepared> prep(results.size());
    const KernelInputs kin{scene, packed8, mtable, main_tables, light8.light, s.sides, 1};
    for (size_t ci = 0; ci < results.size(); ++ci) {
        const TradeoffConfig &c = results[ci].config;
        Prepared &p = prep[ci];
        if (c.family == "spherical") {
            const vshv_ops *ops = c.ops;
            const GridReference &gr = grids.at(c.angle_bits);
            const vshv_layout tl = c.vlayout == VSHV_LAYOUT_LUT ? VSHV_LAYOUT_QUARTER : c.vlayout;
            const std::string key = std::string(ops->name) + "/" + std::to_string(int(tl));
            std::vector<uint8_t> &tb = built_tables[key];
            if (tb.empty()) {
                tb.resize(ops->table_bytes(tl));
                check(ops->tables_build(tl, tb.data(), tb.size()), "tables_build", key);
            }
            p.table_data = tb.data();
            p.table_bytes = tb.size();
            if (c.vlayout == VSHV_LAYOUT_LUT) {
                p.table_storage.resize(ops->table_bytes(VSHV_LAYOUT_LUT));
                check(ops->lut_build(tl, tb.data(), gr.light_phi, gr.light_theta, p.table_storage.data(),
                                     p.table_storage.size()),
                      "lut_build", c.name);
                p.table_data = p.table_storage.data();
                p.table_bytes = p.table_storage.size();
            }
            p.vshader = std::make_unique<vshv_shader>();
            check(ops->shader_init(p.vshader.get(), c.vlayout, p.table_data, p.table_bytes, mtable.data(),
                                   mtable.size() * 4, nm, s.sides, gr.light_phi, gr.light_theta),
                  "shader_init", c.name);
            p.words = words.at(c.angle_bits).data();
            p.grid = &gr;
            const vshv_shader *sh = p.vshader.get();
            const vshv_kernel_fn k = ops->kernels->kernel[c.vlayout - 1];
            const uint32_t *w = p.words;
            p.shade = [k, sh, w, n](uint32_t *out) { k(sh, w, out, n); };
            p.nl = [ops, sh, w, n](std::vector<double> &out) {
                std::vector<int32_t> q(n);
                ops->shade_nl(sh, w, q.data(), n);
                out.resize(n);
                for (size_t i = 0; i < n; ++i)
                    out[i] = std::ldexp(double(q[i]), -int(ops->q_bits));
            };
            results[ci].table_bytes = p.table_bytes;
        } else if (c.family == "octahedral") {
            if (octa_words.empty()) {
                octa_words.resize(n);
                check(vsh_octa_normalize(&view, &params, octa_words.data(), n), "vsh_octa_normalize", name);
            }
            p.table_storage.resize(VSH_LUT_BYTES);
            vsh_shader_config cfg{};
            cfg.kernel = VSH_KERNEL_LUT;
            cfg.layout = VSH_LAYOUT_QUARTER;
            cfg.tables = main_tables.data(VSH_LAYOUT_QUARTER);
            cfg.table_bytes = main_tables.bytes(VSH_LAYOUT_QUARTER);
            cfg.lut = reinterpret_cast<vsh_q14 *>(p.table_storage.data());
            cfg.lut_bytes = VSH_LUT_BYTES;
            cfg.materials = mtable.data();
            cfg.material_bytes = mtable.size() * 4;
            cfg.n_materials = nm;
            cfg.sides = s.sides;
            p.mshader = std::make_unique<vsh_shader>();
            check(vsh_shader_init(p.mshader.get(), &cfg), "vsh_shader_init (octa)", name);
            check(vsh_octa_shader_set_light(p.mshader.get(), light8.light), "vsh_octa_shader_set_light", name);
            p.table_data = p.table_storage.data();
            p.table_bytes = VSH_LUT_BYTES;
            p.words = octa_words.data();
            p.grid = &grids.at(8); // the LUT shades with the light's 8 + 8-bit direction (octa.h)
            const vsh_shader *sh = p.mshader.get();
            const uint32_t *w = p.words;
            p.shade = [sh, w, n](uint32_t *out) { vsh_kernel_lut(sh, w, out, n); };
            p.nl = [sh, w, n](std::vector<double> &out) {
                std::vector<vsh_q14> q(n);
                check(vsh_shade_nl(sh, w, q.data(), n), "vsh_shade_nl (octa)");
                out.resize(n);
                for (size_t i = 0; i < n; ++i)
                    out[i] = double(q[i]) / double(VSH_Q14_ONE);
            };
            results[ci].table_bytes = VSH_LUT_BYTES;
        } else {
            p.kernel = make_kernel(c.name, kin);
            p.grid = &grids.at(8);
            const Kernel *k = p.kernel.get();
            p.shade = [k](uint32_t *out) { k->shade(out); };
            p.nl = [k](std::vector<double> &out) { k->nl(out); };
            results[ci].table_bytes = 0;
        }
    }

    // Errors, renders, counted multiplications.
    std::vector<uint32_t> rgba(n);
    std::vector<size_t> sample;
    const bool target_files = !s.work_dir.empty();
    if (target_files)
        sample = choose_sample(n, s.trace_voxels);
    std::vector<VolumeFigures10> figs(results.size());
    std::vector<uint32_t> fnv(results.size(), 0);
    std::vector<double> nl;
    for (size_t ci = 0; ci < results.size(); ++ci) {
        const TradeoffConfig &c = results[ci].config;
        Prepared &p = prep[ci];
        VolumeFigures10 &f = figs[ci];
        f.volume = name;
        p.nl(nl);
        const ErrorStats e = nl_errors(nl, p.grid->ref.exact.nl, p.grid->ref.nonzero);
        f.rmse_nl = e.rmse;
        f.max_err_nl = e.max;
        if (p.kernel) {
            vsh_mul_count = 0;
            p.kernel->shade_counted(rgba.data());
            f.mults_per_voxel = double(vsh_mul_count) / double(n);
            f.mults_source = "counted";
        }
        p.shade(rgba.data());
        f.psnr_db = image_psnr(render_shaded(vol, rgba, s.render_size), p.grid->image);
        if (target_files)
            fnv[ci] = gathered_fnv(rgba, sample);
        progress(name + ": " + c.name + " RMSE N.L " + std::to_string(f.rmse_nl) + ", PSNR "
                 + std::to_string(f.psnr_db) + " dB");
    }
    // The 8 + 8-bit, 16-bit-entry variant shades this volume exactly as the main library does.
    {
        std::vector<double> a, b;
        make_kernel("paper768", kin)->nl(b);
        for (size_t ci = 0; ci < results.size(); ++ci)
            if (results[ci].config.paper) {
                prep[ci].nl(a);
                if (a != b)
                    throw Error(name, "a8e16_paper768's N.L differs from the main library's paper768");
            }
    }

    // Host time: every configuration once per round, `runs` rounds, the median of each.
    progress(name + ": host time, " + std::to_string(s.runs) + " interleaved rounds of " + std::to_string(results.size())
             + " configurations");
    std::vector<std::vector<double>> ns(results.size()), wall_ns(results.size());
    for (int r = 0; r < std::max(1, s.runs); ++r)
        for (size_t ci = 0; ci < results.size(); ++ci) {
            const auto w0 = std::chrono::steady_clock::now();
            // The host column is this thread's CPU time, as make bench (CPU time of the process)
            // and bench/frames report: waiting for a CPU on a shared machine is not counted.
            const double c0 = thread_cpu_seconds();
            prep[ci].shade(rgba.data());
            const double c1 = thread_cpu_seconds();
            const auto w1 = std::chrono::steady_clock::now();
            ns[ci].push_back(1e9 * (c1 - c0) / double(n));
            wall_ns[ci].push_back(std::chrono::duration<double, std::nano>(w1 - w0).count() / double(n));
        }
    for (size_t ci = 0; ci < results.size(); ++ci) {
        const Spread sp = spread_of(ns[ci]);
        figs[ci].host_ns = sp.median;
        figs[ci].host_ns_min = sp.min;
        figs[ci].host_ns_max = sp.max;
        figs[ci].host_wall_ns = spread_of(wall_ns[ci]).median;
    }

    // Data-cache misses: the traced kernels over evenly spaced whole slices.
    if (s.cache) {
        const uint32_t nslices = s.cache_slices == 0 || s.cache_slices > vol.nz ? vol.nz : s.cache_slices;
        const size_t plane = size_t(vol.nx) * vol.ny;
        auto sample_slices = [&](const uint32_t *w) {
            std::vector<uint32_t> out;
            out.reserve(plane * nslices);
            for (uint32_t k = 0; k < nslices; ++k) {
                const size_t z = (size_t(2 * k + 1) * vol.nz) / (2 * size_t(nslices));
                out.insert(out.end(), w + z * plane, w + (z + 1) * plane);
            }
            return out;
        };
        progress(name + ": data-cache simulation (64 KiB direct-mapped, 4 B lines), " + std::to_string(nslices)
                 + " slices");
        std::map<std::string, std::vector<uint32_t>> sampled;
        for (size_t ci = 0; ci < results.size(); ++ci) {
            const TradeoffConfig &c = results[ci].config;
            Prepared &p = prep[ci];
            if (c.family == "spherical") {
                const std::string key = "a" + std::to_string(c.angle_bits);
                if (!sampled.count(key))
                    sampled[key] = sample_slices(p.words);
                const vshv_kernel_fn k = c.traced->kernel[c.vlayout - 1];
                const vshv_shader *sh = p.vshader.get();
                const auto m = simulate([k, sh](const uint32_t *in, uint32_t *out, size_t cnt) { k(sh, in, out, cnt); },
                                        sampled[key], p.table_data, p.table_bytes, c.vlayout == VSHV_LAYOUT_LUT, mtable);
                figs[ci].misses_per_voxel = m.first;
                figs[ci].misses_aligned = m.second;
            } else if (c.family == "octahedral") {
                if (!sampled.count("octa"))
                    sampled["octa"] = sample_slices(p.words);
                const vsh_shader *sh = p.mshader.get();
                const auto m = simulate([sh](const uint32_t *in, uint32_t *out, size_t cnt) {
                    vsh_kernel_lut_traced(sh, in, out, cnt);
                }, sampled["octa"], p.table_data, p.table_bytes, true, mtable);
                figs[ci].misses_per_voxel = m.first;
                figs[ci].misses_aligned = m.second;
            }
        }
        std::vector<std::string> trad;
        for (const ConfigResult &r : results)
            if (r.config.family == "trad_float" || r.config.family == "trad_fixed")
                trad.push_back(r.config.name);
        if (!trad.empty()) {
            const CacheMisses cm = simulate_r3000_misses(scene, light8, s.sides, main_tables, trad, nslices);
            for (size_t ci = 0; ci < results.size(); ++ci) {
                const auto it = cm.naive.find(results[ci].config.name);
                if (it != cm.naive.end())
                    figs[ci].misses_per_voxel = it->second;
                const auto jt = cm.aligned.find(results[ci].config.name);
                if (jt != cm.aligned.end())
                    figs[ci].misses_aligned = jt->second;
            }
        }
    }

    // The MIPS runs' inputs: one sample of voxels, in each code.
    if (target_files) {
        const std::filesystem::path dir = s.work_dir / name;
        std::error_code ec;
        std::filesystem::create_directories(dir, ec);
        if (ec)
            throw Error(dir.string(), "cannot create the work folder: " + ec.message());
        std::vector<vsh_trad_voxel> trad(n);
        std::vector<vsh_float_voxel> floats(n);
        check(vsh_trad_voxels_q15(&view, &params, trad.data(), n), "vsh_trad_voxels_q15", name);
        check(vsh_trad_voxels_float(&view, &params, floats.data(), n), "vsh_trad_voxels_float", name);
        const size_t rows_bytes = vsh::size_of(vsh_trad_float_materials_size, "vsh_trad_float_materials_size", nm);
        std::vector<vsh_trad_float_material> rows(rows_bytes / sizeof(vsh_trad_float_material));
        check(vsh_trad_float_materials_build(scene.materials.data(), nm, rows.data(), rows_bytes),
              "vsh_trad_float_materials_build", name);
        vsh_trad_float_shader fshader{};
        check(vsh_trad_float_shader_init(&fshader, &light8.light, s.sides, rows.data(), rows_bytes, nm),
              "vsh_trad_float_shader_init", name);
        const std::filesystem::path sample8 = dir / "sample_a8.vshn", job = dir / "sample.job";
        write_job_files({scene, packed8, trad, floats, sample, light8.light, s.sides, fshader, uint32_t(rows.size())},
                        sample8, job);
        std::map<std::string, std::filesystem::path> files = {{"a8", sample8}};
        auto sample_file = [&](const std::string &key, const uint32_t *w) {
            if (!files.count(key)) {
                std::vector<uint32_t> picked(sample.size());
                for (size_t j = 0; j < sample.size(); ++j)
                    picked[j] = w[sample[j]];
                files[key] = dir / ("sample_" + key + ".vshn");
                write_words_vshn(files[key], picked);
            }
            return files[key];
        };
        for (size_t ci = 0; ci < results.size(); ++ci) {
            const TradeoffConfig &c = results[ci].config;
            TargetJob j;
            j.config = c.name;
            j.volume = name;
            j.job_file = job;
            j.expected_fnv = fnv[ci];
            j.voxels = sample.size();
            if (c.family == "spherical") {
                j.sample_file = sample_file("a" + std::to_string(c.angle_bits), prep[ci].words);
                j.light_phi = grids.at(c.angle_bits).light_phi;
                j.light_theta = grids.at(c.angle_bits).light_theta;
            } else if (c.family == "octahedral") {
                j.sample_file = sample_file("octa", prep[ci].words);
                j.light_phi = light8.light.phi;
                j.light_theta = light8.light.theta;
            } else {
                j.sample_file = sample8;
            }
            jobs.push_back(j);
        }
    }
    for (size_t ci = 0; ci < results.size(); ++ci)
        results[ci].volumes.push_back(figs[ci]);
}

} // namespace vsh
