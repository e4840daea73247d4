// preset_data.cpp - the presets that look at the samples: "mri" at Otsu's threshold, and "auto"'s choice.
#include "scene/preset_data.hpp"

#include <algorithm>
#include <cmath>

#include "base/text_table.hpp"
#include "base/value_units.hpp"
#include "base/volume_stats.hpp"
#include "io/generate.hpp"
#include "scene/transfer_cli.hpp"

namespace vsh {
namespace {

// auto: an s16 value below this is taken for Hounsfield units (air is -1000 HU there).
constexpr int32_t hu_evidence_below = -500;
// cthead's soft-tissue threshold: a 16-bit volume whose 99th percentile is below it would show
// (almost) nothing with cthead.
constexpr int32_t cthead_soft_from = 512;

} // namespace

RenderScene make_mri_scene(const Volume &volume)
{
    const ValueStats stats = value_stats(volume);
    const OtsuSplit split = otsu(stats);
    const double gap = std::max(1.0, split.mean_above - split.mean_below);
    RenderScene s = make_render_scene(volume.type, volume.aspect, "value", volume.name);
    s.preset = "mri";
    TransferSpec spec;
    const double half = std::max(0.5, gap / 20.0);
    spec.opacity = {{split.threshold - half, 0.0}, {split.threshold + half, 1.0}};
    spec.colour = {{split.threshold - half, {236, 206, 186}}, {split.threshold + half, {236, 206, 186}}};
    // The gradient ramp: a boundary between the class means spread over a few voxels has a
    // gradient of about gap / 3 per voxel; the ramp rises from gap / 20 to gap / 6.
    const double unit = std::ldexp(1.0, s.mag_shift);
    const double lo = std::clamp(std::round(gap / 20.0 / unit), 0.0, 253.0);
    const double hi = std::clamp(std::round(gap / 6.0 / unit), lo + 1.0, 254.0);
    spec.gradient = {{lo * unit, 0.0}, {hi * unit, 1.0}};
    apply_transfer(s, volume.type, spec);
    s.classification = "Otsu threshold " + std::to_string(split.threshold) + " (class means " + fixed(split.mean_below, 1)
                     + " / " + fixed(split.mean_above, 1) + ", separability " + fixed(split.separability, 3) + "): "
                     + s.classification;
    return s;
}

std::string auto_preset(const Volume &volume, std::string &why)
{
    if (names_hounsfield(volume.units)) {
        why = "the header states the values' units: " + volume.units + " (Hounsfield units)";
        return "ct-hu";
    }
    const std::string stated = volume.units.empty() ? "" : "the header's units '" + volume.units + "' are not HU; ";
    if (!stated.empty()) {
        std::string rest;
        const std::string picked = auto_preset_by_values(volume, rest);
        why = stated + rest;
        return picked;
    }
    return auto_preset_by_values(volume, why);
}

std::string auto_preset_by_values(const Volume &volume, std::string &why)
{
    const bool wide = scalar_bytes(volume.type) == 2;
    if (!wide) {
        const auto &names = builtin_names();
        if (std::find(names.begin(), names.end(), volume.name) != names.end()) {
            why = "8-bit built-in volume " + volume.name + ": made for value";
            return "value";
        }
        why = "8-bit data (no Hounsfield range): a surface at a data-driven threshold";
        return "mri";
    }
    const ValueStats stats = value_stats(volume);
    if (stats.lowest < hu_evidence_below) {
        why = "16-bit, lowest value " + std::to_string(stats.lowest) + ", below " + std::to_string(hu_evidence_below)
            + ": Hounsfield units";
        return "ct-hu";
    }
    const int32_t p99 = stats.percentile(99.0);
    if (p99 < cthead_soft_from) {
        why = "16-bit, lowest value " + std::to_string(stats.lowest) + ", not below " + std::to_string(hu_evidence_below)
            + ", but 99th percentile " + std::to_string(p99) + " below cthead's " + std::to_string(cthead_soft_from)
            + ": not CT numbers";
        return "mri";
    }
    why = "16-bit, lowest value " + std::to_string(stats.lowest) + ", not below " + std::to_string(hu_evidence_below)
        + ": raw CT numbers";
    return "cthead";
}

} // namespace vsh
