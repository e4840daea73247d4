/* test_warp.c - the warp (vsh_render_warp) against a plain per-pixel reference: the same bytes for every view.
 *
 * The reference is the warp as it was before its spans and stepped
 * positions (render_warp.c): each output pixel's Q24 position computed afresh
 * as u0 + py du/dy + px du/dx, split as ((u + 256) >> 9) into pixel and Q15
 * weight, the four neighbours read with a bounds test each (0 outside), and
 * the two-multiplication lerp (a (32768 - f) + b f + 2^14) >> 15 per step.
 * It is compared byte for byte with the library on views from
 * vsh_render_view_init (random directions, spacings, volume and image sizes)
 * and on views whose warp coefficients are set by hand: steps of every
 * magnitude and sign, zero steps, whole-pixel steps, and rows that start
 * exactly on the thresholds where a pixel enters or leaves the image.  The
 * intermediate images are random, with many channels at 0 and 65535 (the
 * clamp to 255).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "volshade/render.h"
#include "support/testutil.h"

enum { CHANNELS = 4 };

static uint64_t ref_lerp(uint64_t a, uint64_t b, uint64_t f)
{
    return (a * (32768u - f) + b * f + 16384u) >> 15;
}

static uint64_t ref_at(const uint16_t *inter, const vsh_render_view *v, int64_t x, int64_t y, unsigned ch)
{
    if (x < 0 || y < 0 || x >= (int64_t)v->inter_w || y >= (int64_t)v->inter_h)
        return 0u;
    return inter[((size_t)y * v->inter_w + (size_t)x) * CHANNELS + ch];
}

static void ref_warp(const vsh_render_view *v, const uint16_t *inter, uint8_t *img)
{
    for (uint32_t py = 0; py < v->height; py++)
        for (uint32_t px = 0; px < v->width; px++) {
            const int64_t u = v->warp_u0 + (int64_t)py * v->warp_du_dy + (int64_t)px * v->warp_du_dx;
            const int64_t w = v->warp_v0 + (int64_t)py * v->warp_dv_dy + (int64_t)px * v->warp_dv_dx;
            const int64_t qu = (u + 256) >> 9, qv = (w + 256) >> 9;
            const int64_t x = qu >> 15, y = qv >> 15;
            const uint64_t fx = (uint64_t)(qu & 32767), fy = (uint64_t)(qv & 32767);
            uint8_t *o = img + ((size_t)py * v->width + px) * 3u;
            for (unsigned ch = 0; ch < 3u; ch++) {
                uint64_t top = ref_lerp(ref_at(inter, v, x, y, ch), ref_at(inter, v, x + 1, y, ch), fx);
                uint64_t bot = ref_lerp(ref_at(inter, v, x, y + 1, ch), ref_at(inter, v, x + 1, y + 1, ch), fx);
                uint64_t c = (ref_lerp(top, bot, fy) + 128u) >> 8;
                o[ch] = (uint8_t)(c > 255u ? 255u : c);
            }
        }
}

/* Random channels, by one of three patterns: a third 0, a third 65535, a
 * third anything; or mostly black, a tenth of the channels lit (quads of one
 * lit channel); or black around a lit disc (the background of a frame). */
static void fill_inter(uint16_t *inter, uint32_t w, uint32_t h, tu_rng *r)
{
    const uint32_t pattern = tu_below(r, 3u);
    const double cx = tu_unit(r) * w, cy = tu_unit(r) * h, rad = tu_unit(r) * (w + h) / 3.0;
    for (uint32_t y = 0; y < h; y++)
        for (uint32_t x = 0; x < w; x++)
            for (unsigned ch = 0; ch < CHANNELS; ch++) {
                const uint32_t k = tu_below(r, 3u);
                uint32_t c = k == 0u ? 0u : k == 1u ? 65535u : tu_below(r, 65536u);
                if (pattern == 1u && tu_below(r, 10u) != 0u)
                    c = 0u;
                if (pattern == 2u && (x - cx) * (x - cx) + (y - cy) * (y - cy) > rad * rad)
                    c = 0u;
                inter[((size_t)y * w + x) * CHANNELS + ch] = (uint16_t)c;
            }
}

typedef struct warp_run {
    tu_tally t;
    tu_rng r;
    unsigned long long pixels, lit; /* compared, and of those not black in the reference */
} warp_run;

static void run_begin(warp_run *run, const char *what, uint64_t seed)
{
    tu_tally_init(&run->t, what);
    tu_seed(&run->r, seed);
    run->pixels = run->lit = 0;
}

