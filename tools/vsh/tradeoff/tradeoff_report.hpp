// tradeoff_report.hpp - `vsh tradeoff`'s outputs: the text table, the JSON document, the error-against-time plot.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tradeoff/tradeoff.hpp"

namespace vsh {

struct TradeoffRun {
    std::vector<ConfigResult> results;
    std::vector<std::string> volumes;
    size_t headline = 0;  // index of the volume the top-level figures and the plot use
    int miss_penalty = 6; // cycles per data-cache miss in the R3000 model
    bool target = false;  // the MIPS traces ran
    std::vector<std::string> notes;
};

// Every configuration on every volume, then the Pareto fronts of the headline volume.
void print_tradeoff(const TradeoffRun &run, std::ostream &out);

// {"headline_volume", "volumes", "miss_penalty", "configs": [{name, family, angle_bits,
// entry_bits, layout, table_bytes, rmse_nl, max_err_nl, psnr_db, host_ns_per_voxel,
// r3000_cycles_per_voxel, multiplications_per_voxel, pareto, pareto_host, paper, per_volume: [...]}]}
// The top-level figures are the headline volume's; `pareto` is the front over (modelled R3000
// cycles, RMSE N.L), `pareto_host` over (host ns, RMSE N.L).  NaN (not measured) is null.
nlohmann::json tradeoff_json(const TradeoffRun &run);

// RMSE N.L (log scale) against modelled R3000 cycles per voxel, and against host ns per voxel,
// on the headline volume: one point per configuration, coloured by table size, the fronts drawn.
void write_tradeoff_plot(const TradeoffRun &run, const std::string &path);

} // namespace vsh
