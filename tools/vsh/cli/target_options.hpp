// target_options.hpp - the MIPS target's flags shared by `vsh crosscheck` and `vsh plan-cost`: --jobs, --build, --cross, --qemu.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "crosscheck/crosscheck_target.hpp"

namespace vsh {

// Adds --jobs, --build, --cross and --qemu to c, in that order, each showing its default.
void add_target_options(CLI::App *c, int &jobs, std::string &build, std::string &cross, std::string &qemu);

// Throws Error("--jobs", ...) unless 1 <= jobs <= 64 (qemu runs at once).
void check_jobs(int jobs);

// The Target's configuration from the flags; the cost model keeps its defaults.
TargetConfig target_config(const std::string &build, const std::string &cross, const std::string &qemu, int jobs);

} // namespace vsh
