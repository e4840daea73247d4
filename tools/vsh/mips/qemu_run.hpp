// qemu_run.hpp - what the cross-check's and the trade-off's qemu traces share: link-map ranges, -dfilter, "xc" reports, a pool.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace vsh {

// Object basename -> (start address, size) of its .text in a linked runner.
using TextRanges = std::map<std::string, std::pair<uint64_t, uint64_t>>;

// The non-empty ".text 0x00402390 0x230 path/lib.a(object.o)" input sections of a GNU ld map,
// by object basename.  Throws Error when the map cannot be read, saying to run `make_target`.
TextRanges read_text_ranges(const std::filesystem::path &map, const std::string &make_target);

// qemu's -dfilter value for these objects: "0xSTART+0xSIZE,...".  Throws Error naming the
// object (and runner's map) when one is not among the ranges.
std::string dfilter_of(const TextRanges &ranges, const std::vector<std::string> &objects,
                       const std::filesystem::path &runner);

// The "xc KEY VALUE" lines a runner wrote to its stdout file: "xc error ..." apart, the rest by key
// (the last of a key wins).
struct RunnerReport {
    std::map<std::string, std::string> values;
    std::string error; // empty unless the runner reported one
};
RunnerReport read_runner_report(const std::filesystem::path &stdout_file);

// Calls job(i) for every i < count on min(jobs, count) threads (at least one), each taking the
// next index, and returns when all are done.
void run_in_parallel(size_t count, int jobs, const std::function<void(size_t)> &job);

} // namespace vsh
