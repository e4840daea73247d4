// commands.hpp - the vsh subcommands: their option sets, how each registers with CLI11, how each runs.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace vsh {

struct GenOptions {
    std::string kind;   // sphere | phantom
    std::string output; // raw file
    std::string endian = "little";
};
CLI::App *add_gen_command(CLI::App &app, GenOptions &options);
void run_gen(const GenOptions &options);

struct DemoOptions {
    std::string out_dir = "build/demo";
    int runs = 7;
    CLI::Option *runs_option = nullptr; // to tell an explicit --runs from the default
    bool quick = false;
    std::string shared_dir; // empty: $VSH_SHARED_DIR, else ../shared
    bool two_sided = false;
    std::string light = "0.3,0.5,0.81";
    std::string raw, dims, type, endian = "little", aspect = "1:1:1";
    std::string volumes = "sphere,phantom,cthead";
};
CLI::App *add_demo_command(CLI::App &app, DemoOptions &options);
void run_demo(const DemoOptions &options);

} // namespace vsh
