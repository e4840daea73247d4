// scene_volume.hpp - a scene file's volume loaded: built-in, raw or NRRD, through the tool's volume readers.
#pragma once

#include <string>

#include "base/volume.hpp"
#include "scene/scene_json.hpp"

namespace vsh {

// The scene's volume: sphere and phantom generated, cthead read from the shared folder
// (shared_dir_option: explicit, else $VSH_SHARED_DIR, else ../shared), an NRRD file through
// Teem (io/nrrd_io.hpp), a raw file with the scene's dims, type, byte order and spacing.
Volume load_scene_volume(const SceneVolume &volume, const std::string &shared_dir_option);

} // namespace vsh
