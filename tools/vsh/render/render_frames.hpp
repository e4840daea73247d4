// render_frames.hpp - `vsh render --frames N --orbit light|view`: N renders with the light or the eye going round, and their timing.
#pragma once

#include <string>
#include <vector>

#include "render/render_run.hpp"

namespace vsh {

enum class Orbit { light, view };

// "light" or "view"; throws Error(option, ...) for anything else.
Orbit parse_orbit(const std::string &text, const std::string &option);

// --orbit's value: "light" or "view", or "light:N" / "view:N" (N frames, 1 .. 3600; frames 0
// when no count is given); throws Error(option, ...) for anything else.
struct OrbitSpec {
    Orbit what = Orbit::light;
    uint32_t frames = 0;
};
OrbitSpec parse_orbit_spec(const std::string &text, const std::string &option);

struct FrameSeries {
    RenderResult first;                 // frame 0 (the settings as given)
    std::vector<double> frame_ms;       // each frame, wall clock of the whole frame (shading set-up included)
    std::vector<double> render_ms;      // each frame, the library's render call alone
    double build_ms = 0.0;              // the run-length volume's build (once, before frame 0)
    uint64_t visited = 0, shaded = 0, samples = 0; // summed over the frames (run-length path)
    std::vector<RgbImage> images;       // every frame's image, in order, when asked for (else empty)
};

// Frame i turns the light (every light of a scene) or the view direction by 360 i / n degrees
// about the view's up vector; the run-length volume is built once and kept.  n >= 1.
// keep_images: every frame's image is kept in FrameSeries::images (an animation's frames).
FrameSeries render_frames(RenderInput &input, const RenderSettings &settings, uint32_t n, Orbit orbit,
                          bool keep_images = false);

} // namespace vsh
