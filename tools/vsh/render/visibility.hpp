// visibility.hpp - does a rendered image show anything, and if not, what the user could try.
#pragma once

#include <string>

#include "image/render_png.hpp"
#include "render/render_run.hpp"

namespace vsh {

// No pixel has a channel above this: nothing is visible.
constexpr int nothing_visible_level = 2;

bool image_shows_anything(const RgbImage &image);

// One line (without "vsh: FILE: "): nothing is visible with this classification, the input's
// value range and percentiles (when its samples are held), and a suggested --opacity ramp and
// preset.
std::string nothing_visible_advice(const RenderInput &input);

} // namespace vsh
