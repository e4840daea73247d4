// ring_metric.cpp - the ring metric of ring_metric.hpp: luminance minus its Gaussian blur on covered pixels.
#include "image/ring_metric.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vsh {

namespace {

constexpr int blur_radius = 6;     // 3 sigma
constexpr double blur_sigma = 2.0; // pixels

std::vector<double> luminance(const std::vector<uint8_t> &rgb, size_t pixels)
{
    std::vector<double> l(pixels);
    for (size_t i = 0; i < pixels; ++i)
        l[i] = 0.299 * rgb[3 * i] + 0.587 * rgb[3 * i + 1] + 0.114 * rgb[3 * i + 2];
    return l;
}

// covered[i]: the pixel and its whole (2r + 1)^2 neighbourhood are inside the image and not black,
// from a summed-area table of the black pixels.
std::vector<bool> covered_neighbourhoods(const std::vector<uint8_t> &rgb, uint32_t w, uint32_t h)
{
    std::vector<uint32_t> black_sum(static_cast<size_t>(w + 1) * (h + 1), 0);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const size_t i = static_cast<size_t>(y) * w + x;
            const uint32_t black = (rgb[3 * i] | rgb[3 * i + 1] | rgb[3 * i + 2]) == 0 ? 1u : 0u;
            black_sum[(y + 1) * static_cast<size_t>(w + 1) + x + 1] = black + black_sum[y * static_cast<size_t>(w + 1) + x + 1]
                                                                    + black_sum[(y + 1) * static_cast<size_t>(w + 1) + x]
                                                                    - black_sum[y * static_cast<size_t>(w + 1) + x];
        }
    std::vector<bool> ok(static_cast<size_t>(w) * h, false);
    const int r = blur_radius;
    for (int y = r; y + r < static_cast<int>(h); ++y)
        for (int x = r; x + r < static_cast<int>(w); ++x) {
            const size_t x0 = static_cast<size_t>(x - r), x1 = static_cast<size_t>(x + r + 1);
            const size_t y0 = static_cast<size_t>(y - r), y1 = static_cast<size_t>(y + r + 1);
            const size_t s = w + 1;
            const uint32_t n = black_sum[y1 * s + x1] - black_sum[y0 * s + x1] - black_sum[y1 * s + x0] + black_sum[y0 * s + x0];
            ok[static_cast<size_t>(y) * w + x] = n == 0;
        }
    return ok;
}

// Separable Gaussian, evaluated only where it is used (edges clamp, but are never read there).
std::vector<double> blur(const std::vector<double> &l, uint32_t w, uint32_t h)
{
    double kernel[2 * blur_radius + 1], sum = 0.0;
    for (int t = -blur_radius; t <= blur_radius; ++t)
        sum += kernel[t + blur_radius] = std::exp(-0.5 * t * t / (blur_sigma * blur_sigma));
    for (double &k : kernel)
        k /= sum;
    std::vector<double> rows(l.size()), out(l.size());
    auto clampi = [](int v, int hi) { return v < 0 ? 0 : v > hi ? hi : v; };
    for (int y = 0; y < static_cast<int>(h); ++y)
        for (int x = 0; x < static_cast<int>(w); ++x) {
            double a = 0.0;
            for (int t = -blur_radius; t <= blur_radius; ++t)
                a += kernel[t + blur_radius] * l[static_cast<size_t>(y) * w + static_cast<size_t>(clampi(x + t, static_cast<int>(w) - 1))];
            rows[static_cast<size_t>(y) * w + static_cast<size_t>(x)] = a;
        }
    for (int y = 0; y < static_cast<int>(h); ++y)
        for (int x = 0; x < static_cast<int>(w); ++x) {
            double a = 0.0;
            for (int t = -blur_radius; t <= blur_radius; ++t)
                a += kernel[t + blur_radius] * rows[static_cast<size_t>(clampi(y + t, static_cast<int>(h) - 1)) * w + static_cast<size_t>(x)];
            out[static_cast<size_t>(y) * w + static_cast<size_t>(x)] = a;
        }
    return out;
}

} // namespace

RingMetric measure_rings(const std::vector<uint8_t> &rgb, uint32_t width, uint32_t height,
                         const std::vector<uint8_t> *reference)
{
    const size_t pixels = static_cast<size_t>(width) * height;
    if (rgb.size() != pixels * 3)
        throw std::invalid_argument("ring metric: the image is not width x height x 3 bytes");
    if (reference != nullptr && reference->size() != rgb.size())
        throw std::invalid_argument("ring metric: the reference is not the image's size");
    const std::vector<double> l = luminance(rgb, pixels);
    const std::vector<double> s = blur(l, width, height);
    const std::vector<bool> ok = covered_neighbourhoods(rgb, width, height);
    std::vector<double> ref;
    if (reference != nullptr)
        ref = luminance(*reference, pixels);
    RingMetric m;
    double detail = 0.0, err = 0.0;
    std::vector<double> magnitude;
    for (size_t i = 0; i < pixels; ++i) {
        if (!ok[i])
            continue;
        ++m.pixels;
        magnitude.push_back(std::fabs(l[i] - s[i]));
        detail += (l[i] - s[i]) * (l[i] - s[i]);
        if (reference != nullptr)
            err += (l[i] - ref[i]) * (l[i] - ref[i]);
    }
    if (m.pixels > 0) {
        const size_t at = (m.pixels * 9) / 10;
        std::nth_element(magnitude.begin(), magnitude.begin() + static_cast<std::ptrdiff_t>(at), magnitude.end());
        m.ring_p90 = magnitude[at];
        m.ring_rms = std::sqrt(detail / static_cast<double>(m.pixels));
        if (reference != nullptr)
            m.rmse_ref = std::sqrt(err / static_cast<double>(m.pixels));
    } else if (reference != nullptr) {
        m.rmse_ref = 0.0;
    }
    return m;
}

} // namespace vsh
