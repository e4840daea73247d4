// render_scenefile.cpp - from a parsed scene file to the render's volume arguments, scene and settings.
#include "render/render_scenefile.hpp"

#include <cmath>
#include <sstream>

namespace vsh {
namespace {

std::string joined(const std::array<double, 3> &v, char sep)
{
    std::ostringstream s;
    s.precision(17);
    s << v[0] << sep << v[1] << sep << v[2];
    return s.str();
}

} // namespace

VolumeArgs scene_volume_args(const SceneFile &f, const std::string &shared_dir)
{
    VolumeArgs a;
    a.shared_dir = shared_dir;
    if (!f.volume.builtin.empty()) {
        a.inputs = {f.volume.builtin};
        return a;
    }
    a.inputs = {f.volume.path.string()};
    if (!f.volume.nrrd) {
        a.dims = std::to_string(f.volume.dims[0]) + "x" + std::to_string(f.volume.dims[1]) + "x"
               + std::to_string(f.volume.dims[2]);
        a.type = scalar_name(f.volume.type);
        a.endian = byte_order_name(f.volume.endian);
        a.aspect = joined(f.volume.aspect, ':');
    }
    return a;
}

RenderScene render_scene_of(const SceneFile &f, const std::array<double, 3> &aspect)
{
    // The spacing and weights as a preset would have them; the rest from the scene.
    RenderScene s = make_render_scene(f.volume.type, aspect, "value", f.file.string());
    s.preset = f.name.empty() ? f.file.stem().string() : f.name;
    s.classify_shift = f.classify_shift;
    s.classify = f.classify_map();
    s.mag_shift = f.mag_shift;
    s.classification = "scene file " + f.file.string() + ":";
    for (size_t i = 0; i < f.ranges.size(); ++i) {
        const ClassRange &r = f.ranges[i];
        const std::string name = r.material < f.material_names.size() ? f.material_names[r.material]
                                                                       : "material " + std::to_string(r.material);
        s.classification += (i ? ", " : " ") + std::to_string(r.from) + " .. " + std::to_string(r.to) + " " + name;
    }
    s.materials.clear();
    for (size_t i = 0; i < f.materials.size(); ++i) {
        const vsh_scene_material &m = f.materials[i];
        RenderMaterial r;
        r.name = i < f.material_names.size() ? f.material_names[i] : "material " + std::to_string(i);
        r.ka = m.ka / double(VSH_UQ15_ONE);
        r.kd = m.kd / double(VSH_UQ15_ONE);
        r.ks = m.ks / double(VSH_UQ15_ONE);
        r.shininess = m.shininess;
        r.r = m.r;
        r.g = m.g;
        r.b = m.b;
        r.a = m.a;
        r.mag_lo = m.mag_lo;
        r.mag_hi = m.mag_hi;
        s.materials.push_back(r);
    }
    return s;
}

void apply_scene_lighting(const SceneFile &f, const SceneOverrides &given, RenderSettings &s)
{
    if (!given.light)
        s.lights = f.lights;
    if (!given.view) {
        // The scene's view is a unit vector times 10^6 (scene_json.hpp); the scene gives no up:
        // --up if given, else the render's own rule for a direction.
        const std::array<double, 3> dir{f.view[0] / 1e6, f.view[1] / 1e6, f.view[2] / 1e6};
        s.view = parse_view(joined(dir, ','), given.up, "");
        s.view.name = given.up.empty() ? "the scene's" : "the scene's, up from --up";
    }
    if (!given.sides)
        s.sides = f.sides;
    s.ambient = f.ambient;
    s.effects = f.effects;
    s.depth_front = f.depth_front;
    s.depth_back = f.depth_back;
}

} // namespace vsh
