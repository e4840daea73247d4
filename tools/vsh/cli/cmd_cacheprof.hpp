// cmd_cacheprof.hpp - `vsh cacheprof`: its options, how it registers with CLI11, how it runs.
#pragma once

#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

namespace vsh {

struct CacheprofOptions {
    std::string volumes = "sphere,cthead";
    std::string shared_dir; // empty: $VSH_SHARED_DIR, else ../shared (as vsh demo)
    std::string raw, dims, type, endian = "little", aspect = "1:1:1";
    std::string light = "0.3,0.5,0.81";
    int sweep = 0;          // > 0: that many light directions instead of --light
    bool two_sided = false;
    uint32_t slices = 0;    // 0: every slice
    std::string placement = "both";
    std::string layouts = "paper768,paper128,quarter,lut,trad_fixed,trad_float";
    double miss_penalty = 6.0;
    double refill_word = 1.0; // cycles per further word of a multi-word line fill (a 16 B line has 3 more)
    std::string base_cycles; // LAYOUT=N,... over the defaults
    bool json = false;
    std::string plot;        // PNG path, empty: none
    int jobs = 0;            // threads; 0: one per core
};

CLI::App *add_cacheprof_command(CLI::App &app, CacheprofOptions &options);
void run_cacheprof(const CacheprofOptions &options);

} // namespace vsh
