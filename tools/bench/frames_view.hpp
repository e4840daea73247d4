// frames_view.hpp - the frame benchmark's cameras and lights (the two orbits) and the screen map both renderers must share.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "frames_volume.hpp"
#include "shading/light_setup.hpp"

namespace vsh::bench {

constexpr int frames_per_orbit = 36;

// One view: render.h's integer view direction (eye -> volume) and up vector, world units.
struct FrameCamera {
    std::array<int32_t, 3> dir{0, 0, 1};
    std::array<int32_t, 3> up{0, 1, 0};
};

// Eye at azimuth a (degrees, from `front` towards the screen-right side) and 20 degrees above the
// horizontal plane of `up`.  The light orbit's fixed view is a = 25; the view orbit a = 0, 10, .., 350.
FrameCamera orbit_camera(const FrameVolume &v, double azimuth_degrees);
FrameCamera fixed_camera(const FrameVolume &v);
std::vector<FrameCamera> view_orbit(const FrameVolume &v);

// The light at azimuth b (degrees, same plane) and 30 degrees above it, snapped to the code grid
// (light_setup.hpp).  The light orbit b = 0, 10, .., 350; the view orbit's fixed light b = 40
// (in front, to the right of and above the fixed view: a lit side one can check on the image).
LightSetup orbit_light(const FrameVolume &v, double azimuth_degrees);
LightSetup fixed_light(const FrameVolume &v);
std::vector<LightSetup> light_orbit(const FrameVolume &v);

// Where render.h puts a voxel for this camera (its "Geometry" paragraph, in double): voxel index
// (x, y, z) -> image x (pixels, to the right), image y (pixels, *up* from the bottom edge) and a
// depth growing away from the eye, each an affine function row[0] x + row[1] y + row[2] z + row[3].
struct ScreenMap {
    std::array<std::array<double, 4>, 3> rows{};
};
ScreenMap screen_map(const FrameVolume &v, const FrameCamera &c);

std::string orbit_description();

} // namespace vsh::bench