/* The counts, and a failure if any view differed or fewer than 1 / lit_share
 * of the pixels were lit (the views must show the intermediate image). */
static void run_end(warp_run *run, unsigned lit_share)
{
    printf("  %llu pixels compared, %llu of them lit\n", run->pixels, run->lit);
    assert_true(run->lit > run->pixels / lit_share);
    tu_tally_done(&run->t);
}

/* Warps one view both ways and compares; the intermediate image is filled here. */
static void compare_view(warp_run *run, const vsh_render_view *v, const char *what, unsigned c)
{
    size_t ws_bytes = 0, img_bytes = 0;
    assert_int_equal(vsh_render_workspace_size(v, &ws_bytes), VSH_OK);
    assert_int_equal(vsh_render_image_size(v, &img_bytes), VSH_OK);
    uint16_t *ws = tu_alloc(ws_bytes);
    uint8_t *got = tu_alloc(img_bytes), *want = tu_alloc(img_bytes);
    fill_inter(ws, v->inter_w, v->inter_h, &run->r);
    memset(got, 0xA5, img_bytes); /* every byte must be written */
    assert_int_equal(vsh_render_warp(v, ws, ws_bytes, got, img_bytes), VSH_OK);
    ref_warp(v, ws, want);
    size_t first = img_bytes;
    for (size_t i = 0; i < img_bytes; i++)
        if (got[i] != want[i]) {
            first = i;
            break;
        }
    TU_CHECK(&run->t, first == img_bytes,
             "%s case %u: %ux%u image of a %ux%u intermediate, steps (%lld, %lld) (%lld, %lld), start (%lld, %lld): "
             "byte %zu is %u, the reference %u",
             what, c, v->width, v->height, v->inter_w, v->inter_h, (long long)v->warp_du_dx,
             (long long)v->warp_dv_dx, (long long)v->warp_du_dy, (long long)v->warp_dv_dy, (long long)v->warp_u0,
             (long long)v->warp_v0, first, first < img_bytes ? got[first] : 0u, first < img_bytes ? want[first] : 0u);
    for (size_t p = 0; p < img_bytes / 3u; p++) {
        run->pixels++;
        if (want[3 * p] | want[3 * p + 1] | want[3 * p + 2])
            run->lit++;
    }
    free(ws);
    free(got);
    free(want);
}

static uint32_t log_uniform(tu_rng *r, double max_log2)
{
    return 1u + (uint32_t)(__builtin_exp2(tu_unit(r) * max_log2) - 1.0);
}

/* Views as the renderer makes them. */
static void test_views_from_init(void **state)
{
    warp_run run;
    (void)state;
    run_begin(&run, "warp of init views vs reference", 0x3A2F15u);
    for (unsigned c = 0; c < 400u; c++) {
        vsh_render_params p;
        vsh_render_view v;
        memset(&p, 0, sizeof p);
        p.nx = log_uniform(&run.r, 7.0);
        p.ny = log_uniform(&run.r, 7.0);
        p.nz = log_uniform(&run.r, 7.0);
        for (int a = 0; a < 3; a++) {
            p.spacing[a] = (uint16_t)(c % 4u == 0u ? 256u : 1u + tu_below(&run.r, 1024u));
            p.dir[a] = tu_range(&run.r, -VSH_RENDER_VEC_MAX, VSH_RENDER_VEC_MAX);
            p.up[a] = tu_range(&run.r, -VSH_RENDER_VEC_MAX, VSH_RENDER_VEC_MAX);
        }
        if (c % 5u == 1u) { /* axis-aligned views: steps of whole pixels or none */
            p.dir[0] = p.dir[1] = 0;
            p.dir[2] = c % 2u ? 1 : -1;
            p.up[0] = 0;
            p.up[1] = 1;
            p.up[2] = 0;
        }
        p.width = log_uniform(&run.r, 8.0);
        p.height = log_uniform(&run.r, 8.0);
        p.ert_threshold = VSH_RENDER_ERT_DEFAULT;
        if (vsh_render_view_init(&v, &p) != VSH_OK)
            continue; /* a zero dir or up parallel to it */
        compare_view(&run, &v, "init", c);
    }
    run_end(&run, 8u);
}

/* A random Q24 step: zero, a whole number of pixels, or any magnitude up to
 * 2^30 (64 intermediate pixels per output pixel), either sign. */
