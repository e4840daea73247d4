// report.hpp - the printed summary after the benchmark run: per-volume tables, light moves, crossovers, targets, README table.
#pragma once

#include <ostream>
#include <string>

#include "analysis.hpp"
#include "machine.hpp"

namespace vsh::bench {

struct RunInfo {
    Machine machine;
    Plan plan;
    std::string build;       // how the benchmark and the library were compiled
    std::string light;       // the headline light, as snapped
    std::string light_path;  // the scenario's lights
    std::string simd_report; // what tools/bench/simd-report.sh found in trad_float's object (may be empty)
    std::string volpack;     // how VolPack was set up
};

void print_report(std::ostream &out, const Analysis &analysis, const Collector &collector, const RunInfo &info);

} // namespace vsh::bench
