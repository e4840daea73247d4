// render_scene.hpp - what a render shows: classification, materials with opacity (by value band or by gradient ramp), spacing.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "base/volume.hpp"

namespace vsh {

struct RenderMaterial {
    std::string name;
    double ka = 0.1, kd = 0.9;
    double ks = 0.0;        // Blinn-Phong specular (scene files; the presets have none)
    uint8_t shininess = 1;  // 1 .. 255
    uint8_t r = 255, g = 255, b = 255, a = 255;
    // Opacity ramp by gradient magnitude code (plan.h): a * 0 up to mag_lo, linear to a at mag_hi
    // and above; mag_lo = mag_hi = 0: no ramp.
    uint8_t mag_lo = 0, mag_hi = 0;
};

struct RenderScene {
    std::string preset;                // "value", "cthead", "ct-hu", or the scene file's name
    std::string classification;        // one line, for the report
    uint32_t classify_shift = 0;
    std::vector<uint8_t> classify;     // vsh_classify_map_length entries
    std::array<uint16_t, 3> weights{256, 256, 256}; // gradient weights, UQ8.8 (normalize.h)
    vsh_gradient_filter gradient_filter = VSH_GRADIENT_CENTRAL; // normalize.h: central differences or 3x3x3 Sobel
    uint8_t mag_shift = 0;
    std::array<uint16_t, 3> spacing{256, 256, 256}; // the renderer's voxel spacing, UQ8.8 (render.h)
    std::vector<RenderMaterial> materials;
    // A piecewise-linear gradient-opacity ramp (--gradient-opacity with more than plan.h's one
    // segment): the whole opacity table, vsh_tf_opacity_table's rows of 256 bytes by magnitude
    // code; it replaces the materials' mag_lo/mag_hi.  Empty: the materials' own ramps.
    std::vector<uint8_t> gradient_table;

    bool has_ramp() const;
    // Points into this scene: valid while it lives unchanged.
    vsh_normalize_params params() const;
    std::vector<vsh_material> library_materials() const;
    // The opacity a voxel of material m and magnitude code `magnitude` gets, by the rule of
    // plan.h (computed here independently of the library), or gradient_table's entry when there
    // is one: 0 for a material past the last.
    uint8_t alpha(uint32_t material, uint32_t magnitude) const;
};

// "auto" picks with preset_data.hpp's auto_preset: ct-hu when the header states Hounsfield units
// (Volume::units), else by the values: 16-bit with a sample below -500 ct-hu, other 16-bit
// cthead (mri when its 99th percentile is below 512), 8-bit value for the built-ins, else mri;
// it says why in `classification`.  Without samples (a .vshn file) it is cthead for 16-bit types,
// value for 8-bit ones.  "ct" is cthead's old name: it still works, with a warning on stderr.
//   value: 256 white materials (Ka 0.1, Kd 0.9), one per value for 8-bit types (per top byte
//          for 16-bit ones, from the type's minimum), opacity equal to it: value 0 is air, and
//          the sphere's soft edge shows as a smooth ball.  mag_shift 0 (8-bit), 4 (16-bit).
//   cthead: air below 512, skin and soft tissue below 1360 (alpha 100, and only where the
//          gradient is strong: a ramp over magnitude codes 6 .. 40), bone (opaque) above;
//          map entries of 16 values (8-bit: of 1), mag_shift 4 (8-bit: 0).
//   ct-hu: the same materials at -400 and 304 Hounsfield units.
// Gradient weights and render spacing come from the volume's aspect, in the library's UQ8.8
// (volume.hpp's gradient_weights and render_spacing: any positive spacing, ratios up to 16).
RenderScene make_render_scene(const Volume &volume, const std::string &preset);
// The same for a volume of known type and aspect but no samples (a .vshn file).
RenderScene make_render_scene(vsh_scalar type, const std::array<double, 3> &aspect, const std::string &preset,
                              const std::string &subject);

} // namespace vsh
