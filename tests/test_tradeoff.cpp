// test_tradeoff.cpp - the trade-off's Pareto front on known points, the configuration list, and the JSON document's shape.
#include <cmath>
#include <cstdarg>
#include <cstddef>
#include <csetjmp>
#include <cstdint>
#include <string>
#include <vector>

#include "tradeoff/tradeoff.hpp"
#include "tradeoff/tradeoff_report.hpp"

// cmocka.h declares its functions without C linkage for C++, and defines fail(): after every C++ header.
extern "C" {
#include <cmocka.h>
}

using namespace vsh;

namespace {

void test_front_of_known_points(void **)
{
    // (cost, error): b dominates c; a and d are extremes; e equals b (both stay); f has a NaN.
    const std::vector<ParetoPoint> p = {{10, 1.0}, {20, 0.5}, {30, 0.6}, {50, 0.1}, {20, 0.5}, {5, NAN}, {60, 0.1}};
    const std::vector<bool> f = pareto_front(p);
    const std::vector<bool> want = {true, true, false, true, true, false, false};
    assert_int_equal(f.size(), want.size());
    for (size_t i = 0; i < want.size(); ++i)
        assert_int_equal(f[i], want[i]);
    assert_true(pareto_front({}).empty());
    assert_true(pareto_front({{1, 1}})[0]);
}

void test_configs_cover_the_matrix(void **)
{
    const std::vector<TradeoffConfig> c = tradeoff_configs(true);
    size_t spherical = 0, paper = 0;
    for (const TradeoffConfig &k : c) {
        spherical += k.family == "spherical";
        paper += k.paper;
        if (k.family == "spherical") {
            assert_non_null(k.ops);
            assert_non_null(k.traced);
            assert_int_equal(k.ops->angle_bits, k.angle_bits);
        }
    }
    assert_int_equal(spherical, 5 * 2 * 4); // A = 6..10, E = 8, 16, four layouts
    assert_int_equal(paper, 1);
    assert_int_equal(c.size(), spherical + 3);
    assert_non_null(variant_ops(8, 16));
    assert_null(variant_ops(11, 16));
}

void test_json_shape(void **)
{
    TradeoffRun run;
    run.volumes = {"sphere", "cthead"};
    run.headline = 1;
    for (const TradeoffConfig &c : tradeoff_configs(false)) {
        ConfigResult r{c, 1234, {}};
        for (const std::string &v : run.volumes) {
            VolumeFigures10 f;
            f.volume = v;
            f.rmse_nl = v == "cthead" ? 0.002 : 0.003;
            f.host_ns = 2.0;
            f.host_wall_ns = 4.5;
            f.r3000_cycles = c.family == "spherical" ? 50.0 : not_measured;
            r.volumes.push_back(f);
        }
        run.results.push_back(r);
    }
    mark_pareto(run.results);
    const nlohmann::json j = tradeoff_json(run);
    assert_true(j["configs"].is_array());
    assert_int_equal(j["configs"].size(), run.results.size());
    assert_string_equal(j["headline_volume"].get<std::string>().c_str(), "cthead");
    for (const nlohmann::json &c : j["configs"]) {
        for (const char *k : {"name", "angle_bits", "entry_bits", "layout", "table_bytes", "rmse_nl", "max_err_nl",
                              "host_ns_per_voxel", "r3000_cycles_per_voxel", "pareto"})
            assert_true(c.contains(k));
        assert_true(c["pareto"].is_boolean());
        assert_true(c["rmse_nl"].get<double>() == 0.002); // the headline volume's
        assert_int_equal(c["per_volume"].size(), 2);
        // the host column is CPU time; the wall-clock median of the same runs is kept beside it
        for (const nlohmann::json &v : c["per_volume"]) {
            assert_true(v["host_ns_per_voxel"].get<double>() == 2.0);
            assert_true(v["host_wall_ns_per_voxel"].get<double>() == 4.5);
        }
    }
    // an unmeasured cycle count is null, never a number, and never on the front
    for (const nlohmann::json &c : j["configs"])
        if (c["family"] == "trad_fixed") {
            assert_true(c["r3000_cycles_per_voxel"].is_null());
            assert_false(c["pareto"].get<bool>());
        }
}

} // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_front_of_known_points),
        cmocka_unit_test(test_configs_cover_the_matrix),
        cmocka_unit_test(test_json_shape),
    };
    return cmocka_run_group_tests_name("tradeoff", tests, nullptr, nullptr);
}
