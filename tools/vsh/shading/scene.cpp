// scene.cpp - classification maps and materials of the demo volumes.
#include "shading/scene.hpp"

#include <cmath>

#include "base/error.hpp"
#include "base/library_params.hpp"

namespace vsh {
namespace {

// library_material with kd reduced so that ka + kd <= 1 (UQ1.15).
vsh_material material(double ka, double kd, uint8_t r, uint8_t g, uint8_t b, uint8_t a)
{
    vsh_material m = library_material(ka, kd, r, g, b, a);
    if (m.ka + m.kd > VSH_UQ15_ONE)
        m.kd = static_cast<vsh_uq15>(VSH_UQ15_ONE - m.ka);
    return m;
}

// CT numbers of this data (the CT head): air and noise below ~500, brain and soft tissue
// 900..1200, bone peaking near 2000.  Both thresholds sit on a 16-value bin edge.
constexpr int32_t ct_soft_from = 512;
constexpr int32_t ct_bone_from = 1360;

} // namespace

vsh_normalize_params Scene::params() const
{
    return normalize_params(classify, classify_shift, weights, mag_shift);
}

uint8_t Scene::material_of(int32_t value) const
{
    const uint32_t offset = static_cast<uint32_t>(value - scalar_min(volume.type));
    return classify[offset >> classify_shift];
}

Scene make_scene(Volume volume)
{
    Scene s;
    s.volume = std::move(volume);
    const vsh_scalar type = s.volume.type;
    const bool wide = scalar_bytes(type) == 2;
    s.classify_shift = wide ? 4u : 0u;
    s.mag_shift = wide ? 4u : 0u;
    s.weights = gradient_weights(s.volume.aspect, s.volume.name);

    size_t entries = 0;
    if (vsh_classify_map_length(type, s.classify_shift, &entries) != VSH_OK)
        throw Error(s.volume.name, "vsh_classify_map_length refuses type "
                                       + std::string(scalar_name(type)) + ", shift "
                                       + std::to_string(s.classify_shift));
    s.classify.assign(entries, 0);

    s.materials.push_back(material(0.0, 0.0, 0, 0, 0, 0));
    s.material_names.push_back("air");
    if (!wide) {
        s.materials.push_back(material(0.1, 0.9, 255, 255, 255, 255));
        s.material_names.push_back("white");
        s.classification = "value <= 0 air, else white";
    } else {
        // The thresholds are the CT head's; only there (and on the phantom made to match it) do
        // the bands mean tissue.  On any other data they are named by their values.
        const bool ct_head_like = s.volume.name == "cthead" || s.volume.name == "phantom";
        const std::string low = std::to_string(ct_soft_from), high = std::to_string(ct_bone_from);
        s.materials.push_back(material(0.15, 0.85, 236, 178, 150, 64));
        s.material_names.push_back(ct_head_like ? "soft tissue" : "band " + low + " .. " + std::to_string(ct_bone_from - 1));
        s.materials.push_back(material(0.1, 0.9, 255, 250, 232, 255));
        s.material_names.push_back(ct_head_like ? "bone" : "band " + high + " and up");
        if (ct_head_like)
            s.classification = "value < " + low + " air, < " + high + " soft tissue, else bone";
        else
            s.classification = "value < " + low + " air, < " + high + " translucent, else opaque (the CT head's "
                             "thresholds as plain value bands: they name no tissue in this data)";
    }

    const int32_t lowest = scalar_min(type);
    for (size_t i = 0; i < entries; ++i) {
        // The lowest sample value that falls into map entry i.
        const int32_t v = lowest + static_cast<int32_t>(i << s.classify_shift);
        uint8_t m;
        if (!wide)
            m = v <= 0 ? 0 : 1;
        else
            m = v < ct_soft_from ? 0 : v < ct_bone_from ? 1 : 2;
        s.classify[i] = m;
    }
    return s;
}

} // namespace vsh