static int64_t random_step(tu_rng *r)
{
    const uint32_t kind = tu_below(r, 6u);
    int64_t s;
    if (kind == 0u)
        return 0;
    if (kind == 1u)
        s = (int64_t)tu_range(r, -3, 3) * ((int64_t)1 << 24);
    else
        s = (int64_t)(tu_next(r) >> (64u - (6u + tu_below(r, 25u))));
    return tu_below(r, 2u) ? -s : s;
}

/* A view of an n[0] x n[1] x n[2] volume at unit spacing along dir, up y,
 * w x h pixels: the caller then sets its warp coefficients by hand. */
static vsh_render_view hand_view(const uint32_t n[3], const int32_t dir[3], uint32_t w, uint32_t h)
{
    vsh_render_params p;
    vsh_render_view v;
    memset(&p, 0, sizeof p);
    p.nx = n[0];
    p.ny = n[1];
    p.nz = n[2];
    for (int a = 0; a < 3; a++) {
        p.spacing[a] = VSH_RENDER_SPACING_ONE;
        p.dir[a] = dir[a];
    }
    p.up[1] = 1;
    p.width = w;
    p.height = h;
    p.ert_threshold = VSH_RENDER_ERT_DEFAULT;
    assert_int_equal(vsh_render_view_init(&v, &p), VSH_OK);
    return v;
}

/* Views with warp coefficients set by hand on a valid view. */
static void test_views_by_hand(void **state)
{
    warp_run run;
    (void)state;
    run_begin(&run, "warp of hand-set views vs reference", 0x3A2F16u);
    for (unsigned c = 0; c < 600u; c++) {
        const uint32_t n[3] = {1u + tu_below(&run.r, 40u), 1u + tu_below(&run.r, 40u), 1u + tu_below(&run.r, 40u)};
        const int32_t dir[3] = {1, 2, 9};
        const uint32_t w = 1u + tu_below(&run.r, 90u);
        vsh_render_view v = hand_view(n, dir, w, 1u + tu_below(&run.r, 60u));
        v.warp_du_dx = random_step(&run.r);
        v.warp_dv_dx = random_step(&run.r);
        v.warp_du_dy = random_step(&run.r);
        v.warp_dv_dy = random_step(&run.r);
        /* start at a pixel edge of the intermediate image, minus the bias,
         * then off it by a few LSBs, or anywhere near the image */
        for (int a = 0; a < 2; a++) {
            const int64_t size = a == 0 ? (int64_t)v.inter_w : (int64_t)v.inter_h;
            int64_t at = (int64_t)tu_range(&run.r, -3, (int32_t)size + 2) * ((int64_t)1 << 24) - 256 + tu_range(&run.r, -2, 2);
            if (tu_below(&run.r, 3u) == 0u)
                at = (int64_t)(tu_next(&run.r) % (uint64_t)((size + 8) << 24)) - ((int64_t)4 << 24);
            if (a == 0)
                v.warp_u0 = at;
            else
                v.warp_v0 = at;
        }
        compare_view(&run, &v, "by hand", c);
    }
    run_end(&run, 10u);
}

/* The widest steps the view check allows: 2^49 per pixel, positions to 2^50. */
static void test_extreme_steps(void **state)
{
    warp_run run;
    const int64_t big = (int64_t)1 << 49, far = (int64_t)1 << 50;
    (void)state;
    run_begin(&run, "warp of extreme steps vs reference", 0x3A2F17u);
    for (unsigned c = 0; c < 64u; c++) {
        const uint32_t n[3] = {8u, 8u, 8u};
        const int32_t dir[3] = {0, 0, 1};
        const uint32_t w = 1u + tu_below(&run.r, 64u);
        vsh_render_view v = hand_view(n, dir, w, 1u + tu_below(&run.r, 64u));
        v.warp_du_dx = (c & 1u) ? big : -big;
        v.warp_dv_dx = (c & 2u) ? big : (c & 4u) ? 0 : -big;
        v.warp_du_dy = (c & 8u) ? big : -big;
        v.warp_dv_dy = (c & 16u) ? -big : 1 << 20;
        v.warp_u0 = (c & 32u) ? far : 3 << 23;
        v.warp_v0 = (c & 32u) ? -far : 5 << 22;
        compare_view(&run, &v, "extreme", c);
    }
    run_end(&run, 1000u);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_views_from_init),
        cmocka_unit_test(test_views_by_hand),
        cmocka_unit_test(test_extreme_steps),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
