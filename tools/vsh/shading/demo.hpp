// demo.hpp - the demo's work on one volume: normalize, shade with every kernel, compare with the reference.
#pragma once

#include <filesystem>
#include <ostream>

#include "shading/layout_tables.hpp"
#include "shading/light_setup.hpp"
#include "shading/scene.hpp"

namespace vsh {

struct DemoContext {
    std::filesystem::path out_dir; // PNGs go here
    int runs = 7;                  // timed runs per kernel (median)
    vsh_sides sides = VSH_ONE_SIDED;
    const LightSetup *light = nullptr;
    const LayoutTables *tables = nullptr;
};

// Prints the volume's report and table to out; returns true when every table kernel's RMSE N.L
// is within 1.05 x the quantization floor's.
bool demo_volume(const Scene &scene, const DemoContext &context, std::ostream &out);

} // namespace vsh
