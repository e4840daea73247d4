// bench_volume.hpp - one benchmarked volume: its scene, every kernel's input arrays and the exact-normal reference.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "base/stats.hpp"
#include "shading/light_setup.hpp"
#include "shading/reference.hpp"
#include "shading/scene.hpp"

namespace vsh::bench {

struct BenchVolume {
    std::string label;  // "sphere", "cthead" or "phantom": the prefix of its benchmark names
    std::string source; // the file it was read from, or how it was generated
    Scene scene;

    // Inputs, all computed once before any timing.
    std::vector<uint32_t> packed;               // vsh_normalize (integer): the table kernels and the floor read these
    std::vector<uint32_t> material_table;       // vsh_material_table_build for the scene's materials
    std::vector<vsh_float_voxel> float_voxels;  // exact unit normals in float: trad_float's input, VolPack encodes them
    std::vector<vsh_trad_voxel> q15_voxels;     // exact unit normals in Q15: trad_fixed's input

    // The float reference (tools/vsh/shading/reference.cpp, GLM, double) at the headline light: exact gradient
    // normals, and the 8+8-bit quantization floor (the reference with each normal replaced by its codes).
    Reference reference;
    ErrorStats quantization_nl;

    size_t voxels() const { return scene.volume.voxels(); }
    uint32_t n_materials() const { return static_cast<uint32_t>(scene.materials.size()); }
};

// The paper's soft sphere, 128^3 (tools/vsh/io/generate.cpp).
BenchVolume load_sphere(const LightSetup &light);

// The CT head (256x256x113 s16 big-endian, spacing 1:1:2) from <shared>/data/cthead/, or the generated
// head phantom of the same size when that file is absent.
BenchVolume load_head(const std::filesystem::path &shared, const LightSetup &light);

// The shared folder: `given` if not empty, else $VSH_SHARED_DIR if set, else ../shared.
std::string shared_folder(const std::string &given);

// <shared>/data/cthead/cthead_256x256x113_int16be.raw
std::filesystem::path cthead_file(const std::filesystem::path &shared);

} // namespace vsh::bench
