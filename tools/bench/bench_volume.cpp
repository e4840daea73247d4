// bench_volume.cpp - building a benchmark volume: read or generate, classify, normalize, exact normals, reference.
#include "bench_volume.hpp"

#include <cstdlib>
#include <system_error>
#include <utility>

#include "base/error.hpp"
#include "io/generate.hpp"
#include "progress_line.hpp"
#include "io/raw_io.hpp"

namespace vsh::bench {
namespace {

BenchVolume prepare(std::string label, std::string source, Volume volume, const LightSetup &light)
{
    BenchVolume b;
    b.label = std::move(label);
    b.source = std::move(source);
    b.scene = make_scene(std::move(volume));
    const Volume &v = b.scene.volume;
    const vsh_volume view = v.view();
    const vsh_normalize_params params = b.scene.params();
    const size_t n = v.voxels();

    progress_line(b.label + ": vsh_normalize (integer, the table kernels' voxels)");
    b.packed.resize(n);
    check(vsh_normalize(&view, &params, b.packed.data(), n), "vsh_normalize", b.label);

    const uint32_t nm = b.n_materials();
    const size_t table_bytes = vsh::size_of(vsh_material_table_size, "vsh_material_table_size", nm);
    b.material_table.assign((table_bytes + 3) / 4, 0);
    check(vsh_material_table_build(b.scene.materials.data(), nm, b.material_table.data(), table_bytes),
          "vsh_material_table_build", b.label);

    progress_line(b.label + ": exact unit normals (float and Q15, the traditional kernels' voxels)");
    b.float_voxels.resize(n);
    check(vsh_trad_voxels_float(&view, &params, b.float_voxels.data(), n), "vsh_trad_voxels_float", b.label);
    b.q15_voxels.resize(n);
    check(vsh_trad_voxels_q15(&view, &params, b.q15_voxels.data(), n), "vsh_trad_voxels_q15", b.label);

    progress_line(b.label + ": float reference (GLM, double, exact gradient normals)");
    b.reference = compute_reference(b.scene, light.grid, VSH_ONE_SIDED);
    const FloatShading quantized = compute_floor(b.scene, b.reference, b.packed, light.grid, VSH_ONE_SIDED);
    b.quantization_nl = nl_errors(quantized.nl, b.reference.exact.nl, b.reference.nonzero);
    return b;
}

} // namespace

std::string shared_folder(const std::string &given)
{
    if (!given.empty())
        return given;
    if (const char *env = std::getenv("VSH_SHARED_DIR"); env && *env)
        return env;
    return "../shared";
}

std::filesystem::path cthead_file(const std::filesystem::path &shared)
{
    return shared / "data" / "cthead" / "cthead_256x256x113_int16be.raw";
}

BenchVolume load_sphere(const LightSetup &light)
{
    progress_line("sphere: generating 128^3");
    return prepare("sphere", "generated (tools/vsh/io/generate.cpp make_sphere)", make_sphere(), light);
}

BenchVolume load_head(const std::filesystem::path &shared, const LightSetup &light)
{
    const std::filesystem::path file = cthead_file(shared);
    std::error_code ec;
    if (std::filesystem::exists(file, ec)) {
        progress_line("cthead: reading " + file.string());
        Volume v = read_raw(file.string(), "cthead", {256, 256, 113}, VSH_SCALAR_S16, ByteOrder::big, {1.0, 1.0, 2.0});
        return prepare("cthead", file.string(), std::move(v), light);
    }
    progress_line("cthead: " + file.string() + " not found; using the generated head phantom instead");
    return prepare("phantom", "generated (tools/vsh/io/generate.cpp make_phantom); " + file.string() + " was absent",
                   make_phantom(), light);
}

} // namespace vsh::bench
