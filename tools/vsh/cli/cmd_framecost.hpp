// cmd_framecost.hpp - `vsh framecost`: its options, how it registers with CLI11, how it runs.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace vsh {

struct FrameCostOptions {
    std::string build = "build";
    std::string qemu = "qemu-mips";
    std::string json_file;
    int jobs = 2;
};

CLI::App *add_framecost_command(CLI::App &app, FrameCostOptions &options);
void run_framecost(const FrameCostOptions &options);

} // namespace vsh
