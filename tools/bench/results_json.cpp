// results_json.cpp - the analysis as nlohmann::json, through an AtomicFile.
#include "results_json.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "json_file.hpp"

namespace vsh::bench {
namespace {

using nlohmann::json;

json spread(const Spread &s, double scale)
{
    return {{"median", s.median * scale}, {"mean", s.mean * scale}, {"stddev", s.stddev * scale},
            {"min", s.min * scale},       {"max", s.max * scale},   {"cv", s.cv}};
}

json errors(const ErrorStats &e) { return {{"rmse", e.rmse}, {"max", e.max}, {"samples", e.samples}}; }

json kernel(const KernelRow &k)
{
    json j = {{"volume", k.volume},
              {"name", k.name},
              {"family", k.family},
              {"timed", k.timed},
              {"ns_per_voxel", k.shade.per_voxel.median},
              {"ns_per_voxel_spread", spread(k.shade.per_voxel, 1.0)},
              {"wall_s_per_pass_spread", spread(k.shade.wall_seconds, 1.0)},
              {"fraction_of_floor", k.fraction_of_floor},
              {"fraction_of_lookup_floor", k.fraction_of_lookup_floor},
              {"repetitions", k.shade.repetitions},
              {"iterations_per_repetition", k.shade.iterations},
              {"ns_per_voxel_samples", k.shade.samples_ns}};
    if (k.accuracy.has_nl) {
        j["rmse_nl"] = k.accuracy.nl.rmse;
        j["max_nl"] = k.accuracy.nl.max;
        j["rgb_errors"] = errors(k.accuracy.rgb);
    } else {
        j["rmse_nl"] = nullptr;
    }
    return j;
}

json move(const MoveRow &m)
{
    return {{"volume", m.volume},
            {"name", m.name},
            {"family", m.family},
            {"total_s", m.scenario.seconds.median},
            {"total_s_spread", spread(m.scenario.seconds, 1.0)},
            {"total_wall_s_spread", spread(m.scenario.wall_seconds, 1.0)},
            {"rebuilds", m.rebuilds},
            {"one_move_us", m.one_move.seconds.median * 1e6},
            {"one_move_us_spread", spread(m.one_move.seconds, 1e6)},
            {"model_total_s", m.model_s},
            {"repetitions", m.scenario.repetitions},
            {"ns_per_voxel_shaded_samples", m.scenario.samples_ns}};
}

json crossover(const Crossover &c)
{
    json j = {{"volume", c.volume},
              {"per_light", c.per_light},
              {"never_rebuilt", c.never},
              {"rebuild_us", c.rebuild_s * 1e6},
              {"per_light_ns_per_voxel", c.per_light_ns},
              {"never_ns_per_voxel", c.never_ns},
              {"exists", c.exists},
              {"volume_voxels", c.volume_voxels},
              {"verdict", c.verdict}};
    j["n_star_voxels"] = c.exists ? json(c.n_star) : json(nullptr);
    j["n_star_cube_side"] = c.exists ? json(c.side) : json(nullptr);
    return j;
}

} // namespace

void write_results_json(const std::filesystem::path &path, const Analysis &a, const Collector &collector,
                        const RunInfo &info)
{
    json j;
    j["machine"] = {{"cpu_model", info.machine.cpu_model},
                    {"cpu_id", info.machine.cpu_id},
                    {"simd_flags", info.machine.cpu_flags},
                    {"logical_cpus", info.machine.logical_cpus},
                    {"mhz", collector.mhz},
                    {"frequency_scaling", collector.scaling},
                    {"caches", collector.caches},
                    {"load_average", collector.load_average},
                    {"kernel", info.machine.kernel},
                    {"compiler", info.machine.compiler},
                    {"date_utc", info.machine.date_utc}};
    j["build"] = info.build;
    j["timing"] = {{"repetitions", info.plan.repetitions},
                   {"min_time_s", info.plan.min_time},
                   {"light_move_repetitions", info.plan.move_repetitions},
                   {"interleaved", true},
                   {"clock", "process CPU time (wall time kept as *_wall_*)"}};
    j["light"] = info.light;
    j["volpack_setup"] = info.volpack;

    json volumes = json::array();
    for (const VolumeSummary &v : a.volumes)
        volumes.push_back({{"name", v.label},
                           {"source", v.source},
                           {"dims", v.dims},
                           {"spacing", v.aspect},
                           {"voxels", v.voxels},
                           {"nonzero_gradient_voxels", v.nonzero},
                           {"rmse_nl_8plus8_codes", v.quantization_rmse},
                           {"max_nl_8plus8_codes", v.quantization_max},
                           {"rmse_nl_volpack_13bit", v.volpack.nl.rmse},
                           {"max_nl_volpack_13bit", v.volpack.nl.max},
                           {"volpack_codes_used", v.volpack.codes_used},
                           {"volpack_table_vs_decode_max", v.volpack.table_vs_decode},
                           {"notes", v.notes}});
    j["volumes"] = volumes;

    json kernels = json::array();
    for (const KernelRow &k : a.kernels)
        kernels.push_back(kernel(k));
    j["kernels"] = kernels;

    json moves = json::array();
    for (const MoveRow &m : a.moves)
        moves.push_back(move(m));
    json crossovers = json::array();
    for (const Crossover &c : a.crossovers)
        crossovers.push_back(crossover(c));
    j["light_move"] = {{"directions", light_moves},
                       {"path", info.light_path},
                       {"methods", moves},
                       {"crossover", crossovers}};

    json targets = json::array();
    for (const Target &t : a.targets)
        targets.push_back({{"target", t.name}, {"met", t.met}, {"informative", t.informative}, {"measured", t.measured}});
    j["targets"] = targets;
    j["trad_float_simd"] = info.simd_report;

    write_json_file(path, j);
}

} // namespace vsh::bench
