// scene_json.hpp - scene files for the host tools: a JSON description of a plan.h scene, read and checked.
//
// A scene file is one JSON object (strict JSON: no comments; "description" says what the file is):
//
//   "description"     string, optional
//   "name"            string, optional (default: the file's stem)
//   "volume"          {"builtin": "sphere" | "phantom" | "cthead"}  (cthead: read from the shared folder)
//                     or {"path": FILE, "format": "raw" | "nrrd", "dims": [NX, NY, NZ],
//                         "type": "u8" | "s8" | "u16" | "s16", "endian": "little" | "big",
//                         "aspect": [X, Y, Z]}
//                     A relative path is relative to the scene file's folder.  "format" defaults from
//                     the extension (.nrrd, .nhdr: nrrd; else raw).  A raw file needs dims and type
//                     (endian defaults to little, aspect to [1, 1, 1]); an NRRD header gives them all,
//                     so they must not be repeated.
//   "classification"  {"classify_shift": 0 .. bits, "mag_shift": 0 .. 24,
//                      "ranges": [{"from": V, "to": V, "material": M}, ...], "default": M}
//                     Scalar values from .. to (inclusive) get material M, every other value
//                     "default" (0 if absent).  The library's map classifies 2^classify_shift values
//                     at a time, so each range must start and end on such a bin edge.  Shifts
//                     default to 0 for 8-bit volumes and 4 for 16-bit ones (normalize.h).
//   "materials"       1 .. 256 of {"name", "ka", "kd", "ks" (each 0 .. 1), "shininess" (1 .. 255),
//                      "colour": [R, G, B] (0 .. 255), "alpha" (0 .. 255), "mag_lo", "mag_hi"
//                      (magnitude codes 0 .. 255, mag_lo <= mag_hi: the opacity ramp of plan.h)}
//                     ks defaults to 0, shininess to 1, alpha to 255, mag_lo = mag_hi = 0 (no ramp).
//   "lights"          0 .. 8 of {"direction": [X, Y, Z] (towards the light, any scale, not zero),
//                      "colour": [R, G, B] (0 .. 1, default [1, 1, 1]), "intensity" (0 .. 1, default 1)}
//   "view"            [X, Y, Z] from the eye into the volume, not zero (default [0, 0, -1])
//   "ambient"         0 .. 1 (default 1)
//   "sides"           "one" | "two" (default "one")
//   "effects"         {"diffuse", "specular", "opacity", "depth_cue": true | false} (each default true;
//                     an effect is used when its switch is on and the scene needs it, plan.h)
//   "depth_cue"       {"front": 0 .. 1, "back": 0 .. 1} (default 1 and 1: no attenuation)
//   "layout"          "paper768" | "paper128" | "quarter" (default "quarter", the R3000 port's)
//   "transfer"        {"opacity", "gradient_opacity", "color", "colormap", "window"}: strings in the
//                     syntax of vsh render's flags of those names (docs/transfer.md); a ramp or
//                     window replaces "classification" and "materials", a gradient ramp alone is
//                     multiplied into the materials.  Flags given on the command line win, key by key.
//
// Every error names the file and the JSON pointer of the value at fault and says what is wrong:
// "FILE: /materials/2/ks: must be in [0, 1], got 1.5".  Unknown keys, duplicate keys, wrong types,
// numbers that overflow a double, out-of-range values and zero vectors are all errors.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "base/byte_order.hpp"
#include "base/vsh_api.hpp"
#include "scene/transfer_text.hpp"

namespace vsh {

struct SceneVolume {
    std::string builtin;               // "sphere", "phantom", "cthead"; empty: a file
    std::filesystem::path path;        // resolved against the scene file's folder
    bool nrrd = false;
    std::array<uint32_t, 3> dims{};    // raw: from the scene; NRRD: from its header
    vsh_scalar type = VSH_SCALAR_U8;
    ByteOrder endian = ByteOrder::little;
    std::array<double, 3> aspect{1.0, 1.0, 1.0};
    std::string name;                  // the builtin name or the file's stem
};

struct ClassRange {
    int32_t from = 0, to = 0;          // inclusive scalar values
    uint32_t material = 0;
};

struct SceneFile {
    std::filesystem::path file;        // as given
    std::string name, description;
    SceneVolume volume;
    uint32_t classify_shift = 0;
    uint8_t mag_shift = 0;
    std::array<uint16_t, 3> weights{256, 256, 256}; // UQ8.8 // gradient weights from the aspect
    std::vector<ClassRange> ranges;
    uint32_t default_material = 0;
    std::vector<std::string> material_names;
    std::vector<vsh_scene_material> materials;
    std::vector<vsh_scene_light> lights;      // dir: the unit direction times 10^6, rounded
    std::vector<glm::dvec3> light_directions; // unit vectors as written
    std::array<int32_t, 3> view{0, 0, -1000000};
    vsh_uq15 ambient = VSH_UQ15_ONE;
    vsh_sides sides = VSH_ONE_SIDED;
    uint32_t effects = VSH_EFFECTS_ALL;
    vsh_uq15 depth_front = VSH_UQ15_ONE, depth_back = VSH_UQ15_ONE;
    vsh_layout layout = VSH_LAYOUT_QUARTER;
    TransferText transfer;                    // "transfer", checked; subjects name the file and key
    std::string gradient_filter;              // "gradient_filter": "central" or "sobel"; empty: not given
    uint32_t supersample = 0;                 // "supersample": 1 .. 4; 0: not given

    // The material of a scalar value by the ranges (the reference's own classification).
    uint32_t material_of(int32_t value) const;
    // The library's classification map (vsh_classify_map_length(type, classify_shift) entries).
    std::vector<uint8_t> classify_map() const;
};

// Parses and checks a scene file's text; `file` names it in errors and anchors relative paths.
// An NRRD volume's header is read (not its data).  Throws Error(file, "POINTER: what is wrong").
SceneFile parse_scene(const std::string &text, const std::filesystem::path &file);

// Reads and parses the file.
SceneFile read_scene(const std::filesystem::path &file);

// A scene's lights as the library takes them, from a unit direction (times 10^6, rounded).
vsh_scene_light scene_light(const glm::dvec3 &direction, const std::array<double, 3> &colour, double intensity);

// The effects of VSH_EFFECT_* bits by name, "ambient" first (every plan has its ambient term):
// "ambient + diffuse + specular"; and the names one by one.
std::string effects_string(uint32_t effects);
std::vector<std::string> effect_names(uint32_t effects);

} // namespace vsh
