// accuracy.hpp - every method's N.L and RGB error against the exact-normal float reference, and bit-agreement checks.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "registry.hpp"
#include "base/stats.hpp"

namespace vsh::bench {

struct Accuracy {
    bool has_nl = false;
    ErrorStats nl;  // |N.L - exact max(0, N.L)|, over the voxels with a non-zero gradient
    ErrorStats rgb; // |channel - reference channel| in 0..255 steps, the same voxels, R, G, B
};

struct AccuracyReport {
    std::map<std::string, Accuracy> by_method;
    std::vector<std::string> notes; // agreement checks, one line each
};

// Shades the volume once with every method at `light` (untimed) and compares with the reference.
AccuracyReport measure_accuracy(VolumeRun &run, const LightSetup &light);

} // namespace vsh::bench
