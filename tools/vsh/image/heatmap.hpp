// heatmap.hpp - how two renders differ: PSNR, largest and per-pixel differences, and an amplified heat map.
#pragma once

#include <array>
#include <cstddef>
#include <string>

#include "image/render_png.hpp"

namespace vsh {

struct ImageDiff {
    size_t pixels = 0;         // all pixels
    size_t foreground = 0;     // pixels not black in at least one of the two images
    size_t within2 = 0;        // pixels whose R, G and B each differ by at most 2 levels
    size_t foreground_within2 = 0;
    int max_diff = 0;          // largest channel difference, levels
    double mse = 0.0;          // mean square channel difference over all pixels, levels^2
    double psnr = 0.0;         // 10 log10(255^2 / mse) dB; infinite when the images are equal
    std::array<size_t, 256> histogram{}; // pixels by their largest channel difference

    double within2_percent() const;
    double foreground_within2_percent() const;
    std::string psnr_string() const; // "48.21 dB" or "inf dB"
};

// The images must have the same size (else Error(subject, ...)).
ImageDiff compare_images(const RgbImage &a, const RgbImage &b, const std::string &subject);

// Each pixel's largest channel difference d, times `gain`, through a black - violet - red -
// yellow - white ramp (d * gain >= 255 is white).  Equal pixels are black.
RgbImage heat_map(const RgbImage &a, const RgbImage &b, int gain);

// A horizontal bar of the heat map's colours from 0 to 255 / gain levels, width x height.
RgbImage heat_legend(uint32_t width, uint32_t height);

} // namespace vsh
