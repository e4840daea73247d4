// target_options.cpp - registering, checking and applying the MIPS target's flags of the commands that trace on qemu.
#include "cli/target_options.hpp"

#include "base/error.hpp"

namespace vsh {

void add_target_options(CLI::App *c, int &jobs, std::string &build, std::string &cross, std::string &qemu)
{
    c->add_option("--jobs", jobs, "qemu traces run at once")->capture_default_str();
    c->add_option("--build", build, "build folder (r3000-be/obj/, crosscheck/r3000-be/)")->capture_default_str();
    c->add_option("--cross", cross, "prefix of the MIPS binutils (objdump)")->capture_default_str();
    c->add_option("--qemu", qemu, "qemu user-mode emulator for big-endian MIPS")->capture_default_str();
}

void check_jobs(int jobs)
{
    if (jobs < 1 || jobs > 64)
        throw Error("--jobs", "must be 1 .. 64, got " + std::to_string(jobs));
}

TargetConfig target_config(const std::string &build, const std::string &cross, const std::string &qemu, int jobs)
{
    TargetConfig tc;
    tc.build = build;
    tc.cross = cross;
    tc.qemu = qemu;
    tc.jobs = jobs;
    return tc;
}

} // namespace vsh
