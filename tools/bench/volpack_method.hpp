// volpack_method.hpp - VolPack (Lacroute's shear-warp library) as a Method: its 13-bit normals, vpShadeTable, its per-voxel lookup.
#pragma once

#include <memory>
#include <string>

#include "method.hpp"
#include "base/stats.hpp"

namespace vsh::bench {

// The volume as VolPack sees it, shared by both VolPack methods of a volume.
class VolpackVolume;

// What VolPack's normal code costs in accuracy on this volume (headline light).
struct VolpackAccuracy {
    ErrorStats nl;              // |max(0, N_code.L) - max(0, N_exact.L)| over the voxels with a non-zero gradient
    double table_vs_decode = 0; // max |vpShadeTable's N.L - max(0, vpNormal(code).L)| over all codes (a self-check)
    size_t codes_used = 0;      // distinct normal codes among those voxels
};

std::shared_ptr<VolpackVolume> make_volpack_volume(const BenchVolume &volume);

// "volpack": the scene as VolPack's lookup shader does it with several materials (a weight table
// picks each voxel's material, as vpSetLookupShader documents).  "volpack_1mat": VolPack's cheapest
// RGB lookup, its single-material path (no weight table), with the scene's last material (the
// brightest): a lower bound on any VolPack lookup, not this scene's shading where other materials lie.
std::unique_ptr<Method> make_volpack_method(const std::shared_ptr<VolpackVolume> &vp, bool single_material);

// The accuracy of VolPack's codes at `light`, from VolPack's own vpShadeTable, checked against
// vpNormal's decoding of every code.
VolpackAccuracy volpack_accuracy(const VolpackVolume &vp, const LightSetup &light);

// Human-readable facts for the report: the VolPack context's voxel layout, the view trick used.
std::string volpack_setup_note();

} // namespace vsh::bench
