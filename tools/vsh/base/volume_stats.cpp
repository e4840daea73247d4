// volume_stats.cpp - value histogram, percentiles and Otsu's threshold of a volume.
#include "base/volume_stats.hpp"

#include <algorithm>
#include <cmath>

namespace vsh {

ValueStats value_stats(const Volume &volume)
{
    ValueStats s;
    s.base = scalar_min(volume.type);
    s.counts.assign(static_cast<size_t>(scalar_max(volume.type) - s.base) + 1u, 0);
    s.lowest = scalar_max(volume.type);
    s.highest = s.base;
    double sum = 0.0;
    for (size_t i = 0; i < volume.voxels(); ++i) {
        const int32_t v = volume.get(i);
        ++s.counts[static_cast<size_t>(v - s.base)];
        s.lowest = std::min(s.lowest, v);
        s.highest = std::max(s.highest, v);
        sum += v;
    }
    s.total = volume.voxels();
    s.mean = s.total ? sum / double(s.total) : 0.0;
    if (s.total == 0)
        s.lowest = s.highest = 0;
    return s;
}

int32_t ValueStats::percentile(double p) const
{
    const double need = std::clamp(p, 0.0, 100.0) / 100.0 * double(total);
    uint64_t seen = 0;
    for (size_t i = 0; i < counts.size(); ++i) {
        seen += counts[i];
        if (counts[i] > 0 && double(seen) >= need)
            return base + static_cast<int32_t>(i);
    }
    return highest;
}

OtsuSplit otsu(const ValueStats &s)
{
    OtsuSplit out;
    out.threshold = s.lowest;
    out.mean_below = out.mean_above = s.mean;
    if (s.total == 0 || s.lowest == s.highest)
        return out;
    const double n = double(s.total);
    double total_var = 0.0;
    for (size_t i = 0; i < s.counts.size(); ++i)
        if (s.counts[i]) {
            const double d = double(s.base + int64_t(i)) - s.mean;
            total_var += double(s.counts[i]) * d * d;
        }
    total_var /= n;
    // Running sums over "value <= t": count and sum of values.
    double count_below = 0.0, sum_below = 0.0, best = -1.0;
    const double sum_all = s.mean * n;
    for (int32_t t = s.lowest; t < s.highest; ++t) {
        const double c = double(s.counts[static_cast<size_t>(t - s.base)]);
        count_below += c;
        sum_below += c * t;
        const double count_above = n - count_below;
        if (count_below == 0.0 || count_above == 0.0)
            continue;
        const double m0 = sum_below / count_below, m1 = (sum_all - sum_below) / count_above;
        const double between = count_below / n * count_above / n * (m1 - m0) * (m1 - m0);
        if (between > best) {
            best = between;
            out.threshold = t;
            out.mean_below = m0;
            out.mean_above = m1;
        }
    }
    out.separability = total_var > 0.0 ? std::clamp(best / total_var, 0.0, 1.0) : 0.0;
    return out;
}

} // namespace vsh
