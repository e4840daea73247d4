// render_scenefile.hpp - a scene file (scene_json.hpp) as `vsh render` takes it: its volume, classification, materials and lights.
#pragma once

#include <array>
#include <string>

#include "render/render_run.hpp"
#include "render/render_source.hpp"
#include "scene/render_scene.hpp"
#include "scene/scene_json.hpp"

namespace vsh {

// What to read: the scene's built-in name, or its file (raw with dims, type, byte order and
// aspect; NRRD through Teem), with the shared folder for "cthead".
VolumeArgs scene_volume_args(const SceneFile &scene, const std::string &shared_dir);

// The scene's classification map and materials (Ka, Kd, Ks, shininess, colour, alpha, ramp);
// gradient weights and render spacing from the volume's aspect.
RenderScene render_scene_of(const SceneFile &scene, const std::array<double, 3> &aspect);

// The scene's lights, ambient, sides, effects, depth cue and view into the settings; the flags
// say which the command line set already (those are kept).  `up` (--up's text, empty if not
// given) turns the scene's view without replacing it.
struct SceneOverrides {
    bool light = false, view = false, sides = false;
    std::string up;
};
void apply_scene_lighting(const SceneFile &scene, const SceneOverrides &given, RenderSettings &settings);

} // namespace vsh
