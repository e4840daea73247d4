// render_sampling.hpp - how densely `vsh render` samples: the gradient filter and values supersampled along the principal axis.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "base/volume.hpp"
#include "scene/render_scene.hpp"

namespace vsh {

// "central" or "sobel" (normalize.h).  Throws Error(subject, ...) for anything else.
vsh_gradient_filter parse_gradient_filter(const std::string &text, const std::string &subject);
const char *gradient_filter_name(vsh_gradient_filter filter);

// Largest supersampling factor along the principal axis.
constexpr uint32_t max_supersample = 4;
// "1" .. "4".  Throws Error(subject, ...) for anything else.
uint32_t parse_supersample(const std::string &text, const std::string &subject);

// The renderer's principal axis for a view direction and voxel spacing, as vsh_render_view_init
// computes it from the integers vsh render gives it (render.h: the largest |dir_a| / spacing_a,
// a tie to the later axis): 0, 1 or 2.  Throws Error for the zero vector.
int principal_axis(const std::array<double, 3> &dir, const std::array<double, 3> &spacing);

// The volume with factor - 1 samples linearly interpolated between each two neighbours along
// axis (n -> factor (n - 1) + 1 samples, rounded to the nearest integer, halves up) and that
// axis' spacing divided by factor: values interpolated before they are classified.  Throws
// Error(volume name, ...) when the result would exceed `max_axis` samples along the axis.
Volume supersample_volume(const Volume &volume, int axis, uint32_t factor, uint32_t max_axis);

// Makes a scene for `volume` fit its supersampled copy: the gradient weight of the axis times
// factor (the difference now spans 1/factor of the distance, so magnitude codes, and the
// presets' gradient ramps, keep their units), the renderer's spacing from new_spacing, and each
// material's alpha (and each entry of a gradient_table) corrected for the shorter step,
// a' = 1 - (1 - a)^(1/factor) (an alpha above 0 stays at least 1).  Throws Error(subject, ...) when the weight would leave 1 .. 4096.
void supersample_scene(RenderScene &scene, int axis, uint32_t factor, const std::array<double, 3> &new_spacing,
                       const std::string &subject);

} // namespace vsh
