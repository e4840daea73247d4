// frames_volume.hpp - a volume of the frame benchmark: 8-bit samples, its classification ramps, packed voxels, exact normals.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "base/volume.hpp"

namespace vsh::bench {

// The classification both renderers are given (docs/frames.md): opacity = value ramp x gradient ramp,
// a voxel below min_opacity transparent.  Value ramp: 0 up to value_lo, linear to 1 at value_hi;
// gradient ramp over the magnitude code (normalize.h, the same code VolPack's gradient field holds):
// 0 up to grad_lo, linear to 1 at grad_hi.
struct FrameRamps {
    int value_lo = 0, value_hi = 255;
    int grad_lo = 0, grad_hi = 1;
};

constexpr double frames_min_opacity = 0.05; // VolPack's VP_MIN_VOXEL_OPACITY for both
constexpr double frames_max_ray_opacity = 0.95; // VolPack's VP_MAX_RAY_OPACITY; volshade ert 62259 (Q16)

struct FrameVolume {
    std::string label;        // "cthead", "sphere", "brainsmall"
    std::string source;       // file read, or how it was generated
    Volume volume;            // 8-bit samples (the CT head scaled from 16 bits), spacing
    FrameRamps ramps;
    std::array<double, 3> up{0, 0, 1};   // world direction that is up on the screen
    std::array<double, 3> front{0, -1, 0}; // world direction the camera of the light orbit looks from
    uint32_t width = 256, height = 256;   // image size

    std::vector<uint32_t> packed;         // vsh_normalize: material = value, magnitude code, normal codes
    std::vector<std::array<float, 3>> normals; // exact unit normals (-grad / |grad|), 0 for a zero gradient

    // Value ramp alpha of material (= value) m, 0 .. 255, and the gradient ramp of code g, 0 .. 1.
    uint8_t value_alpha(uint32_t m) const;
    double grad_ramp(uint32_t g) const;
    // The voxel opacity as VolPack's classifier forms it (value table x gradient table).
    double opacity(uint32_t m, uint32_t g) const { return value_alpha(m) / 255.0 * grad_ramp(g); }
    // plan.h's integer rule for the same ramps: alpha = a * ramp(g), rounded.
    uint8_t plan_alpha(uint32_t m, uint32_t g) const;
};

// CT head from <shared>/data/cthead/ (16-bit, scaled to 8 bits: round(255 v / max)), 512x512.
FrameVolume load_frame_cthead(const std::filesystem::path &shared);
// The paper's soft sphere, 128^3 (tools/vsh/io/generate.cpp), 256x256.
FrameVolume load_frame_sphere();
// VolPack's example MRI head brainsmall.den (libvolpack1-dev), 128x128x84 8-bit after a 62-byte header, 256x256.
FrameVolume load_frame_brainsmall(const std::filesystem::path &den);

// Where Debian's libvolpack1-dev puts brainsmall.den.
std::filesystem::path brainsmall_default_path();

} // namespace vsh::bench
