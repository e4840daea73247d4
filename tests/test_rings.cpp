// test_rings.cpp - the ring metric (ring_metric.hpp) on synthetic shaded discs: smooth, with terraces, flat, and against a reference.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "image/ring_metric.hpp"

// cmocka.h declares its functions without C linkage for C++.
extern "C" {
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
}

using vsh::measure_rings;
using vsh::RingMetric;

namespace {

constexpr uint32_t side = 256;
constexpr double radius = 110.0;

// A Lambert-shaded sphere seen from the front on black.  terrace > 0: the depth at which the
// surface is seen is rounded down to multiples of `terrace` pixels and each ray's brightness
// carries the lost fraction, as a renderer with one sample per slice and hard opacity does.
std::vector<uint8_t> shaded_disc(double terrace, double flat_level = -1.0)
{
    std::vector<uint8_t> rgb(side * side * 3, 0);
    const double c = (side - 1) / 2.0;
    const double lx = -0.4, ly = 0.5, lz = std::sqrt(1.0 - lx * lx - ly * ly);
    for (uint32_t y = 0; y < side; ++y)
        for (uint32_t x = 0; x < side; ++x) {
            const double dx = (x - c) / radius, dy = (y - c) / radius, r2 = dx * dx + dy * dy;
            if (r2 >= 1.0)
                continue;
            const double nz = std::sqrt(1.0 - r2);
            double l = 30.0 + 190.0 * std::fmax(0.0, -dx * lx - dy * ly + nz * lz);
            if (terrace > 0.0) {
                const double depth = nz * radius / terrace;
                l += 8.0 * (depth - std::floor(depth)) - 4.0;
            }
            if (flat_level >= 0.0)
                l = flat_level;
            const uint8_t v = static_cast<uint8_t>(std::lround(std::fmin(255.0, std::fmax(1.0, l))));
            rgb[(y * side + x) * 3] = rgb[(y * side + x) * 3 + 1] = rgb[(y * side + x) * 3 + 2] = v;
        }
    return rgb;
}

void test_smooth_disc_has_almost_no_rings(void **state)
{
    (void)state;
    const RingMetric m = measure_rings(shaded_disc(0.0), side, side);
    std::printf("  smooth disc: p90 %.3f, RMS %.3f levels over %zu pixels\n", m.ring_p90, m.ring_rms, m.pixels);
    assert_true(m.pixels > 20000); // most of the disc's ~38,000 pixels; its rim is excluded
    assert_true(m.ring_p90 < 0.6); // the 8-bit rounding alone: |d| of uniform rounding noise
    assert_true(m.rmse_ref < 0.0); // no reference given
}

void test_terraces_are_measured(void **state)
{
    (void)state;
    const RingMetric smooth = measure_rings(shaded_disc(0.0), side, side);
    const RingMetric fine = measure_rings(shaded_disc(2.0), side, side);
    const RingMetric coarse = measure_rings(shaded_disc(6.0), side, side);
    std::printf("  terraces 2 px: p90 %.3f, 6 px: p90 %.3f (smooth %.3f)\n", fine.ring_p90, coarse.ring_p90, smooth.ring_p90);
    assert_true(fine.ring_p90 > 4.0 * smooth.ring_p90);
    assert_true(coarse.ring_p90 > 4.0 * smooth.ring_p90);
    assert_true(coarse.ring_p90 > 1.0);
    assert_int_equal(coarse.pixels, smooth.pixels); // the same coverage, so the same pixels
}

void test_flat_disc_on_black_is_zero(void **state)
{
    (void)state;
    // The silhouette against black is a 128-level edge; none of it may count.
    const RingMetric m = measure_rings(shaded_disc(0.0, 128.0), side, side);
    assert_true(m.pixels > 20000);
    assert_true(m.ring_p90 < 1e-9);
    assert_true(m.ring_rms < 1e-9);
}

void test_reference_error(void **state)
{
    (void)state;
    const std::vector<uint8_t> smooth = shaded_disc(0.0), ringed = shaded_disc(6.0);
    const RingMetric same = measure_rings(smooth, side, side, &smooth);
    const RingMetric off = measure_rings(ringed, side, side, &smooth);
    // The terraces add a sawtooth of +-4 levels: RMS 8 / sqrt(12) = 2.31 before 8-bit rounding.
    std::printf("  RMSE against the smooth reference: %.3f levels\n", off.rmse_ref);
    assert_true(same.rmse_ref == 0.0);
    assert_true(off.rmse_ref > 1.9 && off.rmse_ref < 2.7);
}

void test_size_mismatch_is_refused(void **state)
{
    (void)state;
    const std::vector<uint8_t> small(10 * 10 * 3, 100), other(11 * 10 * 3, 100);
    bool threw = false;
    try {
        (void)measure_rings(small, 11, 10);
    } catch (const std::invalid_argument &) {
        threw = true;
    }
    assert_true(threw);
    threw = false;
    try {
        (void)measure_rings(small, 10, 10, &other);
    } catch (const std::invalid_argument &) {
        threw = true;
    }
    assert_true(threw);
}

} // namespace

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_smooth_disc_has_almost_no_rings),
        cmocka_unit_test(test_terraces_are_measured),
        cmocka_unit_test(test_flat_disc_on_black_is_zero),
        cmocka_unit_test(test_reference_error),
        cmocka_unit_test(test_size_mismatch_is_refused),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
