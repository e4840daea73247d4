// volume_stats.hpp - a volume's value histogram, range, percentiles and Otsu threshold (for presets and `vsh info`).
#pragma once

#include <cstdint>
#include <vector>

#include "base/volume.hpp"

namespace vsh {

struct ValueStats {
    int32_t lowest = 0, highest = 0;
    int32_t base = 0;               // the value of histogram[0]: the type's minimum
    std::vector<uint64_t> counts;   // one bin per value of the type
    uint64_t total = 0;
    double mean = 0.0;

    // The smallest value v with at least p percent of the samples at or below it (p in 0 .. 100).
    int32_t percentile(double p) const;
};

ValueStats value_stats(const Volume &volume);

// Otsu's threshold: the split "value <= threshold" against "value > threshold" that maximises the
// between-class variance; the class means and the separability (between-class over total
// variance, 0 .. 1).  A volume of one value: threshold = that value, separability 0.
struct OtsuSplit {
    int32_t threshold = 0;
    double mean_below = 0.0, mean_above = 0.0;
    double separability = 0.0;
};
OtsuSplit otsu(const ValueStats &stats);

} // namespace vsh
