// cmd_rings.hpp - `vsh rings IMAGE.png...`: the ring metric (ring_metric.hpp) of rendered images, one line each.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace vsh {

struct RingsOptions {
    std::vector<std::string> images;
    std::string reference; // empty: no reference
};

CLI::App *add_rings_command(CLI::App &app, RingsOptions &options);
void run_rings(const RingsOptions &options);

} // namespace vsh
