// tradeoff_pareto.cpp - the Pareto front of (cost, error) points, and marking it on every volume's figures.
#include <cmath>
#include <cstddef>

#include "tradeoff/tradeoff.hpp"

namespace vsh {

std::vector<bool> pareto_front(const std::vector<ParetoPoint> &points)
{
    std::vector<bool> front(points.size(), false);
    auto valid = [](const ParetoPoint &p) { return !std::isnan(p.cost) && !std::isnan(p.error); };
    for (size_t i = 0; i < points.size(); ++i) {
        if (!valid(points[i]))
            continue;
        bool dominated = false;
        for (size_t j = 0; j < points.size() && !dominated; ++j) {
            if (j == i || !valid(points[j]))
                continue;
            const ParetoPoint &a = points[j], &b = points[i];
            dominated = a.cost <= b.cost && a.error <= b.error && (a.cost < b.cost || a.error < b.error);
        }
        front[i] = !dominated;
    }
    return front;
}

void mark_pareto(std::vector<ConfigResult> &results)
{
    if (results.empty())
        return;
    const size_t volumes = results.front().volumes.size();
    for (size_t v = 0; v < volumes; ++v) {
        std::vector<ParetoPoint> r3000, host;
        for (const ConfigResult &r : results) {
            const VolumeFigures10 &f = r.volumes[v];
            r3000.push_back({f.r3000_cycles, f.rmse_nl});
            host.push_back({f.host_ns, f.rmse_nl});
        }
        const std::vector<bool> a = pareto_front(r3000), b = pareto_front(host);
        for (size_t i = 0; i < results.size(); ++i) {
            results[i].volumes[v].pareto_r3000 = a[i];
            results[i].volumes[v].pareto_host = b[i];
        }
    }
}

} // namespace vsh
