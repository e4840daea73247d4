// commands.hpp - the vsh subcommands: their option sets, how each registers with CLI11, how each runs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/cmd_tradeoff.hpp"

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
    bool no_figures = false; // figures 3, 5 and 6 of the paper (figures.hpp) unless --no-figures
};
CLI::App *add_demo_command(CLI::App &app, DemoOptions &options);
void run_demo(const DemoOptions &options);

struct CrosscheckOptions {
    std::string volumes = "sphere,cthead";
    std::string kernels;    // empty: every kernel
    std::string shared_dir; // empty: $VSH_SHARED_DIR, else ../shared
    std::string raw, dims, type, endian = "little", aspect = "1:1:1";
    std::string light = "0.3,0.5,0.81";
    bool two_sided = false;
    int runs = 11;
    size_t trace_voxels = 65536;
    int miss_penalty = 6;
    int refill_word = 1; // cycles per further word of a 16-byte block refill
    uint32_t cache_slices = 8; // slices the data-cache simulator shades (0: all)
    bool no_cache_sim = false;
    int jobs = 2;
    std::string build = "build";
    std::string cross = "mips-linux-gnu-";
    std::string qemu = "qemu-mips";
    bool no_target = false;
    bool json = false;
    std::string json_file;
    bool self_test = false;
    bool garbage = false; // adds a kernel that returns noise (the self-test's failure case)
};
CLI::App *add_crosscheck_command(CLI::App &app, CrosscheckOptions &options);
void run_crosscheck(const CrosscheckOptions &options);
// `vsh crosscheck --self-test` (crosscheck_selftest.cpp): throws Error when a test fails.
void run_crosscheck_selftest(const CrosscheckOptions &options);

} // namespace vsh
