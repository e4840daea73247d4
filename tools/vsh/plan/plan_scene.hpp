// plan_scene.hpp - a scene file made real: its volume normalized, its vsh_scene, and the plan built from it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "base/volume.hpp"
#include "scene/scene_json.hpp"
#include "shading/layout_tables.hpp"

namespace vsh {

// The scene's volume and its packed voxels (vsh_normalize with the scene's classification map,
// weights and mag_shift).
struct PlanVolume {
    Volume volume;
    std::vector<uint32_t> packed;
};

// Volumes are read (or generated) once and normalized once per classification: scenes that share
// both share the result.
class PlanVolumes {
public:
    explicit PlanVolumes(std::string shared_dir) : shared_(std::move(shared_dir)) {}
    std::shared_ptr<const PlanVolume> get(const SceneFile &scene);

private:
    std::string shared_;
    std::vector<std::pair<std::string, std::shared_ptr<const Volume>>> volumes_;
    std::vector<std::pair<std::string, std::shared_ptr<const PlanVolume>>> normalized_;
};

// The plan of a scene, with everything it points into (lights, materials, workspace) held here.
class BuiltPlan {
public:
    // Throws Error(scene file, ...) when vsh_plan_workspace_size or vsh_plan_build refuse the scene.
    BuiltPlan(const SceneFile &scene, const LayoutTables &tables);
    BuiltPlan(const BuiltPlan &) = delete;
    BuiltPlan &operator=(const BuiltPlan &) = delete;

    const vsh_plan &plan() const { return plan_; }
    const vsh_scene &scene() const { return scene_; }
    // Bytes of tables the kernel reads: the plan's own, and the F/G tables unless it is ambient-only.
    size_t plan_table_bytes() const { return plan_.table_bytes; }
    size_t fg_table_bytes() const;

    // vsh_plan_shade / vsh_plan_shade_counted over n voxels; throw Error on a library failure.
    void shade(const uint32_t *voxels, uint32_t *rgba, size_t n) const;
    void shade_counted(const uint32_t *voxels, uint32_t *rgba, size_t n) const;

private:
    std::vector<vsh_scene_light> lights_;
    std::vector<vsh_scene_material> materials_;
    std::vector<uint32_t> workspace_;
    vsh_scene scene_{};
    vsh_plan plan_{};
};

// "ambient", "diffuse1 (shade.h kernel)", "lanes".
std::string family_name(vsh_plan_kernel family);

// The plain table kernel of the scene's layout over the same voxels, as the proof's baseline:
// material table from the materials' Ka, Kd, colour and alpha, the first light's codes.
std::vector<uint32_t> shade_plain(const SceneFile &scene, const LayoutTables &tables, const std::vector<uint32_t> &voxels);

} // namespace vsh
