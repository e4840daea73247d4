// heatmap.cpp - image differences: statistics over all and over foreground pixels, and the heat-map colour ramp.
#include "image/heatmap.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "base/error.hpp"
#include "base/text_table.hpp"

namespace vsh {
namespace {

// The ramp: piecewise linear through five colours at 0, 64, 128, 192, 255.
std::array<uint8_t, 3> ramp(int v)
{
    static const int stops[5][3] = {{0, 0, 0}, {90, 20, 140}, {220, 40, 40}, {250, 200, 30}, {255, 255, 255}};
    v = std::clamp(v, 0, 255);
    const int seg = std::min(3, v / 64);
    const int lo = seg * 64, hi = seg == 3 ? 255 : lo + 64;
    std::array<uint8_t, 3> c{};
    for (int k = 0; k < 3; ++k)
        c[static_cast<size_t>(k)] = static_cast<uint8_t>(
            stops[seg][k] + ((stops[seg + 1][k] - stops[seg][k]) * (v - lo) + (hi - lo) / 2) / (hi - lo));
    return c;
}

} // namespace

double ImageDiff::within2_percent() const { return pixels ? 100.0 * double(within2) / double(pixels) : 100.0; }

double ImageDiff::foreground_within2_percent() const
{
    return foreground ? 100.0 * double(foreground_within2) / double(foreground) : 100.0;
}

std::string ImageDiff::psnr_string() const { return std::isinf(psnr) ? std::string("inf dB") : fixed(psnr, 2) + " dB"; }

ImageDiff compare_images(const RgbImage &a, const RgbImage &b, const std::string &subject)
{
    if (a.width != b.width || a.height != b.height)
        throw Error(subject, "the two images differ in size: " + std::to_string(a.width) + "x" + std::to_string(a.height)
                                 + " and " + std::to_string(b.width) + "x" + std::to_string(b.height));
    ImageDiff d;
    d.pixels = static_cast<size_t>(a.width) * a.height;
    double sum = 0.0;
    for (size_t i = 0; i < d.pixels; ++i) {
        const uint8_t *p = &a.rgb[3 * i], *q = &b.rgb[3 * i];
        int worst = 0;
        bool lit = false;
        for (int c = 0; c < 3; ++c) {
            const int diff = std::abs(int(p[c]) - int(q[c]));
            worst = std::max(worst, diff);
            sum += double(diff) * double(diff);
            lit = lit || p[c] != 0 || q[c] != 0;
        }
        d.max_diff = std::max(d.max_diff, worst);
        ++d.histogram[static_cast<size_t>(worst)];
        d.within2 += worst <= 2;
        if (lit) {
            ++d.foreground;
            d.foreground_within2 += worst <= 2;
        }
    }
    d.mse = d.pixels ? sum / (3.0 * double(d.pixels)) : 0.0;
    d.psnr = d.mse > 0.0 ? 10.0 * std::log10(255.0 * 255.0 / d.mse) : std::numeric_limits<double>::infinity();
    return d;
}

RgbImage heat_map(const RgbImage &a, const RgbImage &b, int gain)
{
    RgbImage out(a.width, a.height);
    const size_t n = std::min(a.rgb.size(), b.rgb.size()) / 3;
    for (size_t i = 0; i < n; ++i) {
        int worst = 0;
        for (int c = 0; c < 3; ++c)
            worst = std::max(worst, std::abs(int(a.rgb[3 * i + c]) - int(b.rgb[3 * i + c])));
        const auto c = ramp(worst * gain);
        out.rgb[3 * i] = c[0];
        out.rgb[3 * i + 1] = c[1];
        out.rgb[3 * i + 2] = c[2];
    }
    return out;
}

RgbImage heat_legend(uint32_t width, uint32_t height)
{
    RgbImage out(width, height);
    for (uint32_t x = 0; x < width; ++x) {
        const auto c = ramp(width > 1 ? static_cast<int>(255 * x / (width - 1)) : 0);
        for (uint32_t y = 0; y < height; ++y)
            std::copy(c.begin(), c.end(), out.at(x, y));
    }
    return out;
}

} // namespace vsh
