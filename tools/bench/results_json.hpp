// results_json.hpp - build/bench/results.json: kernels, light_move, crossovers, targets, machine; written atomically.
#pragma once

#include <filesystem>

#include "report.hpp"

namespace vsh::bench {

// Writes the JSON to a temporary name beside `path` and renames it into place.
void write_results_json(const std::filesystem::path &path, const Analysis &analysis, const Collector &collector,
                        const RunInfo &info);

} // namespace vsh::bench
