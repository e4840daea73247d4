// cmd_tradeoff.hpp - `vsh tradeoff`: its options, how it registers with CLI11, how it runs.
#pragma once

#include <cstddef>
#include <string>

#include <CLI/CLI.hpp>

namespace vsh {

struct TradeoffOptions {
    std::string volumes = "sphere,phantom,cthead";
    std::string shared_dir; // empty: $VSH_SHARED_DIR, else ../shared
    std::string light = "0.3,0.5,0.81";
    bool two_sided = false;
    bool quick = false;      // small volumes (sphere 48^3, phantom 64x64x28), 3 runs, 128x128 renders, no CT head
    int runs = 5;
    int render_size = 256;
    size_t trace_voxels = 16384;
    uint32_t cache_slices = 8;
    int miss_penalty = 6;
    bool no_octa = false;
    bool no_target = false;
    bool check = false;      // fail when an invariant of the figures does not hold (make check)
    int jobs = 2;
    std::string build = "build";
    std::string qemu = "qemu-mips";
    bool json = false;
    std::string json_file;
    std::string plot;
};

CLI::App *add_tradeoff_command(CLI::App &app, TradeoffOptions &options);
void run_tradeoff(const TradeoffOptions &options);

} // namespace vsh
