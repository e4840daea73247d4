// demo.hpp - the demo's work on one volume: normalize, shade with every kernel, compare with the reference.
#pragma once

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

#include "layout_tables.hpp"
#include "light_setup.hpp"
#include "scene.hpp"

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

// The volumes the demo (and the cross-check) can be pointed at, from cmd_demo.cpp.
// The shared folder: explicit_dir if given, else $VSH_SHARED_DIR, else ../shared.
std::filesystem::path shared_dir(const std::string &explicit_dir);
// The CT head of the paper's fig. 6 inside the shared folder, and reading it (s16 big-endian, 1:1:2).
std::filesystem::path cthead_path(const std::filesystem::path &shared);
Volume read_cthead(const std::filesystem::path &file);

// --raw FILE --dims --type --endian --aspect, as the option strings.
struct RawVolumeArgs {
    std::string raw, dims, type, endian, aspect;
    std::string header_bytes; // --header-bytes N: skipped before the samples (empty: 0)
};
// The --raw volume (checked and read), nothing without --raw; throws Error naming the option at fault.
std::optional<Volume> read_raw_option(const RawVolumeArgs &args);

} // namespace vsh
