// cmd_tables.hpp - `vsh tables -o tables.png`: the paper's fig. 3, the F and G tables drawn as images.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace vsh {

struct TablesOptions {
    std::string output;
};

CLI::App *add_tables_command(CLI::App &app, TablesOptions &options);
void run_tables(const TablesOptions &options);

} // namespace vsh
