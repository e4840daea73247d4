// ring_metric.hpp - a number per rendered image for its "wood-grain" contour rings: the fine detail left on smooth surfaces.
//
// Rings are contour lines of the depth at which rays reach opacity; on a smooth surface
// they are the only fine-scale structure of the image.  The detail d of a pixel is its
// luminance (8-bit levels) minus the image's Gaussian blur there (sigma 2 pixels, radius
// 6), taken only at pixels whose whole 13 x 13 neighbourhood is covered by the object (not
// black), so the silhouette against the background does not count.  The ring metric is
// the 90th percentile of |d|: rings cover much of a surface, while a few genuine edges
// (the phantom's eyes) stay in the top 10 % and barely move it; the RMS of d, which they
// do move, is given too.  A smooth shading gives a few hundredths of a level; steps of a
// few levels every few pixels give one or more.  Genuine detail everywhere (the CT head's
// bone) counts too: compare renders of one scene, not different scenes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace vsh {

struct RingMetric {
    double ring_p90 = 0.0;   // the metric: 90th percentile of |luminance - its blur|, levels, over `pixels`
    double ring_rms = 0.0;   // RMS of luminance minus its blur, levels, over `pixels`
    double rmse_ref = -1.0;  // RMSE of luminance against a reference over `pixels` (-1: no reference)
    size_t pixels = 0;       // pixels measured (fully covered neighbourhoods)
};

// rgb: width x height x 3 bytes, row-major.  reference: the same size, or nullptr.
// Throws std::invalid_argument when the sizes do not match.
RingMetric measure_rings(const std::vector<uint8_t> &rgb, uint32_t width, uint32_t height,
                         const std::vector<uint8_t> *reference = nullptr);

} // namespace vsh
