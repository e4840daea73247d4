// visibility.cpp - the nothing-visible check of `vsh render` and the advice its warning gives.
#include "render/visibility.hpp"

#include "base/volume_stats.hpp"
#include "scene/preset_data.hpp"

namespace vsh {

bool image_shows_anything(const RgbImage &image)
{
    for (uint8_t c : image.rgb)
        if (c > nothing_visible_level)
            return true;
    return false;
}

std::string nothing_visible_advice(const RenderInput &input)
{
    const RenderScene &scene = input.scene();
    std::string s = "warning: nothing is visible (no pixel above " + std::to_string(nothing_visible_level)
                  + " of 255) with " + scene.classification;
    if (input.has_scalar()) {
        const Volume &v = input.volume();
        const ValueStats st = value_stats(v);
        const int32_t p50 = st.percentile(50), p95 = st.percentile(95), p99 = st.percentile(99);
        std::string why;
        const std::string pick = auto_preset(v, why);
        s += "; the values range " + std::to_string(st.lowest) + " .. " + std::to_string(st.highest) + " (percentiles 50 / 95 / 99: "
           + std::to_string(p50) + " / " + std::to_string(p95) + " / " + std::to_string(p99) + "); try --opacity "
           + std::to_string(p50) + ":0," + std::to_string(p99 > p50 ? p99 : p50 + 1) + ":1";
        if (pick != scene.preset)
            s += ", or --preset " + pick + " (" + why + ")";
    } else if (input.streamed()) {
        s += "; `vsh info` on the file shows its value range and percentiles: try --opacity over them";
    } else {
        s += "; a .vshn file holds material indices: try another --preset (value, cthead, ct-hu)";
    }
    return s;
}

} // namespace vsh
