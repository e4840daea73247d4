// cmd_info.hpp - `vsh info FILE [--json]`: what a volume holds, and what `vsh render --preset auto` would do with it.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace vsh {

struct InfoOptions {
    std::vector<std::string> inputs;
    std::string dims, type, endian = "little", aspect, header_bytes, shared_dir;
    bool json = false;
};

CLI::App *add_info_command(CLI::App &app, InfoOptions &options);
void run_info(const InfoOptions &options);

} // namespace vsh
