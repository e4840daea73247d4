// tradeoff_target.hpp - the MIPS half of `vsh tradeoff`: every configuration's kernel traced under qemu, costed by the R3000 model.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "mips/r3000_model.hpp"
#include "tradeoff/tradeoff.hpp"
#include "tradeoff/tradeoff_measure.hpp"

namespace vsh {

struct TradeoffTarget {
    std::filesystem::path build = "build"; // holds tradeoff/r3000-be/variant_runner and crosscheck/r3000-be/
    std::string qemu = "qemu-mips";
    int jobs = 2;
    r3000::CostModel model;
};

// Runs every job (tradeoff_measure.hpp) under qemu - the variants and the octahedral LUT through
// tools/tradeoff/variant_runner, trad_fixed and trad_float through the cross-check's runners -
// and fills each configuration's core cycles, executed multiplications, host = qemu and
// modelled R3000 cycles (core + misses x penalty) on that volume.  Throws Error when a runner is
// missing; a failed run is recorded as a note and its figures stay unmeasured.
void run_tradeoff_target(const TradeoffTarget &target, const std::vector<TargetJob> &jobs,
                         std::vector<ConfigResult> &results, std::vector<std::string> &notes);

} // namespace vsh
