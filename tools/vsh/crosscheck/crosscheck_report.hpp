// crosscheck_report.hpp - the cross-check's output: readable tables, or the same figures as one JSON document.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "crosscheck/crosscheck.hpp"

namespace vsh {

// What the whole run was made with.
struct RunInfo {
    const LightSetup *light = nullptr;
    vsh_sides sides = VSH_ONE_SIDED;
    int runs = 0;
    size_t trace_voxels = 0;
    bool target = false;
    r3000::CostModel model;
    std::vector<std::string> skipped; // volumes asked for but not found
};

void print_report(std::ostream &out, const RunInfo &info, const std::vector<VolumeFigures> &volumes,
                  const SharedFigures &shared, const std::vector<std::string> &failures);

void write_json(std::ostream &out, const RunInfo &info, const std::vector<VolumeFigures> &volumes,
                const SharedFigures &shared, const std::vector<std::string> &failures);

} // namespace vsh
