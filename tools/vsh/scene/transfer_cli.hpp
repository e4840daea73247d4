// transfer_cli.hpp - transfer functions as `vsh render` and scene files give them: ramps, colour maps, window, applied to a render scene.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "scene/render_scene.hpp"
#include "scene/transfer_text.hpp"

namespace vsh {

struct RampPoint {
    double value = 0.0; // in the file's value units (a gradient ramp: value units per voxel)
    double level = 0.0; // alpha, 0 .. 1
};

struct ColourPoint {
    double value = 0.0;
    std::array<uint8_t, 3> rgb{};
};

struct TransferSpec {
    std::vector<RampPoint> opacity;
    std::vector<RampPoint> gradient;
    std::vector<ColourPoint> colour;
    std::string colormap;
    std::optional<std::array<double, 2>> window; // centre, width
    bool classifies() const { return !opacity.empty() || !colour.empty() || !colormap.empty() || window.has_value(); }
};

// "V:A,V:A,...": values sorted (equal values allowed: a step), alpha 0 .. 1.  Throws
// Error(subject, ...) naming what is wrong.
std::vector<RampPoint> parse_opacity_ramp(const std::string &text, const std::string &subject);
// "V:#RRGGBB,...", values sorted.
std::vector<ColourPoint> parse_colour_ramp(const std::string &text, const std::string &subject);
// "CENTRE,WIDTH", width > 0.
std::array<double, 2> parse_window(const std::string &text, const std::string &subject);
// Every field parsed and checked (a colour ramp and a colour map together are an error).
TransferSpec parse_transfer(const TransferText &text);

// The colour maps: gray, bone, hot, viridis.
const std::vector<std::string> &colormap_names();
// A colour map's control points spread over lo .. hi (lo < hi).
std::vector<ColourPoint> colormap_over(const std::string &name, double lo, double hi);

// Replaces the scene's classification and materials by the spec's ramps (when it classifies) and
// multiplies the gradient ramp in; keeps the spacing.  Precedence (docs/transfer.md): --opacity,
// else --window's ramp (alpha 0 at centre - width/2 to 1 at centre + width/2); colour from
// --color, else --colormap (over the window, else over the opacity ramp), else white.  A
// gradient ramp LO:0,HI:A becomes plan.h's own per-material ramp (0 up to LO, rising to A at HI,
// A after); any other one (M:A,... piecewise linear over the magnitude) the scene's
// gradient_table, vsh_tf_opacity_table's product of each material's alpha and the ramp.
void apply_transfer(RenderScene &scene, vsh_scalar type, const TransferSpec &spec);

} // namespace vsh
