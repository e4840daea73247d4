// scene_volume.cpp - loading a scene file's volume with the readers of io/.
#include "scene/scene_volume.hpp"

#include "io/generate.hpp"
#include "io/nrrd_io.hpp"
#include "io/raw_io.hpp"
#include "io/shared_data.hpp"

namespace vsh {

Volume load_scene_volume(const SceneVolume &s, const std::string &shared_dir_option)
{
    if (s.builtin == "sphere")
        return make_sphere();
    if (s.builtin == "phantom")
        return make_phantom();
    if (s.builtin == "cthead")
        return read_shared_cthead(shared_dir_option);
    if (s.nrrd) {
        Volume v = read_nrrd(s.path.string());
        v.name = s.name;
        return v;
    }
    return read_raw(s.path.string(), s.name, s.dims, s.type, s.endian, s.aspect);
}

} // namespace vsh
