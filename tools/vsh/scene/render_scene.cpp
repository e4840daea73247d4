// render_scene.cpp - the render presets: opacity by value for 8-bit volumes, air / skin / bone for CT, fixed-point spacing.
#include "scene/render_scene.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>

#include "base/error.hpp"
#include "base/library_params.hpp"
#include "base/text_table.hpp"
#include "scene/preset_data.hpp"

namespace vsh {
namespace {

// CT numbers of the CT head: air and noise below ~500, skin, brain and soft tissue 900..1200,
// bone from ~1300 up (the demo's scene uses the same thresholds).  Preset "cthead".
constexpr int32_t ct_soft_from = 512;
constexpr int32_t ct_bone_from = 1360;
// Hounsfield units: air -1000, fat about -100, soft tissue 20..80, bone from about 300 (cortical
// above 1000).  Preset "ct-hu"; both on 16-value bin edges of a 16-bit map (shift 4).
constexpr int32_t hu_soft_from = -400;
constexpr int32_t hu_bone_from = 304;

void set_spacing(RenderScene &s, const std::array<double, 3> &aspect, const std::string &subject)
{
    s.spacing = render_spacing(aspect, subject);
    s.weights = gradient_weights(aspect, subject);
}

RenderMaterial material(const std::string &name, double ka, double kd, uint8_t r, uint8_t g, uint8_t b, uint8_t a,
                        uint8_t mag_lo = 0, uint8_t mag_hi = 0)
{
    RenderMaterial m;
    m.name = name;
    m.ka = ka;
    m.kd = kd;
    m.r = r;
    m.g = g;
    m.b = b;
    m.a = a;
    m.mag_lo = mag_lo;
    m.mag_hi = mag_hi;
    return m;
}

} // namespace

bool RenderScene::has_ramp() const
{
    return !gradient_table.empty()
        || std::any_of(materials.begin(), materials.end(), [](const RenderMaterial &m) { return m.mag_hi != 0; });
}

vsh_normalize_params RenderScene::params() const
{
    return normalize_params(classify, classify_shift, weights, mag_shift);
}

std::vector<vsh_material> RenderScene::library_materials() const
{
    std::vector<vsh_material> out;
    for (const RenderMaterial &m : materials)
        out.push_back(library_material(m.ka, m.kd, m.r, m.g, m.b, m.a));
    return out;
}

uint8_t RenderScene::alpha(uint32_t material, uint32_t magnitude) const
{
    if (material >= materials.size())
        return 0;
    if (!gradient_table.empty())
        return gradient_table[size_t(material) * 256u + magnitude];
    const RenderMaterial &m = materials[material];
    if (m.mag_hi == 0 || magnitude >= m.mag_hi)
        return m.a;
    if (magnitude <= m.mag_lo)
        return 0;
    const uint32_t span = static_cast<uint32_t>(m.mag_hi - m.mag_lo);
    return static_cast<uint8_t>((m.a * (magnitude - m.mag_lo) + span / 2) / span);
}

RenderScene make_render_scene(vsh_scalar type, const std::array<double, 3> &aspect, const std::string &preset,
                              const std::string &subject)
{
    const bool wide = scalar_bytes(type) == 2;
    RenderScene s;
    s.preset = preset == "auto" ? (wide ? "cthead" : "value") : preset;
    if (s.preset == "ct") {
        std::cerr << "vsh: --preset: 'ct' is now called 'cthead' (the CT head's raw thresholds 512 / 1360); for "
                     "Hounsfield units use ct-hu\n";
        s.preset = "cthead";
    }
    set_spacing(s, aspect, subject);
    if (scalar_bytes(type) == 0)
        throw Error(subject, "unknown scalar type");
    const int32_t lowest = scalar_min(type);

    if (s.preset == "value") {
        // 256 materials, one per map entry (the value itself for 8-bit types, its top byte for
        // 16-bit ones, counted from the type's minimum), white, opacity equal to the entry.
        s.classify_shift = wide ? 8u : 0u;
        s.mag_shift = wide ? 4 : 0;
        s.classify.assign(vsh::size_of(vsh_classify_map_length, "vsh_classify_map_length", type, s.classify_shift), 0);
        s.materials.push_back(material("air", 0.0, 0.0, 0, 0, 0, 0));
        for (uint32_t m = 1; m < 256; ++m)
            s.materials.push_back(material("value " + std::to_string(m), 0.1, 0.9, 255, 255, 255, static_cast<uint8_t>(m)));
        for (size_t i = 0; i < s.classify.size(); ++i)
            s.classify[i] = static_cast<uint8_t>(i);
        s.classification = std::string("256 materials by ") + (wide ? "the top byte of the value" : "value")
                         + " from the type's minimum, white, opacity = that byte (0: air)";
    } else if (s.preset == "cthead" || s.preset == "ct-hu") {
        const bool hu = s.preset == "ct-hu";
        const int32_t soft_from = hu ? hu_soft_from : ct_soft_from, bone_from = hu ? hu_bone_from : ct_bone_from;
        s.classify_shift = wide ? 4u : 0u;
        s.mag_shift = wide ? 4 : 0;
        s.classify.assign(vsh::size_of(vsh_classify_map_length, "vsh_classify_map_length", type, s.classify_shift), 0);
        s.materials.push_back(material("air", 0.0, 0.0, 0, 0, 0, 0));
        s.materials.push_back(material("skin", 0.2, 0.8, 236, 180, 150, 100, 6, 40));
        s.materials.push_back(material("bone", 0.1, 0.9, 255, 248, 230, 255, 0, 0));
        for (size_t i = 0; i < s.classify.size(); ++i) {
            const int32_t v = lowest + static_cast<int32_t>(i << s.classify_shift);
            s.classify[i] = static_cast<uint8_t>(v < soft_from ? 0 : v < bone_from ? 1 : 2);
        }
        s.classification = std::string(hu ? "Hounsfield units: " : "the CT head's raw CT numbers: ") + "value < "
                         + std::to_string(soft_from) + " air, < " + std::to_string(bone_from)
                         + " skin (alpha 100 where the gradient magnitude code is 40 or more, ramp from 6), else bone (opaque)";
    } else if (s.preset == "mri") {
        throw Error("--preset", "mri sets its threshold from the samples (Otsu), which " + subject
                                    + " does not give here (a .vshn file, or --slab): give --opacity instead");
    } else {
        throw Error("--preset", "unknown preset '" + preset + "' (known: auto, value, cthead, ct-hu, mri; ct is cthead's old name)");
    }
    return s;
}

RenderScene make_render_scene(const Volume &volume, const std::string &preset)
{
    if (preset == "mri")
        return make_mri_scene(volume);
    if (preset != "auto")
        return make_render_scene(volume.type, volume.aspect, preset, volume.name);
    std::string why;
    const std::string picked = auto_preset(volume, why);
    RenderScene s = picked == "mri" ? make_mri_scene(volume) : make_render_scene(volume.type, volume.aspect, picked, volume.name);
    s.classification = "auto picked " + s.preset + " (" + why + "); " + s.classification;
    return s;
}

} // namespace vsh
