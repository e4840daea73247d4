// crosscheck_target.hpp - the cross-check's MIPS half: which runner traces which kernel, the static counts, the qemu runs.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "crosscheck/crosscheck.hpp"
#include "mips/qemu_run.hpp"

namespace vsh {

struct TargetConfig {
    std::filesystem::path build = "build"; // holds r3000-be/obj/ and crosscheck/r3000-be/
    std::string cross = "mips-linux-gnu-";  // objdump prefix
    std::string qemu = "qemu-mips";
    int jobs = 2;                          // qemu runs at once
    r3000::CostModel model;
};

class Target {
public:
    // Finds the runners, their link maps and the kernel objects; throws Error saying to run
    // `make crosscheck` (or which file is missing) when they are not there.
    explicit Target(const TargetConfig &config);

    // Static counts, the kernel trace and the material-table trace of every kernel of v.
    void plan_volume(VolumeFigures &v);
    // Every layout's table build and one light move per kernel (from v's one-voxel job).
    void plan_shared(SharedFigures &s, const VolumeFigures &v, const LayoutTables &tables, const LightSetup &light,
                     vsh_sides sides);
    // The known-count probe over `elements` (self-test): its run and its object's static count.
    void plan_probe(TargetRun &run, uint32_t elements, uint32_t expected_fnv);
    StaticObject static_probe() const;
    // A run of the integer runner with these arguments, its trace filtered to these objects of
    // the runner's link map plus the markers (vsh plan-cost).
    void plan_runner(TargetRun &run, const std::vector<std::string> &runner_args, std::vector<std::string> objects,
                     double weight);
    // The static analysis of one of the library's MIPS objects (its functions by name, for example).
    StaticObject static_object(const std::string &object) const { return static_of(object); }
    // Runs everything planned, `jobs` at a time; each run's failure is recorded in its error.
    void run();

    const std::filesystem::path &work_dir() const { return work_; }

private:
    struct Job {
        TargetRun *run;
        std::vector<std::string> argv;
        double weight; // expected length, to start the longest first
    };
    void add_job(TargetRun &run, std::vector<std::string> runner_args, bool fp, const std::vector<std::string> &filter,
                 double weight);
    void execute(Job &job);
    StaticObject static_of(const std::string &object) const;
    uint64_t static_mults(const std::vector<std::string> &objects) const;

    TargetConfig cfg_;
    std::filesystem::path obj_dir_, xc_dir_, work_;
    std::filesystem::path runner_, runner_fp_;
    TextRanges ranges_, ranges_fp_; // object basename -> .text in the linked runner
    std::vector<Job> jobs_;
};

} // namespace vsh
