// generate.hpp - the built-in test volumes: the paper's soft sphere and a CT-like head phantom.
#pragma once

#include "volume.hpp"

namespace vsh {

// 128^3 u8: value = round(255 clamp((R - r)/W + 1/2, 0, 1)), R = 44, W = 24, centre (63.5, 63.5, 63.5).
Volume make_sphere();

// 256x256x113 s16, aspect 1:1:2: air 0, skin/soft tissue ~900, skull ~1800, brain ~1040, two eyes,
// every edge a smoothstep ~3 spacing units wide.
Volume make_phantom();

} // namespace vsh
