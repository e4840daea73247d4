// demo.cpp - one volume through the whole pipeline: reference, both normalizations, every kernel, table and PNGs.
#include "shading/demo.hpp"

#include <cstdio>

#include "base/error.hpp"
#include "base/progress.hpp"
#include "base/stats.hpp"
#include "base/text_table.hpp"
#include "base/timing.hpp"
#include "image/image_out.hpp"
#include "shading/kernels.hpp"
#include "shading/reference.hpp"

namespace vsh {
namespace {

constexpr double floor_tolerance = 1.05;

std::string percent(size_t part, size_t whole)
{
    return fixed(whole ? 100.0 * double(part) / double(whole) : 0.0, 2) + "%";
}

void print_header(const Scene &s, size_t nonzero, std::ostream &out)
{
    const Volume &v = s.volume;
    out << "== " << v.name << ": " << v.dims_string() << " " << scalar_name(v.type) << ", aspect "
        << v.aspect_string() << ", gradient weights " << q8_triple(s.weights) << ", mag_shift " << int(s.mag_shift) << "\n";
    out << "   classification: classify_shift " << s.classify_shift << " (" << s.classify.size()
        << "-entry map): " << s.classification << "\n";
    out << "   materials:";
    for (size_t m = 0; m < s.materials.size(); ++m) {
        const vsh_material &mat = s.materials[m];
        out << (m ? ";" : "") << " " << m << " " << s.material_names[m] << " Ka " << fixed(mat.ka / double(VSH_UQ15_ONE), 3)
            << " Kd " << fixed(mat.kd / double(VSH_UQ15_ONE), 3) << " rgb(" << int(mat.r) << "," << int(mat.g) << ","
            << int(mat.b) << ") a " << int(mat.a);
    }
    out << "\n   voxels: " << v.voxels() << ", with non-zero gradient: " << nonzero << " ("
        << percent(nonzero, v.voxels()) << ")\n";
}

std::vector<uint32_t> normalize(const Scene &s, bool float_encoder)
{
    const vsh_volume view = s.volume.view();
    const vsh_normalize_params params = s.params();
    std::vector<uint32_t> packed(s.volume.voxels());
    if (float_encoder)
        check(vsh_normalize_float(&view, &params, packed.data(), packed.size()), "vsh_normalize_float", s.volume.name);
    else
        check(vsh_normalize(&view, &params, packed.data(), packed.size()), "vsh_normalize", s.volume.name);
    return packed;
}

struct Row {
    std::string kernel;
    std::string mults, ns;
    ErrorStats nl, rgb;
};

} // namespace

bool demo_volume(const Scene &scene, const DemoContext &ctx, std::ostream &out)
{
    const Volume &v = scene.volume;
    const std::string &name = v.name;
    const size_t n = v.voxels();
    const uint32_t mid_z = v.nz / 2;
    auto png = [&](const std::string &what) { return (ctx.out_dir / (name + "_" + what + ".png")).string(); };

    progress(name + ": float reference (GLM, double)");
    const Reference ref = compute_reference(scene, ctx.light->grid, ctx.sides);
    print_header(scene, ref.nonzero_count, out);
    write_slice_png(png("reference"), ref.exact.rgb, v.nx, v.ny, mid_z);

    progress(name + ": vsh_normalize (integer)");
    const std::vector<uint32_t> packed = normalize(scene, false);
    {
        progress(name + ": vsh_normalize_float");
        const std::vector<uint32_t> packed_float = normalize(scene, true);
        const CodeAgreement a = compare_codes(packed, packed_float);
        out << "   normalization, integer vs float encoder: " << a.identical << " of " << n
            << " voxels have identical (magnitude, phi, theta) codes (" << percent(a.identical, n)
            << "); max |difference|: magnitude " << a.max_magnitude << ", phi " << a.max_phi << ", theta "
            << a.max_theta << " (mod 256)";
        if (a.material_differs)
            out << "; material differs in " << a.material_differs << " voxels";
        out << "\n";
    }
    size_t zero_mismatch = 0, material_mismatch = 0;
    for (size_t i = 0; i < n; ++i) {
        zero_mismatch += (vsh_voxel_magnitude(packed[i]) != 0) != (ref.nonzero[i] != 0);
        material_mismatch += vsh_voxel_material(packed[i]) != ref.material[i];
    }
    if (zero_mismatch || material_mismatch)
        out << "   WARNING: the integer normalization disagrees with the reference: " << zero_mismatch
            << " voxels on zero/non-zero gradient, " << material_mismatch << " on the material\n";

    std::vector<Row> rows;
    Row floor_row;
    {
        progress(name + ": quantization floor (reference shading with code directions)");
        const FloatShading fl = compute_floor(scene, ref, packed, ctx.light->grid, ctx.sides);
        floor_row = {"floor (8+8 codes)", "-", "-", nl_errors(fl.nl, ref.exact.nl, ref.nonzero),
                     rgb_errors(fl.rgb, ref.exact.rgb, ref.nonzero)};
        write_slice_png(png("floor"), fl.rgb, v.nx, v.ny, mid_z);
    }

    const uint32_t nm = static_cast<uint32_t>(scene.materials.size());
    const size_t material_bytes = vsh::size_of(vsh_material_table_size, "vsh_material_table_size", nm);
    std::vector<uint32_t> material_table((material_bytes + 3) / 4);
    check(vsh_material_table_build(scene.materials.data(), nm, material_table.data(), material_bytes),
          "vsh_material_table_build", name);
    uint32_t table_rows = 0;
    check(vsh_material_table_rows(nm, &table_rows), "vsh_material_table_rows", name);
    out << "   material table: " << table_rows << " rows x " << VSH_MATERIAL_ROW_WORDS << " words ("
        << VSH_NL_LEVELS << " levels) = " << material_bytes << " bytes\n";

    const KernelInputs inputs{scene, packed, material_table, *ctx.tables, ctx.light->light, ctx.sides, ctx.runs};
    std::vector<uint32_t> rgba(n), rgba_counted(n);
    std::vector<double> nl;
    std::vector<std::string> notes;
    for (const std::string &k : kernel_names()) {
        progress(name + ": " + k + " (set up, count, " + std::to_string(ctx.runs) + " timed runs, errors, PNG)");
        const auto kernel = make_kernel(k, inputs);

        vsh_mul_count = 0;
        kernel->shade_counted(rgba_counted.data());
        const double mults = double(vsh_mul_count) / double(n);

        const double seconds = median_seconds(ctx.runs, [&] { kernel->shade(rgba.data()); });
        if (rgba != rgba_counted) {
            size_t differ = 0;
            for (size_t i = 0; i < n; ++i)
                differ += rgba[i] != rgba_counted[i];
            notes.push_back("WARNING: " + k + ": counted and plain kernels differ in " + std::to_string(differ) + " voxels");
        }
        kernel->nl(nl);

        rows.push_back({k, fixed(mults, 2), fixed(seconds * 1e9 / double(n), 2), nl_errors(nl, ref.exact.nl, ref.nonzero),
                        rgb_errors(rgba, ref.exact.rgb, ref.nonzero)});
        if (!kernel->note().empty())
            notes.push_back(kernel->note());
        write_slice_png(png(k), rgba, v.nx, v.ny, mid_z);
    }
    rows.push_back(floor_row);

    const double floor_rmse = floor_row.nl.rmse;
    auto ratio = [&](const ErrorStats &e) { return floor_rmse > 0.0 ? e.rmse / floor_rmse : 0.0; };
    TextTable table({"kernel", "mults/voxel", "ns/voxel", "RMSE N·L", "max N·L", "RMSE RGB", "max RGB",
                     "ratio RMSE/floor"});
    for (const Row &r : rows)
        table.add({r.kernel, r.mults, r.ns, fixed(r.nl.rmse, 6), fixed(r.nl.max, 6), fixed(r.rgb.rmse, 4),
                   fixed(r.rgb.max, 0), floor_rmse > 0.0 ? fixed(ratio(r.nl), 3) : "-"});
    out << "   errors over the " << ref.nonzero_count << " voxels with non-zero gradient, against the float reference; "
        << "ns/voxel: median of " << ctx.runs << (ctx.runs == 1 ? " run\n" : " runs\n");
    table.print(out);
    for (const std::string &note : notes)
        out << "   " << note << "\n";

    bool ok = true;
    std::string worst;
    double worst_ratio = 0.0;
    for (const Row &r : rows) {
        if (!is_table_kernel(r.kernel))
            continue;
        if (r.nl.rmse > floor_tolerance * floor_rmse)
            ok = false;
        if (ratio(r.nl) >= worst_ratio) {
            worst_ratio = ratio(r.nl);
            worst = r.kernel;
        }
    }
    out << "   check: every table kernel's RMSE N·L <= " << fixed(floor_tolerance, 2) << " x the floor's ("
        << fixed(floor_rmse, 6) << "): " << (ok ? "yes" : "NO") << " (largest ratio " << fixed(worst_ratio, 3)
        << ", " << worst << ")\n";
    out << "   images: " << png("<kernel>") << " for " << kernel_names().size()
        << " kernels, plus reference and floor; slice z = " << mid_z << "\n\n";
    out.flush();
    return ok;
}

} // namespace vsh
