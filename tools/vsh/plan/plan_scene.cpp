// plan_scene.cpp - normalizing a scene's volume (shared between scenes), building its plan, the plain baseline.
#include "plan/plan_scene.hpp"

#include "base/error.hpp"
#include "base/progress.hpp"
#include "scene/scene_volume.hpp"

namespace vsh {
namespace {

std::string volume_key(const SceneVolume &v)
{
    if (!v.builtin.empty())
        return "builtin:" + v.builtin;
    return std::string(v.nrrd ? "nrrd:" : "raw:") + std::filesystem::absolute(v.path).lexically_normal().string() + ":"
         + std::to_string(v.dims[0]) + "x" + std::to_string(v.dims[1]) + "x" + std::to_string(v.dims[2]) + ":"
         + scalar_name(v.type) + ":" + byte_order_name(v.endian);
}

} // namespace

std::shared_ptr<const PlanVolume> PlanVolumes::get(const SceneFile &s)
{
    const std::string vkey = volume_key(s.volume);
    std::shared_ptr<const Volume> volume;
    for (const auto &[k, v] : volumes_)
        if (k == vkey)
            volume = v;
    if (!volume) {
        progress(s.name + ": reading volume " + s.volume.name);
        volume = std::make_shared<const Volume>(load_scene_volume(s.volume, shared_));
        volumes_.emplace_back(vkey, volume);
    }
    const std::vector<uint8_t> map = s.classify_map();
    const std::string nkey = vkey + "|" + std::to_string(s.classify_shift) + "|" + std::to_string(s.mag_shift) + "|"
                           + q8_triple(s.weights)
                           + "|" + std::string(map.begin(), map.end());
    for (const auto &[k, p] : normalized_)
        if (k == nkey)
            return p;
    progress(s.name + ": vsh_normalize " + volume->name + " (" + volume->dims_string() + ")");
    auto p = std::make_shared<PlanVolume>();
    p->volume = *volume;
    vsh_normalize_params params;
    params.classify = map.data();
    params.classify_shift = s.classify_shift;
    for (int a = 0; a < 3; ++a)
        params.weight_q8[a] = s.weights[size_t(a)];
    params.mag_shift = s.mag_shift;
    const vsh_volume view = p->volume.view();
    p->packed.resize(p->volume.voxels());
    check(vsh_normalize(&view, &params, p->packed.data(), p->packed.size()), "vsh_normalize", s.file.string());
    normalized_.emplace_back(nkey, p);
    return p;
}

BuiltPlan::BuiltPlan(const SceneFile &s, const LayoutTables &tables) : lights_(s.lights), materials_(s.materials)
{
    scene_.layout = s.layout;
    scene_.tables = tables.data(s.layout);
    scene_.table_bytes = tables.bytes(s.layout);
    scene_.lights = lights_.empty() ? nullptr : lights_.data();
    scene_.n_lights = uint32_t(lights_.size());
    scene_.materials = materials_.data();
    scene_.n_materials = uint32_t(materials_.size());
    for (int a = 0; a < 3; ++a)
        scene_.view[a] = s.view[size_t(a)];
    scene_.ambient = s.ambient;
    scene_.sides = s.sides;
    scene_.effects = s.effects;
    scene_.depth_front = s.depth_front;
    scene_.depth_back = s.depth_back;
    size_t bytes = 0;
    if (vsh_plan_workspace_size(&scene_, &bytes) != VSH_OK)
        throw Error(s.file.string(), "vsh_plan_workspace_size refuses the scene (see plan.h for its limits)");
    workspace_.assign((bytes + 3) / 4, 0);
    check(vsh_plan_build(&plan_, &scene_, workspace_.data(), workspace_.size() * 4), "vsh_plan_build", s.file.string());
}

size_t BuiltPlan::fg_table_bytes() const
{
    return plan_.family == VSH_PLAN_AMBIENT ? 0 : vsh::size_of(vsh_tables_size, "vsh_tables_size", plan_.layout);
}

void BuiltPlan::shade(const uint32_t *voxels, uint32_t *rgba, size_t n) const
{
    check(vsh_plan_shade(&plan_, voxels, rgba, n), "vsh_plan_shade");
}

void BuiltPlan::shade_counted(const uint32_t *voxels, uint32_t *rgba, size_t n) const
{
    check(vsh_plan_shade_counted(&plan_, voxels, rgba, n), "vsh_plan_shade_counted");
}

std::string family_name(vsh_plan_kernel family)
{
    switch (family) {
    case VSH_PLAN_AMBIENT: return "ambient";
    case VSH_PLAN_DIFFUSE1: return "diffuse1 (shade.h kernel)";
    case VSH_PLAN_LANES: return "lanes";
    }
    return "?";
}

std::vector<uint32_t> shade_plain(const SceneFile &s, const LayoutTables &tables, const std::vector<uint32_t> &voxels)
{
    if (s.lights.empty())
        throw Error(s.file.string(), "/lights: the plain kernel needs a light");
    std::vector<vsh_material> m;
    for (const vsh_scene_material &x : s.materials)
        m.push_back({x.ka, x.kd, x.r, x.g, x.b, x.a});
    const uint32_t n = uint32_t(m.size());
    std::vector<uint32_t> table(vsh::size_of(vsh_material_table_size, "vsh_material_table_size", n) / 4);
    check(vsh_material_table_build(m.data(), n, table.data(), table.size() * 4), "vsh_material_table_build",
          s.file.string());
    vsh_light light;
    check(vsh_light_from_vector(s.lights[0].dir[0], s.lights[0].dir[1], s.lights[0].dir[2], &light),
          "vsh_light_from_vector", s.file.string());
    vsh_shader_config c{};
    c.kernel = static_cast<vsh_kernel>(s.layout); // the table kernels share the layouts' numbers
    c.layout = s.layout;
    c.tables = tables.data(s.layout);
    c.table_bytes = tables.bytes(s.layout);
    c.materials = table.data();
    c.material_bytes = table.size() * 4;
    c.n_materials = n;
    c.sides = s.sides;
    vsh_shader shader{};
    check(vsh_shader_init(&shader, &c), "vsh_shader_init", s.file.string());
    check(vsh_shader_set_light(&shader, light), "vsh_shader_set_light", s.file.string());
    std::vector<uint32_t> out(voxels.size());
    check(vsh_shade(&shader, voxels.data(), out.data(), out.size()), "vsh_shade", s.file.string());
    return out;
}

} // namespace vsh
