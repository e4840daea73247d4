// generate.hpp - the built-in test volumes: the paper's soft sphere, a CT-like head phantom, and the hard cases.
#pragma once

#include <string>
#include <vector>

#include "base/volume.hpp"

namespace vsh {

// 128^3 u8: value = round(255 clamp((R - r)/W + 1/2, 0, 1)), R = 44, W = 24, centre (63.5, 63.5, 63.5).
Volume make_sphere();

// 256x256x113 s16, aspect 1:1:2: air 0, skin/soft tissue ~900, skull ~1800, brain ~1040, two eyes,
// every edge a smoothstep ~3 spacing units wide.
Volume make_phantom();

// The hard cases, 64^3 u8 each:
//   flat          value 200 everywhere: every gradient is zero (ambient light only)
//   planes_pole   two plates across z, one exactly flat, one tilted 0.5 degrees: their faces'
//                 normals sit on and beside the poles (phi codes 0 and 255)
//   planes_seam   three plates across x, turned by -1.4, 0 and +1.4 degrees about z: normals
//                 on both sides of the theta seam (codes 255, 0, 1) and around theta = pi
//   noise         uniform random values 0 .. 255 from a fixed seed (xorshift32)
//   checkerboard  8-voxel cubes alternating 0 and 255: faces, edges and corners
// Plates have smoothstep faces 3 voxels wide.
Volume make_flat();
Volume make_planes_pole();
Volume make_planes_seam();
Volume make_noise();
Volume make_checkerboard();

// Every name make_builtin knows, in order: sphere, phantom, then the hard cases.
const std::vector<std::string> &builtin_names();
// The built-in volume of that name; throws Error(subject, ...) for an unknown one.
Volume make_builtin(const std::string &name, const std::string &subject);

} // namespace vsh
