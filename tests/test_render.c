/* test_render.c - the shear-warp renderer against a double oracle: view set-up, axis and oblique views, over operator, termination, callbacks, errors.
 *
 * The oracle (support/render_oracle.c) is render.h's camera in double, and
 * pixel rays in voxel-index space.  Derived bounds, in output levels (one
 * level = 1/255 of full scale):
 *
 *  - compositing n samples (render.h): <= 2n/256 before the output rounding;
 *    the warp's two Q8 roundings add 2/256, the output rounding 1/2; with
 *    the least termination (65535) a ray stops with at most (1 + n)/65536
 *    transparency left (the opacity error adds 1/65536 per sample), 255 times
 *    that in colour.  So   B(n) = 1/2 + (2n + 2)/256 + 255 (n + 1)/65536.
 *  - geometry: the warp's Q24 position of a pixel against the double camera
 *    within 2^-22 (1 + px + py + the magnitudes of the terms summed), from:
 *    unit vectors within 4 Q30 LSB (2^-28), delta = +-f_k rounded to Q30
 *    with |delta| >= 1/sqrt(513) (relative 2^-25), the Q30 coefficients, the
 *    Q40 scale and the Q24 terms each rounded once (about 2^-24 in all; the
 *    sweep in test_view_setup checks it); the Q15 warp
 *    weights quantise the position by 2^-16; an image whose values lie in
 *    0..255 changes by at most 255 per intermediate pixel along u and along v,
 *    so a position error e costs <= 2 * 255 e.
 *  - coverage: a slice sample is non-zero only within one voxel (open) of a
 *    non-transparent voxel along i and j (the bilinear support), and the
 *    warp's bilinear support adds one intermediate pixel, i.e. one voxel along
 *    i and j; with g the L-inf distance along (i, j), at the slices k of the
 *    box, from a pixel's ray to the box of voxel centres, a pixel is black
 *    when g >= 2 and full colour (within B(n)) when g <= -1.  Axis-aligned
 *    views resample slices exactly (weights 65536 and 0): black when g >= 1,
 *    full when g <= 0 - the analytic edge of the cell box is g = 1/2, so the
 *    edge is blurred over one voxel, half on each side.
 */
#include "support/fixture.h"
#include "support/testutil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "support/render_oracle.h"
#include "volshade.h"

/* Voxels: slice offsets are rounded to 1/256 (1/512), shears to 2^-16 (24
 * slices: < 2^-12), the warp within 2^-16 + 1e-5 here: 0.003 in all. */
#define EPS_POS 0.01

/* ---- scenes: an RGBA8 volume, x fastest, and its slice callback ----------- */

typedef struct scene {
    unsigned n[3];
    uint32_t *rgba;
    unsigned calls;
    int order_ok;
    int last_k, step;
} scene;

static void scene_init(scene *s, unsigned nx, unsigned ny, unsigned nz)
{
    s->n[0] = nx;
    s->n[1] = ny;
    s->n[2] = nz;
    s->rgba = tu_alloc((size_t)nx * ny * nz * 4u);
    memset(s->rgba, 0, (size_t)nx * ny * nz * 4u);
    s->calls = 0;
    s->order_ok = 1;
    s->last_k = -1;
    s->step = 0;
}

static uint32_t scene_at(const scene *s, long x, long y, long z)
{
    if (x < 0 || y < 0 || z < 0 || x >= (long)s->n[0] || y >= (long)s->n[1] || z >= (long)s->n[2]) return 0;
    return s->rgba[((size_t)z * s->n[1] + (size_t)y) * s->n[0] + (size_t)x];
}

static void scene_box(scene *s, const unsigned lo[3], const unsigned hi[3], uint32_t word)
{
    for (unsigned z = lo[2]; z <= hi[2]; z++)
        for (unsigned y = lo[1]; y <= hi[1]; y++)
            for (unsigned x = lo[0]; x <= hi[0]; x++) s->rgba[((size_t)z * s->n[1] + y) * s->n[0] + x] = word;
}

/* render.h's slice order, written independently: the other two axes
 * ascending, i fastest. */
static void slice_axes(int k, int *i, int *j)
{
    *i = k == 0 ? 1 : 0;
    *j = k == 2 ? 1 : 2;
}

static uint32_t scene_voxel(const scene *s, int k, long ii, long jj, long kk)
{
    int i, j;
    long c[3];
    slice_axes(k, &i, &j);
    c[i] = ii;
    c[j] = jj;
    c[k] = kk;
    return scene_at(s, c[0], c[1], c[2]);
}

static vsh_status scene_slice(void *ctx, vsh_axis axis, uint32_t k, uint32_t *out)
{
    scene *s = ctx;
    int i, j;
    slice_axes((int)axis, &i, &j);
    if (s->calls == 1) s->step = (int)k - s->last_k;
    if (s->calls >= 1 && (int)k - s->last_k != s->step) s->order_ok = 0;
    s->last_k = (int)k;
    s->calls++;
    for (unsigned jj = 0; jj < s->n[j]; jj++)
        for (unsigned ii = 0; ii < s->n[i]; ii++) out[jj * s->n[i] + ii] = scene_voxel(s, (int)axis, ii, jj, k);
    return VSH_OK;
}

/* ---- rendering ---------------------------------------------------------------- */

typedef struct shot {
    vsh_render_view view;
    ro_view ro;
    uint8_t *img;
    vsh_render_stats st;
    unsigned w, h;
} shot;

static vsh_render_params make_params(const unsigned n[3], const unsigned sp[3], const int dir[3], const int up[3],
                                     unsigned w, unsigned h, uint32_t thr)
{
    vsh_render_params p;
    memset(&p, 0, sizeof p);
    p.nx = n[0];
    p.ny = n[1];
    p.nz = n[2];
    for (int a = 0; a < 3; a++) {
        p.spacing[a] = (uint16_t)sp[a];
        p.dir[a] = dir[a];
        p.up[a] = up[a];
    }
    p.width = w;
    p.height = h;
    p.ert_threshold = thr;
    return p;
}

static void shoot_fn(shot *s, const unsigned n[3], const unsigned sp[3], const int dir[3], const int up[3], unsigned w,
                     unsigned h, uint32_t thr, vsh_render_slice_fn fn, void *ctx)
{
    vsh_render_params p = make_params(n, sp, dir, up, w, h, thr);
    size_t ws_bytes, img_bytes;
    assert_int_equal(vsh_render_view_init(&s->view, &p), VSH_OK);
    ro_view_init(&s->ro, n, sp, dir, up, w, h);
    assert_int_equal(vsh_render_workspace_size(&s->view, &ws_bytes), VSH_OK);
    assert_int_equal(vsh_render_image_size(&s->view, &img_bytes), VSH_OK);
    assert_int_equal(img_bytes, (size_t)w * h * 3u);
    void *ws = tu_alloc(ws_bytes); /* exactly sized: AddressSanitizer sees any access past it */
    s->img = tu_alloc(img_bytes);
    assert_int_equal(vsh_render(&s->view, fn, ctx, ws, ws_bytes, s->img, img_bytes, &s->st), VSH_OK);
    free(ws);
    s->w = w;
    s->h = h;
}

static void shoot(shot *s, scene *sc, const unsigned sp[3], const int dir[3], const int up[3], unsigned w, unsigned h,
                  uint32_t thr)
{
    sc->calls = 0;
    sc->order_ok = 1;
    sc->last_k = -1;
    shoot_fn(s, sc->n, sp, dir, up, w, h, thr, scene_slice, sc);
    /* every slice once, front to back */
    assert_int_equal(sc->calls, s->view.nk);
    assert_int_equal(s->st.slices, s->view.nk);
    assert_true(sc->order_ok);
    if (s->view.nk > 1) assert_int_equal(sc->step, s->view.k_step);
    assert_int_equal(s->st.samples + s->st.transparent + s->st.terminated,
                     (uint64_t)s->view.nk * (s->view.ni + 1u) * (s->view.nj + 1u));
}

static const uint8_t *pixel(const shot *s, unsigned px, unsigned py)
{
    return s->img + ((size_t)py * s->w + px) * 3u;
}

/* The library's intermediate position of a pixel centre, from its Q24 fields. */
static void lib_inter(const vsh_render_view *v, double px, double py, double *u, double *w)
{
    *u = ((double)v->warp_u0 + px * (double)v->warp_du_dx + py * (double)v->warp_du_dy) / 16777216.0;
    *w = ((double)v->warp_v0 + px * (double)v->warp_dv_dx + py * (double)v->warp_dv_dy) / 16777216.0;
}

/* The stated bound on the warp's position error (intermediate pixels). */
static double warp_bound(const vsh_render_view *v, double px, double py)
{
    double m = 1.0 + px + py;
    m += fabs((double)(v->warp_u0 - (int64_t)v->trans_i * 256)) / 16777216.0
         + fabs((double)(v->warp_v0 - (int64_t)v->trans_j * 256)) / 16777216.0;
    m += (px * (fabs((double)v->warp_du_dx) + fabs((double)v->warp_dv_dx))
          + py * (fabs((double)v->warp_du_dy) + fabs((double)v->warp_dv_dy))) / 16777216.0;
    return ldexp(m, -22);
}

/* Position error of a pixel: the library's index-space point at k = 0 against
 * the oracle's (the translations are compared separately: they follow the
 * rounded shear). */
static double warp_error(const shot *s, double px, double py)
{
    double lu, lv, ou, ov;
    lib_inter(&s->view, px, py, &lu, &lv);
    ro_pixel_inter(&s->ro, px, py, &ou, &ov);
    lu -= s->view.trans_i / 65536.0;
    lv -= s->view.trans_j / 65536.0;
    ou -= s->ro.trans[s->ro.i];
    ov -= s->ro.trans[s->ro.j];
    return fmax(fabs(lu - ou), fabs(lv - ov));
}

static double bound_n(unsigned n)
{
    return 0.5 + (2.0 * n + 2.0) / 256.0 + 255.0 * (n + 1.0) / 65536.0;
}

static void print_bound(const tu_worst *w, double bound, const char *unit)
{
    printf("  worst %-52s %.6g %s  (bound %.6g; %s)\n", w->what, w->worst, unit, bound, w->seen ? w->where : "none");
    fflush(stdout);
}

/* ---- the model oracle: render.h's compositing, in double ---------------------- */

/* Composite of intermediate pixel (U, V): every slice front to back,
 * bilinearly sampled at (U - off_i(k), V - off_j(k)), off = t + s k (exact),
 * opacity-weighted colour, the over operator. */
static void model_ray(const scene *sc, const ro_view *ro, long U, long V, double out[3])
{
    int k = ro->k, i = ro->i, j = ro->j;
    long nk = (long)ro->n[k];
    double acc[3] = {0, 0, 0}, a = 0;
    int front_up = ro->f[k] > 0;
    for (long step = 0; step < nk; step++) {
        long kk = front_up ? step : nk - 1 - step;
        double x = U - (ro->trans[i] + ro->shear[i] * kk), y = V - (ro->trans[j] + ro->shear[j] * kk);
        double x0 = floor(x), y0 = floor(y), fx = x - x0, fy = y - y0;
        double c[3] = {0, 0, 0}, alpha = 0;
        for (int cy = 0; cy < 2; cy++)
            for (int cx = 0; cx < 2; cx++) {
                double w = (cx ? fx : 1 - fx) * (cy ? fy : 1 - fy);
                uint32_t word = scene_voxel(sc, k, (long)x0 + cx, (long)y0 + cy, kk);
                double q = w * ro_alpha(word >> 24);
                alpha += q;
                c[0] += q * (word & 255u);
                c[1] += q * ((word >> 8) & 255u);
                c[2] += q * ((word >> 16) & 255u);
            }
        ro_over(acc, &a, c, alpha);
    }
    for (int ch = 0; ch < 3; ch++) out[ch] = acc[ch];
}

/* The model's output pixel: bilinear over the four intermediate pixels around
 * the pixel's exact intermediate position (zero outside the volume's rays). */
static void model_pixel(const scene *sc, const ro_view *ro, unsigned px, unsigned py, double out[3])
{
    double u, v;
    ro_pixel_inter(ro, px, py, &u, &v);
    double u0 = floor(u), v0 = floor(v), fu = u - u0, fv = v - v0;
    out[0] = out[1] = out[2] = 0;
    for (int cy = 0; cy < 2; cy++)
        for (int cx = 0; cx < 2; cx++) {
            double w = (cx ? fu : 1 - fu) * (cy ? fv : 1 - fv), c[3];
            if (w == 0) continue;
            model_ray(sc, ro, (long)u0 + cx, (long)v0 + cy, c);
            for (int ch = 0; ch < 3; ch++) out[ch] += w * c[ch];
        }
}

/* Every pixel against the model, within B(nk) + 2 * 255 (position error). */
static void check_model(const scene *sc, const shot *s, const char *name, tu_worst *worst, tu_worst *ratio)
{
    unsigned nk = s->view.nk;
    double shear_err = nk * (fabs(s->view.shear_i / 65536.0 - s->ro.shear[s->ro.i])
                             + fabs(s->view.shear_j / 65536.0 - s->ro.shear[s->ro.j]));
    for (unsigned py = 0; py < s->h; py++)
        for (unsigned px = 0; px < s->w; px++) {
            double e[3];
            model_pixel(sc, &s->ro, px, py, e);
            double geo = warp_bound(&s->view, px, py) + ldexp(1.0, -16) + shear_err;
            double bound = bound_n(nk) + 2.0 * 255.0 * geo;
            const uint8_t *p = pixel(s, px, py);
            for (int ch = 0; ch < 3; ch++) {
                double d = fabs(p[ch] - e[ch]);
                tu_worst_add(worst, d, "%s px (%u, %u) ch %d: %u vs %.4f", name, px, py, ch, p[ch], e[ch]);
                tu_worst_add(ratio, d / bound, "%s px (%u, %u) ch %d: %u vs %.4f, bound %.4f", name, px, py, ch,
                             p[ch], e[ch], bound);
            }
        }
}

/* ---- coverage: the L-inf distance of a pixel's ray from a box ------------------ */

/* min over the box's slices k (integers lo_k .. hi_k) of the distance along
 * i and j from the ray to [lo, hi] (negative inside). */
static double ray_box_g(const ro_view *ro, const double o[3], const double d[3], const unsigned lo[3],
                        const unsigned hi[3])
{
    double g = INFINITY;
    for (unsigned kk = lo[ro->k]; kk <= hi[ro->k]; kk++) {
        double xi, xj;
        ro_ray_at_k(ro, o, d, kk, &xi, &xj);
        double ei = fmax(lo[ro->i] - xi, xi - hi[ro->i]), ej = fmax(lo[ro->j] - xj, xj - hi[ro->j]);
        g = fmin(g, fmax(ei, ej));
    }
    return g;
}

/* Does the ray of (continuous) pixel position (px, py) meet the cell box
 * [lo - 1/2, hi + 1/2] of the voxels? */
static int cell_hit(const ro_view *ro, const unsigned lo[3], const unsigned hi[3], double px, double py)
{
    double o[3], d[3], l[3], h[3];
    ro_pixel_ray(ro, px, py, o, d);
    for (int a = 0; a < 3; a++) {
        l[a] = lo[a] - 0.5;
        h[a] = hi[a] + 0.5;
    }
    return ro_line_box(o, d, l, h);
}

/* Distance in pixels from pixel (px, py)'s centre to the analytic
 * silhouette (where cell_hit changes), searched along 24 directions in steps
 * of 1/16 pixel up to `radius`; radius + 1 if not found. */
static double silhouette_distance(const ro_view *ro, const unsigned lo[3], const unsigned hi[3], unsigned px,
                                  unsigned py, double radius)
{
    int here = cell_hit(ro, lo, hi, px, py);
    double best = radius + 1.0;
    for (int q = 0; q < 24; q++) {
        double ang = q * (2.0 * 3.14159265358979323846 / 24.0), dx = cos(ang), dy = sin(ang);
        for (double t = 1.0 / 16.0; t <= fmin(radius, best); t += 1.0 / 16.0)
            if (cell_hit(ro, lo, hi, px + t * dx, py + t * dy) != here) {
                best = fmin(best, t);
                break;
            }
    }
    return best;
}

/* The half-level edge's distance bound in pixels for a view.  Oblique: a
 * non-zero pixel's ray passes within 3/2 voxel along i and j of the cell box
 * at some slice, a not-full one within 3/2 inside, and the cell box reaches
 * 1/2 voxel beyond the first and last slice along k: in the image
 * (3/2 sqrt(s_i^2 + s_j^2) + 1/2 s_k) / lambda pixels.  Axis-aligned: the
 * edge band is g in (0, 1), 1/2 voxel each side of the cell box's edge, which
 * is seen square on: 1/2 max(s_i, s_j) / lambda. */
static double half_edge_px_bound(const ro_view *ro, int axis_aligned)
{
    double si = ro->s[ro->i], sj = ro->s[ro->j], sk = ro->s[ro->k];
    if (axis_aligned) return 0.5 * fmax(si, sj) / ro->lambda;
    return (1.5 * sqrt(si * si + sj * sj) + 0.5 * sk) / ro->lambda;
}

typedef struct coverage {
    tu_worst half_px, half_px_ratio;
    double px_bound;
    tu_worst full, black, half;
    double band_lo, band_hi; /* smallest g of a pixel not full, largest of one not black */
    unsigned n_full, n_black, n_edge;
} coverage;

static void coverage_init(coverage *c)
{
    tu_worst_init(&c->full, "|pixel - colour| where the ray is inside");
    tu_worst_init(&c->black, "pixel where the ray is outside");
    tu_worst_init(&c->half, "half-level edge from the cell box");
    tu_worst_init(&c->half_px, "half-level edge from the analytic silhouette");
    tu_worst_init(&c->half_px_ratio, "half-level edge distance / its bound");
    c->px_bound = 1.0;
    c->band_lo = INFINITY;
    c->band_hi = -INFINITY;
    c->n_full = c->n_black = c->n_edge = 0;
}

static int bright0(const uint8_t col[3])
{
    return col[2] > col[0] ? 2 : 0;
}

/* An opaque box of one colour (not black): full colour where g <= g_full, black where
 * g >= g_black (render.h's supports, derived above). */
static void check_coverage(const shot *s, const unsigned lo[3], const unsigned hi[3], const uint8_t col[3],
                           double g_full, double g_black, const char *name, coverage *c, tu_tally *t)
{
    double bound = bound_n(s->view.nk);
    int bright = col[1] > col[bright0(col)] ? 1 : bright0(col);
    c->px_bound = half_edge_px_bound(&s->ro, g_full == 0.0);
    for (unsigned py = 0; py < s->h; py++)
        for (unsigned px = 0; px < s->w; px++) {
            double o[3], d[3];
            ro_pixel_ray(&s->ro, px, py, o, d);
            double g = ray_box_g(&s->ro, o, d, lo, hi);
            const uint8_t *p = pixel(s, px, py);
            int full = 1, black = 1, lit = p[bright] * 2 >= col[bright];
            double dev = 0;
            for (int ch = 0; ch < 3; ch++) {
                dev = fmax(dev, fabs((double)p[ch] - col[ch]));
                if (p[ch] != 0) black = 0;
            }
            full = dev <= bound;
            if (!full) c->band_lo = fmin(c->band_lo, g);
            if (!black) c->band_hi = fmax(c->band_hi, g);
            if (g <= g_full - EPS_POS) {
                c->n_full++;
                tu_worst_add(&c->full, dev, "%s px (%u, %u) g %.3f", name, px, py, g);
                TU_CHECK(t, full, "%s px (%u, %u) g %.3f: (%u, %u, %u), want the colour within %.3f", name, px, py,
                         g, p[0], p[1], p[2], bound);
            } else if (g >= g_black + EPS_POS) {
                c->n_black++;
                tu_worst_add(&c->black, fmax(p[0], fmax(p[1], p[2])), "%s px (%u, %u) g %.3f", name, px, py, g);
                TU_CHECK(t, black, "%s px (%u, %u) g %.3f: (%u, %u, %u), want black", name, px, py, g, p[0], p[1],
                         p[2]);
            } else {
                c->n_edge++;
            }
            /* the cell box's edge is g = 1/2: where the half level disagrees */
            if (lit != (g <= 0.5)) tu_worst_add(&c->half, fabs(g - 0.5), "%s px (%u, %u)", name, px, py);
            /* and in pixels, from the analytic silhouette of the cell box */
            if (lit != cell_hit(&s->ro, lo, hi, px, py)) {
                double dpx = silhouette_distance(&s->ro, lo, hi, px, py, c->px_bound + 1.0);
                tu_worst_add(&c->half_px, dpx, "%s px (%u, %u)", name, px, py);
                tu_worst_add(&c->half_px_ratio, dpx / c->px_bound, "%s px (%u, %u): %.3f px, bound %.3f", name, px,
                             py, dpx, c->px_bound);
            }
        }
}

/* ---- tests ------------------------------------------------------------------------ */

static void test_view_setup(void **state)
{
    (void)state;
    static const struct {
        unsigned n[3], sp[3];
        int dir[3], up[3];
        vsh_axis axis;
        uint32_t k_first;
        int32_t step, si, sj;
        uint32_t iw, ih;
    } cases[] = {
        {{20, 16, 12}, {1, 1, 1}, {0, 0, 1}, {0, 1, 0}, VSH_AXIS_Z, 0, 1, 0, 0, 21, 17},
        {{20, 16, 12}, {1, 1, 1}, {0, 0, -3}, {0, 1, 0}, VSH_AXIS_Z, 11, -1, 0, 0, 21, 17},
        {{20, 16, 12}, {1, 1, 1}, {7, 0, 0}, {0, 0, 1}, VSH_AXIS_X, 0, 1, 0, 0, 17, 13},
        {{20, 16, 12}, {1, 1, 1}, {0, -1, 0}, {0, 0, 1}, VSH_AXIS_Y, 15, -1, 0, 0, 21, 13},
        {{20, 16, 12}, {1, 1, 1}, {1, 1, 1}, {0, 0, 1}, VSH_AXIS_Z, 0, 1, -65536, -65536, 32, 28},
        {{20, 16, 12}, {1, 1, 1}, {1, -2, 3}, {0, 1, 0}, VSH_AXIS_Z, 0, 1, -21845, 43691, 24, 24},
        {{20, 16, 12}, {1, 1, 1}, {-5, 1, 2}, {0, 0, 1}, VSH_AXIS_X, 19, -1, 13107, 26214, 20, 20},
        /* spacing: (0, 3, 2) on 1:1:2 is (0, 3, 1) in voxels -> y; (0, 2, 4) ties -> z */
        {{20, 16, 12}, {1, 1, 2}, {0, 3, 2}, {1, 0, 0}, VSH_AXIS_Y, 0, 1, 0, -21845, 21, 18},
        {{20, 16, 12}, {1, 1, 2}, {0, 2, 4}, {1, 0, 0}, VSH_AXIS_Z, 0, 1, 0, -65536, 21, 28},
        {{20, 16, 12}, {1, 1, 2}, {0, 3, 7}, {1, 0, 0}, VSH_AXIS_Z, 0, 1, 0, -56174, 21, 26},
    };
    tu_tally t;
    tu_tally_init(&t, "view set-up: fixed cases");
    for (unsigned c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        vsh_render_params p = make_params(cases[c].n, cases[c].sp, cases[c].dir, cases[c].up, 64, 48, 62259);
        vsh_render_view v;
        assert_int_equal(vsh_render_view_init(&v, &p), VSH_OK);
        TU_CHECK(&t, v.axis == cases[c].axis, "case %u: axis %d", c, (int)v.axis);
        TU_CHECK(&t, v.k_first == cases[c].k_first && v.k_step == cases[c].step, "case %u: k %u step %d", c,
                 v.k_first, v.k_step);
        TU_CHECK(&t, v.shear_i == cases[c].si && v.shear_j == cases[c].sj, "case %u: shear %d %d", c, v.shear_i,
                 v.shear_j);
        TU_CHECK(&t, v.inter_w == cases[c].iw && v.inter_h == cases[c].ih, "case %u: inter %u x %u", c, v.inter_w,
                 v.inter_h);
    }
    tu_tally_done(&t);

    /* A sweep of random views, dimensions 1..4096, spacing 1..65535, components
     * up to 2^14, images 1..4096: the set-up against the oracle. */
    tu_rng r;
    tu_seed(&r, 0x5EA12u);
    tu_tally_init(&t, "view set-up: random views against the oracle");
    tu_worst shear_w, pos_w, pos_abs;
    tu_worst_init(&shear_w, "shear error");
    tu_worst_init(&pos_w, "warp position error / its bound");
    tu_worst_init(&pos_abs, "warp position error where the volume is");
    for (unsigned c = 0; c < 4000; c++) {
        unsigned n[3], sp[3], w, h;
        int dir[3], up[3];
        for (int a = 0; a < 3; a++) {
            n[a] = 1u + (unsigned)(exp2(tu_unit(&r) * 12.0) - 1.0);
            /* whole ratios 1..16, any UQ8.8 spacing, or 1 */
            sp[a] = c % 3 == 1 ? 1u + tu_below(&r, 16) : c % 3 == 2 ? 1u + tu_below(&r, VSH_RENDER_SPACING_MAX) : 1u;
            int big = c % 4 == 0 ? 16384 : c % 4 == 1 ? 3 : 300;
            dir[a] = tu_range(&r, -big, big);
            up[a] = tu_range(&r, -big, big);
        }
        w = 1u + (unsigned)(exp2(tu_unit(&r) * 12.0) - 1.0);
        h = 1u + (unsigned)(exp2(tu_unit(&r) * 12.0) - 1.0);
        if (c % 2) {
            w = 1u + tu_below(&r, 512);
            h = 1u + tu_below(&r, 512);
        }
        vsh_render_params p = make_params(n, sp, dir, up, w, h, 1u + tu_below(&r, 65535));
        shot s;
        vsh_status st = vsh_render_view_init(&s.view, &p);
        long long cr[3] = {(long long)dir[1] * up[2] - (long long)dir[2] * up[1],
                           (long long)dir[2] * up[0] - (long long)dir[0] * up[2],
                           (long long)dir[0] * up[1] - (long long)dir[1] * up[0]};
        if (dir[0] == 0 && dir[1] == 0 && dir[2] == 0) {
            TU_CHECK(&t, st == VSH_ERR_ZERO, "case %u: zero dir gives %d", c, st);
            continue;
        }
        if (cr[0] == 0 && cr[1] == 0 && cr[2] == 0) {
            TU_CHECK(&t, st == VSH_ERR_RANGE, "case %u: up parallel gives %d", c, st);
            continue;
        }
        TU_CHECK(&t, st == VSH_OK, "case %u: status %d", c, st);
        if (st != VSH_OK) continue;
        ro_view_init(&s.ro, n, sp, dir, up, w, h);
        TU_CHECK(&t, (int)s.view.axis == s.ro.k && (int)s.view.axis_i == s.ro.i && (int)s.view.axis_j == s.ro.j,
                 "case %u: axes %d %d %d, oracle %d %d %d", c, s.view.axis, s.view.axis_i, s.view.axis_j, s.ro.k,
                 s.ro.i, s.ro.j);
        TU_CHECK(&t, s.view.k_step == (dir[s.ro.k] > 0 ? 1 : -1), "case %u: step", c);
        double esi = fabs(s.view.shear_i - 65536.0 * s.ro.shear[s.ro.i]);
        double esj = fabs(s.view.shear_j - 65536.0 * s.ro.shear[s.ro.j]);
        tu_worst_add(&shear_w, fmax(esi, esj), "case %u", c);
        TU_CHECK(&t, esi <= 0.5 + 1e-6 && esj <= 0.5 + 1e-6, "case %u: shear %d %d vs %.3f %.3f", c,
                 s.view.shear_i, s.view.shear_j, 65536.0 * s.ro.shear[s.ro.i], 65536.0 * s.ro.shear[s.ro.j]);
        /* translation and intermediate size, from render.h's definition */
        int32_t si = s.view.shear_i, sj = s.view.shear_j, nk1 = (int32_t)s.view.nk - 1;
        TU_CHECK(&t, s.view.trans_i == (si < 0 ? -si * nk1 : 0) && s.view.trans_j == (sj < 0 ? -sj * nk1 : 0),
                 "case %u: trans", c);
        long mi = 0, mj = 0;
        for (long k = 0; k <= nk1; k += nk1 > 0 ? nk1 : 1) {
            mi = fmax(mi, floor((double)((s.view.trans_i + si * k + 128) >> 8) / 256.0));
            mj = fmax(mj, floor((double)((s.view.trans_j + sj * k + 128) >> 8) / 256.0));
        }
        TU_CHECK(&t, s.view.inter_w == s.view.ni + 1u + (unsigned)mi && s.view.inter_h == s.view.nj + 1u + (unsigned)mj,
                 "case %u: inter %u x %u", c, s.view.inter_w, s.view.inter_h);
        /* warp: corners and centre of the image */
        double pts[5][2] = {{0, 0}, {w - 1.0, 0}, {0, h - 1.0}, {w - 1.0, h - 1.0}, {w / 2, h / 2}};
        for (int q = 0; q < 5; q++) {
            double e = warp_error(&s, pts[q][0], pts[q][1]), b = warp_bound(&s.view, pts[q][0], pts[q][1]);
            tu_worst_add(&pos_w, e / b, "case %u px (%.0f, %.0f): %.3g px", c, pts[q][0], pts[q][1], e);
            double lu, lv;
            lib_inter(&s.view, pts[q][0], pts[q][1], &lu, &lv);
            if (lu >= -1 && lv >= -1 && lu <= s.view.inter_w && lv <= s.view.inter_h)
                tu_worst_add(&pos_abs, e, "case %u px (%.0f, %.0f)", c, pts[q][0], pts[q][1]);
            TU_CHECK(&t, e <= b, "case %u px (%.0f, %.0f): warp error %.3g > bound %.3g", c, pts[q][0], pts[q][1], e, b);
        }
        size_t ws, bound;
        assert_int_equal(vsh_render_workspace_size(&s.view, &ws), VSH_OK);
        assert_int_equal(vsh_render_workspace_bound(n[0], n[1], n[2], &bound), VSH_OK);
        TU_CHECK(&t, ws <= bound, "case %u: workspace %zu above the bound %zu", c, ws, bound);
    }
    print_bound(&shear_w, 0.5, "Q16 LSB");
    print_bound(&pos_w, 1.0, "");
    tu_worst_print(&pos_abs, "intermediate px");
    tu_tally_done(&t);
}

static const int axis_dirs[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
static const int axis_ups[6][3] = {{0, 0, 1}, {0, 1, 0}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
static const char *axis_names[6] = {"+x", "-x", "+y", "-y", "+z", "-z"};

/* An opaque box seen along +-x, +-y, +-z: its colour where it projects, black
 * elsewhere, the edge blurred over one voxel; and every pixel against the model. */
static void test_opaque_slab_axis_views(void **state)
{
    (void)state;
    static const unsigned sps[2][3] = {{1, 1, 1}, {1, 1, 2}};
    /* a thick slab, and a single slice of alpha 255 (seen edge-on along x and y) */
    static const unsigned los[2][3] = {{4, 3, 5}, {2, 3, 6}}, his[2][3] = {{13, 11, 8}, {17, 12, 6}};
    const uint8_t col[3] = {200, 120, 40};
    tu_tally t;
    tu_tally_init(&t, "opaque slab and slice, axis views: coverage");
    coverage cov;
    coverage_init(&cov);
    tu_worst model, ratio;
    tu_worst_init(&model, "|pixel - model|, opaque slab and slice, axis views");
    tu_worst_init(&ratio, "|pixel - model| / bound");
    for (int b = 0; b < 2; b++) {
        scene sc;
        scene_init(&sc, 20, 16, 12);
        scene_box(&sc, los[b], his[b], vsh_rgba_pack(col[0], col[1], col[2], 255));
        for (int s_i = 0; s_i < 2; s_i++)
            for (int a = 0; a < 6; a++) {
                shot s;
                char name[64];
                snprintf(name, sizeof name, "%s %s spacing %u:%u:%u", b ? "slice" : "slab", axis_names[a],
                         sps[s_i][0], sps[s_i][1], sps[s_i][2]);
                shoot(&s, &sc, sps[s_i], axis_dirs[a], axis_ups[a], 57, 41, 62259);
                check_coverage(&s, los[b], his[b], col, 0.0, 1.0, name, &cov, &t);
                check_model(&sc, &s, name, &model, &ratio);
                /* an opaque slab ends the rays at its front face */
                TU_CHECK(&t, s.st.terminated > 0, "%s: no ray terminated", name);
                free(s.img);
            }
        free(sc.rgba);
    }
    print_bound(&cov.full, bound_n(12), "levels");
    print_bound(&cov.black, 0.0, "levels");
    printf("  pixels: %u inside, %u outside, %u in the edge band; observed band g in [%.3f, %.3f] voxels (bound "
           "[0, 1])\n",
           cov.n_full, cov.n_black, cov.n_edge, cov.band_lo, cov.band_hi);
    print_bound(&cov.half, 0.5, "voxels");
    tu_worst_print(&cov.half_px, "px");
    print_bound(&cov.half_px_ratio, 1.0, "");
    TU_CHECK(&t, cov.half_px_ratio.worst <= 1.0, "half-level edge beyond its pixel bound");
    tu_worst_print(&model, "levels");
    print_bound(&ratio, 1.0, "");
    TU_CHECK(&t, ratio.worst <= 1.0, "model bound exceeded: %.4f", ratio.worst);
    TU_CHECK(&t, cov.half.worst <= 0.5 + EPS_POS, "half-level edge %.4f voxels from the cell box", cov.half.worst);
    tu_tally_done(&t);
}

/* n slices of opacity a: the colour times 1 - (1 - a)^n inside the stack. */
static void test_semitransparent_stack(void **state)
{
    (void)state;
    static const unsigned ns[] = {1, 2, 3, 5, 8, 16, 32};
    static const unsigned alphas[] = {8, 64, 127, 128, 200, 254, 255};
    const uint8_t col[3] = {250, 180, 90};
    const unsigned sp[3] = {1, 1, 1};
    tu_tally t;
    tu_tally_init(&t, "semi-transparent stacks: 1 - (1 - a)^n");
    tu_worst w, ratio;
    tu_worst_init(&w, "|pixel - c (1 - (1 - a)^n)|");
    tu_worst_init(&ratio, "|pixel - c (1 - (1 - a)^n)| / B(n)");
    for (unsigned in = 0; in < sizeof ns / sizeof ns[0]; in++)
        for (unsigned ia = 0; ia < sizeof alphas / sizeof alphas[0]; ia++)
            for (int a = 0; a < 6; a++) {
                unsigned n = ns[in], k = (unsigned)a / 2, dims[3] = {14, 12, 10}, lo[3] = {3, 2, 2}, hi[3] = {10, 9, 7};
                dims[k] = n + 4;
                lo[k] = 2;
                hi[k] = n + 1;
                scene sc;
                scene_init(&sc, dims[0], dims[1], dims[2]);
                scene_box(&sc, lo, hi, vsh_rgba_pack(col[0], col[1], col[2], alphas[ia]));
                shot s;
                shoot(&s, &sc, sp, axis_dirs[a], axis_ups[a], 40, 40, VSH_RENDER_ERT_MAX);
                double keep = 1.0 - pow(1.0 - ro_alpha(alphas[ia]), n), b = bound_n(s.view.nk);
                unsigned checked = 0;
                for (unsigned py = 0; py < s.h; py++)
                    for (unsigned px = 0; px < s.w; px++) {
                        double o[3], d[3];
                        ro_pixel_ray(&s.ro, px, py, o, d);
                        if (ray_box_g(&s.ro, o, d, lo, hi) > -EPS_POS) continue; /* all four neighbours inside */
                        checked++;
                        const uint8_t *p = pixel(&s, px, py);
                        for (int ch = 0; ch < 3; ch++) {
                            double e = col[ch] * keep, dv = fabs(p[ch] - e);
                            tu_worst_add(&w, dv, "n %u a %u %s ch %d: %u vs %.4f", n, alphas[ia], axis_names[a], ch,
                                         p[ch], e);
                            tu_worst_add(&ratio, dv / b, "n %u a %u %s ch %d", n, alphas[ia], axis_names[a], ch);
                            TU_CHECK(&t, dv <= b, "n %u a %u %s px (%u, %u) ch %d: %u vs %.4f (bound %.4f)", n,
                                     alphas[ia], axis_names[a], px, py, ch, p[ch], e, b);
                        }
                    }
                TU_CHECK(&t, checked > 100, "n %u %s: only %u interior pixels", n, axis_names[a], checked);
                free(s.img);
                free(sc.rgba);
            }
    tu_worst_print(&w, "levels");
    print_bound(&ratio, 1.0, "");
    tu_tally_done(&t);

    /* Order: a red veil in front of blue, then behind it. */
    tu_tally_init(&t, "two slabs: front to back order");
    scene sc;
    scene_init(&sc, 12, 12, 8);
    const unsigned lo1[3] = {2, 2, 2}, hi1[3] = {9, 9, 3}, lo2[3] = {2, 2, 4}, hi2[3] = {9, 9, 5};
    scene_box(&sc, lo1, hi1, vsh_rgba_pack(255, 0, 0, 100));
    scene_box(&sc, lo2, hi2, vsh_rgba_pack(0, 0, 255, 180));
    for (int a = 4; a < 6; a++) {
        shot s;
        shoot(&s, &sc, sp, axis_dirs[a], axis_ups[a], 36, 36, VSH_RENDER_ERT_MAX);
        double ar = ro_alpha(100), ab = ro_alpha(180), acc[3] = {0, 0, 0}, A = 0;
        double red[3] = {255 * ar, 0, 0}, blue[3] = {0, 0, 255 * ab};
        for (int l = 0; l < 4; l++) {
            int is_red = (a == 4) == (l < 2); /* +z: z = 2, 3 (red) first */
            ro_over(acc, &A, is_red ? red : blue, is_red ? ar : ab);
        }
        const uint8_t *p = pixel(&s, 18, 18);
        double b = bound_n(4);
        printf("  %s: centre (%u, %u, %u), over operator (%.3f, %.3f, %.3f), bound %.3f\n", axis_names[a], p[0],
               p[1], p[2], acc[0], acc[1], acc[2], b);
        TU_CHECK(&t, fabs(p[0] - acc[0]) <= b && p[1] == 0 && fabs(p[2] - acc[2]) <= b, "%s: (%u, %u, %u)",
                 axis_names[a], p[0], p[1], p[2]);
        free(s.img);
    }
    tu_tally_done(&t);
    free(sc.rgba);
}

/* Random volumes, views whose shears are multiples of 1/256 (so the slices'
 * Q8 weights are exact): every pixel against the model in double. */
static void test_model_random(void **state)
{
    (void)state;
    static const struct {
        int dir[3], up[3];
        unsigned sp[3];
    } views[] = {
        {{0, 0, 1}, {0, 1, 0}, {1, 1, 1}},   {{0, 0, -1}, {1, 0, 0}, {1, 1, 1}},  {{1, 0, 0}, {0, 0, 1}, {1, 1, 1}},
        {{0, -1, 0}, {0, 0, 1}, {1, 1, 1}},  {{1, 1, 1}, {0, 0, 1}, {1, 1, 1}},   {{-1, 1, -1}, {0, 1, 0}, {1, 1, 1}},
        {{1, 0, 2}, {0, 1, 0}, {1, 1, 1}},   {{2, 1, -4}, {0, 1, 0}, {1, 1, 1}},  {{-3, 4, 4}, {1, 0, 0}, {1, 1, 1}},
        {{4, -1, 2}, {0, 0, 1}, {1, 1, 1}},  {{1, 1, 2}, {0, 1, 0}, {1, 1, 2}},   {{-2, 1, 4}, {0, 0, 1}, {2, 1, 2}},
        {{8, -2, 5}, {0, 0, 1}, {1, 1, 1}},  {{-5, 8, 1}, {0, 0, 1}, {1, 1, 1}},
    };
    tu_rng r;
    tu_seed(&r, 0xC0FFEEu);
    scene sc;
    scene_init(&sc, 13, 11, 9);
    for (size_t v = 0; v < (size_t)13 * 11 * 9; v++) {
        uint32_t a8 = tu_below(&r, 10) == 0 ? 255u : tu_below(&r, 3) == 0 ? 0u : tu_below(&r, 70);
        sc.rgba[v] = vsh_rgba_pack(tu_below(&r, 256), tu_below(&r, 256), tu_below(&r, 256), a8);
    }
    tu_tally t;
    tu_tally_init(&t, "random volume against the model");
    tu_worst model, ratio;
    tu_worst_init(&model, "|pixel - model|, random volume");
    tu_worst_init(&ratio, "|pixel - model| / bound");
    for (unsigned q = 0; q < sizeof views / sizeof views[0]; q++) {
        shot s;
        char name[64];
        snprintf(name, sizeof name, "dir (%d, %d, %d)", views[q].dir[0], views[q].dir[1], views[q].dir[2]);
        shoot(&s, &sc, views[q].sp, views[q].dir, views[q].up, 47, 39, VSH_RENDER_ERT_MAX);
        TU_CHECK(&t, (s.view.shear_i & 255) == 0 && (s.view.shear_j & 255) == 0, "%s: shear not dyadic", name);
        check_model(&sc, &s, name, &model, &ratio);
        free(s.img);
    }
    tu_worst_print(&model, "levels");
    print_bound(&ratio, 1.0, "");
    TU_CHECK(&t, ratio.worst <= 1.0, "bound exceeded: %.4f", ratio.worst);
    tu_tally_done(&t);
    free(sc.rgba);
}

/* Oblique views of an opaque cube and a box: the silhouette where the
 * analytic projection puts it. */
static void test_oblique_silhouette(void **state)
{
    (void)state;
    static const struct {
        int dir[3], up[3];
        unsigned sp[3];
    } views[] = {
        {{1, 1, 1}, {0, 0, 1}, {1, 1, 1}},     {{1, -2, 3}, {0, 1, 0}, {1, 1, 1}},   {{-2, 1, -1}, {0, 0, 1}, {1, 1, 1}},
        {{3, 1, -2}, {0, 1, 0}, {1, 1, 1}},    {{-1, -3, -2}, {1, 0, 0}, {1, 1, 1}}, {{5, 4, 3}, {0, 0, 1}, {1, 1, 1}},
        {{1, -2, 3}, {0, 1, 0}, {1, 1, 2}},    {{-3, 2, 2}, {0, 0, 1}, {2, 1, 1}},   {{7, -3, 11}, {2, 5, 0}, {1, 2, 3}},
        {{-40, 3, 17}, {0, 0, 1}, {1, 1, 1}},  {{1, 1, 0}, {0, 0, 1}, {1, 1, 1}},
    };
    static const unsigned boxes[2][2][3] = {{{6, 5, 4}, {15, 14, 13}}, {{3, 7, 5}, {18, 12, 9}}};
    const uint8_t col[3] = {60, 230, 140};
    tu_tally t;
    tu_tally_init(&t, "oblique views: silhouette coverage");
    coverage cov;
    coverage_init(&cov);
    for (int b = 0; b < 2; b++) {
        scene sc;
        scene_init(&sc, 24, 22, 20);
        scene_box(&sc, boxes[b][0], boxes[b][1], vsh_rgba_pack(col[0], col[1], col[2], 255));
        for (unsigned q = 0; q < sizeof views / sizeof views[0]; q++) {
            shot s;
            char name[80];
            snprintf(name, sizeof name, "box %d dir (%d, %d, %d) spacing %u:%u:%u", b, views[q].dir[0],
                     views[q].dir[1], views[q].dir[2], views[q].sp[0], views[q].sp[1], views[q].sp[2]);
            shoot(&s, &sc, views[q].sp, views[q].dir, views[q].up, 61, 53, VSH_RENDER_ERT_MAX);
            check_coverage(&s, boxes[b][0], boxes[b][1], col, -1.0, 2.0, name, &cov, &t);
            free(s.img);
        }
        free(sc.rgba);
    }
    print_bound(&cov.full, bound_n(24), "levels");
    print_bound(&cov.black, 0.0, "levels");
    printf("  pixels: %u inside, %u outside, %u in the edge band; observed band g in [%.3f, %.3f] voxels (bound "
           "[-1, 2])\n",
           cov.n_full, cov.n_black, cov.n_edge, cov.band_lo, cov.band_hi);
    print_bound(&cov.half, 1.5, "voxels");
    tu_worst_print(&cov.half_px, "px");
    print_bound(&cov.half_px_ratio, 1.0, "");
    TU_CHECK(&t, cov.half.worst <= 1.5 + EPS_POS, "half-level edge %.4f voxels from the cell box", cov.half.worst);
    TU_CHECK(&t, cov.half_px_ratio.worst <= 1.0, "half-level edge beyond its pixel bound");
    tu_tally_done(&t);
}

/* Random views of random boxes: dimensions from 1, spacing up to 16,
 * direction and up components up to 2^14, images from 1 x 1: the coverage
 * rules hold for every one (and AddressSanitizer watches the workspace). */
static void test_random_views(void **state)
{
    (void)state;
    tu_rng r;
    tu_seed(&r, 0xAB5u);
    tu_tally t;
    tu_tally_init(&t, "random views of random boxes: coverage");
    coverage cov;
    coverage_init(&cov);
    for (unsigned c = 0; c < 300; c++) {
        unsigned n[3], sp[3], lo[3], hi[3];
        int dir[3], up[3];
        long long cr[3];
        for (int a = 0; a < 3; a++) {
            n[a] = 1u + tu_below(&r, 24);
            sp[a] = c % 2 ? 1u + tu_below(&r, 16) : 1u;
            lo[a] = tu_below(&r, (n[a] + 2u) / 3u); /* mostly large boxes, some of one voxel */
            hi[a] = n[a] - 1u - tu_below(&r, (n[a] + 2u) / 3u);
            if (hi[a] < lo[a]) hi[a] = lo[a];
        }
        do {
            int big = c % 3 == 0 ? 16384 : c % 3 == 1 ? 2 : 50;
            for (int a = 0; a < 3; a++) {
                dir[a] = tu_range(&r, -big, big);
                up[a] = tu_range(&r, -big, big);
            }
            cr[0] = (long long)dir[1] * up[2] - (long long)dir[2] * up[1];
            cr[1] = (long long)dir[2] * up[0] - (long long)dir[0] * up[2];
            cr[2] = (long long)dir[0] * up[1] - (long long)dir[1] * up[0];
        } while (cr[0] == 0 && cr[1] == 0 && cr[2] == 0);
        unsigned w = 1u + tu_below(&r, 72), h = 1u + tu_below(&r, 72);
        uint8_t col[3] = {(uint8_t)tu_below(&r, 256), (uint8_t)tu_below(&r, 256), (uint8_t)(64u + tu_below(&r, 192))};
        scene sc;
        scene_init(&sc, n[0], n[1], n[2]);
        scene_box(&sc, lo, hi, vsh_rgba_pack(col[0], col[1], col[2], 255));
        shot s;
        char name[96];
        snprintf(name, sizeof name, "case %u dir (%d, %d, %d) up (%d, %d, %d)", c, dir[0], dir[1], dir[2], up[0],
                 up[1], up[2]);
        shoot(&s, &sc, sp, dir, up, w, h, VSH_RENDER_ERT_MAX);
        int aligned = s.view.shear_i == 0 && s.view.shear_j == 0;
        check_coverage(&s, lo, hi, col, aligned ? 0.0 : -1.0, aligned ? 1.0 : 2.0, name, &cov, &t);
        free(s.img);
        free(sc.rgba);
    }
    print_bound(&cov.full, bound_n(24), "levels");
    print_bound(&cov.black, 0.0, "levels");
    printf("  pixels: %u inside, %u outside, %u in the edge band\n", cov.n_full, cov.n_black, cov.n_edge);
    print_bound(&cov.half_px_ratio, 1.0, "");
    TU_CHECK(&t, cov.half_px_ratio.worst <= 1.0, "half-level edge beyond its pixel bound");
    tu_tally_done(&t);
}

/* Early ray termination: what it skips changes a channel by at most
 * 255 (65536 - threshold) / 65536 + B(n) + 1/2 (both renders round). */
static void test_early_termination(void **state)
{
    (void)state;
    static const uint32_t thresholds[] = {62259, 49152, 32768, 1};
    static const int dirs[3][3] = {{0, 0, 1}, {1, -2, 3}, {-1, -1, -1}};
    static const int ups[3][3] = {{0, 1, 0}, {0, 1, 0}, {0, 0, 1}};
    const unsigned sp[3] = {1, 1, 1};
    tu_rng r;
    tu_seed(&r, 0xE27u);
    scene sc;
    scene_init(&sc, 16, 14, 24);
    for (size_t v = 0; v < (size_t)16 * 14 * 24; v++)
        sc.rgba[v] = vsh_rgba_pack(tu_below(&r, 256), tu_below(&r, 256), tu_below(&r, 256), 40u + tu_below(&r, 60));
    tu_tally t;
    tu_tally_init(&t, "early ray termination");
    for (unsigned q = 0; q < 3; q++) {
        shot full;
        shoot(&full, &sc, sp, dirs[q], ups[q], 48, 48, VSH_RENDER_ERT_MAX);
        for (unsigned th = 0; th < sizeof thresholds / sizeof thresholds[0]; th++) {
            shot s;
            shoot(&s, &sc, sp, dirs[q], ups[q], 48, 48, thresholds[th]);
            double bound = 255.0 * (65536.0 - thresholds[th]) / 65536.0 + bound_n(s.view.nk) + 0.5, worst = 0;
            for (size_t i = 0; i < (size_t)48 * 48 * 3; i++) worst = fmax(worst, fabs((double)s.img[i] - full.img[i]));
            printf("  dir (%d, %d, %d) threshold %5u: worst change %.0f levels (bound %.3f), %llu samples skipped, "
                   "%llu composited (%llu without)\n",
                   dirs[q][0], dirs[q][1], dirs[q][2], thresholds[th], worst, bound,
                   (unsigned long long)s.st.terminated, (unsigned long long)s.st.samples,
                   (unsigned long long)full.st.samples);
            TU_CHECK(&t, worst <= bound, "threshold %u: change %.0f > %.3f", thresholds[th], worst, bound);
            TU_CHECK(&t, s.st.terminated > 0 && s.st.samples < full.st.samples, "threshold %u: nothing skipped",
                     thresholds[th]);
            free(s.img);
        }
        free(full.img);
    }
    free(sc.rgba);
    /* An opaque slab ends every ray at its face whatever the threshold. */
    scene_init(&sc, 16, 14, 12);
    const unsigned lo[3] = {3, 3, 3}, hi[3] = {12, 10, 8};
    scene_box(&sc, lo, hi, vsh_rgba_pack(10, 20, 30, 255));
    for (unsigned q = 0; q < 3; q++) {
        shot a, b;
        shoot(&a, &sc, sp, dirs[q], ups[q], 40, 40, VSH_RENDER_ERT_MAX);
        shoot(&b, &sc, sp, dirs[q], ups[q], 40, 40, VSH_RENDER_ERT_DEFAULT);
        TU_CHECK(&t, memcmp(a.img, b.img, (size_t)40 * 40 * 3) == 0, "opaque slab dir %u: images differ", q);
        free(a.img);
        free(b.img);
    }
    free(sc.rgba);
    tu_tally_done(&t);
}

/* ---- the default callback: packed voxels and a shader ---------------------------- */

typedef struct counting_span {
    const vsh_shader *shader;
    unsigned long calls, words;
} counting_span;

static vsh_status span_shade(const void *ctx, const uint32_t *voxels, uint32_t *rgba, size_t n)
{
    counting_span *c = (counting_span *)(uintptr_t)ctx;
    c->calls++;
    c->words += n;
    return vsh_shade(c->shader, voxels, rgba, n);
}

static void test_shade_voxels_callback(void **state)
{
    (void)state;
    enum { NX = 13, NY = 70, NZ = 9, NM = 16 }; /* ny > 64: an x slice gathers more than one chunk per row */
    tu_rng r;
    tu_seed(&r, 0xB0A7u);
    vsh_material mats[NM];
    for (unsigned m = 0; m < NM; m++) {
        mats[m].ka = VSH_UQ15_ONE; /* ambient 1, diffuse 0: the colour itself, whatever the normal */
        mats[m].kd = 0;
        mats[m].r = (uint8_t)tu_below(&r, 256);
        mats[m].g = (uint8_t)tu_below(&r, 256);
        mats[m].b = (uint8_t)tu_below(&r, 256);
        mats[m].a = (uint8_t)(m == 0 ? 0 : m < 4 ? 255 : tu_below(&r, 90));
    }
    size_t tb = fx_tables_size(VSH_LAYOUT_QUARTER), mb = fx_material_table_size(NM);
    vsh_q14 *tables = tu_alloc(tb);
    uint32_t *mt = tu_alloc(mb);
    assert_int_equal(vsh_tables_build(VSH_LAYOUT_QUARTER, tables, tb), VSH_OK);
    assert_int_equal(vsh_material_table_build(mats, NM, mt, mb), VSH_OK);
    vsh_shader_config cfg;
    memset(&cfg, 0, sizeof cfg);
    cfg.kernel = VSH_KERNEL_QUARTER;
    cfg.layout = VSH_LAYOUT_QUARTER;
    cfg.tables = tables;
    cfg.table_bytes = tb;
    cfg.materials = mt;
    cfg.material_bytes = mb;
    cfg.n_materials = NM;
    cfg.sides = VSH_ONE_SIDED;
    vsh_shader sh;
    vsh_light light;
    assert_int_equal(vsh_shader_init(&sh, &cfg), VSH_OK);
    assert_int_equal(vsh_light_from_codes(40, 200, &light), VSH_OK);
    assert_int_equal(vsh_shader_set_light(&sh, light), VSH_OK);

    scene sc;
    scene_init(&sc, NX, NY, NZ);
    uint32_t *vox = tu_alloc((size_t)NX * NY * NZ * 4u);
    for (size_t v = 0; v < (size_t)NX * NY * NZ; v++) {
        uint32_t m = tu_below(&r, 3) ? 0u : 1u + tu_below(&r, NM - 1);
        vox[v] = vsh_voxel_pack(m, tu_below(&r, 256), tu_below(&r, 256), tu_below(&r, 256));
        sc.rgba[v] = vsh_rgba_pack(mats[m].r, mats[m].g, mats[m].b, mats[m].a);
    }
    vsh_render_source src = {vox, NX, NY, NZ, &sh, NULL, NULL};
    counting_span cs = {&sh, 0, 0};
    vsh_render_source src_span = {vox, NX, NY, NZ, NULL, span_shade, &cs};
    tu_tally t;
    tu_tally_init(&t, "vsh_render_shade_voxels: slices and renders");
    /* every slice of every axis, word for word */
    uint32_t *a = tu_alloc((size_t)NY * NZ * 4u * 8u), *b = tu_alloc((size_t)NY * NZ * 4u * 8u);
    for (int ax = 0; ax < 3; ax++) {
        unsigned nk = sc.n[ax], i, j;
        int ii, jj;
        slice_axes(ax, &ii, &jj);
        i = sc.n[ii];
        j = sc.n[jj];
        for (unsigned k = 0; k < nk; k++) {
            assert_int_equal(scene_slice(&sc, (vsh_axis)ax, k, a), VSH_OK);
            assert_int_equal(vsh_render_shade_voxels(&src, (vsh_axis)ax, k, b), VSH_OK);
            TU_CHECK(&t, memcmp(a, b, (size_t)i * j * 4u) == 0, "axis %d slice %u differs", ax, k);
            assert_int_equal(vsh_render_shade_voxels(&src_span, (vsh_axis)ax, k, b), VSH_OK);
            TU_CHECK(&t, memcmp(a, b, (size_t)i * j * 4u) == 0, "axis %d slice %u differs (span)", ax, k);
        }
    }
    TU_CHECK(&t, cs.words == 3ul * NX * NY * NZ, "span shaded %lu words", cs.words);
    /* whole renders: the callback's image is the scene's, bit for bit */
    static const int dirs[8][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {1, -2, 3}, {-3, -1, 1}};
    static const int ups[8][3] = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const unsigned sp[3] = {1, 1, 2};
    for (int q = 0; q < 8; q++) {
        shot x, y;
        shoot(&x, &sc, sp, dirs[q], ups[q], 50, 44, VSH_RENDER_ERT_DEFAULT);
        shoot_fn(&y, sc.n, sp, dirs[q], ups[q], 50, 44, VSH_RENDER_ERT_DEFAULT, vsh_render_shade_voxels, &src);
        TU_CHECK(&t, memcmp(x.img, y.img, (size_t)50 * 44 * 3) == 0, "dir %d: images differ", q);
        free(x.img);
        free(y.img);
    }
    /* errors */
    TU_CHECK(&t, vsh_render_shade_voxels(NULL, VSH_AXIS_Z, 0, b) == VSH_ERR_NULL, "NULL ctx");
    TU_CHECK(&t, vsh_render_shade_voxels(&src, VSH_AXIS_Z, 0, NULL) == VSH_ERR_NULL, "NULL rgba");
    TU_CHECK(&t, vsh_render_shade_voxels(&src, VSH_AXIS_Z, NZ, b) == VSH_ERR_RANGE, "k = nz");
    TU_CHECK(&t, vsh_render_shade_voxels(&src, VSH_AXIS_Y, NY, b) == VSH_ERR_RANGE, "k = ny");
    TU_CHECK(&t, vsh_render_shade_voxels(&src, VSH_AXIS_X, NX, b) == VSH_ERR_RANGE, "k = nx");
    TU_CHECK(&t, vsh_render_shade_voxels(&src, (vsh_axis)3, 0, b) == VSH_ERR_RANGE, "axis 3");
    vsh_render_source bad = src;
    bad.shader = NULL;
    TU_CHECK(&t, vsh_render_shade_voxels(&bad, VSH_AXIS_Z, 0, b) == VSH_ERR_NULL, "no shader");
    bad = src;
    bad.voxels = NULL;
    TU_CHECK(&t, vsh_render_shade_voxels(&bad, VSH_AXIS_Z, 0, b) == VSH_ERR_NULL, "no voxels");
    bad = src;
    bad.ny = 0;
    TU_CHECK(&t, vsh_render_shade_voxels(&bad, VSH_AXIS_Z, 0, b) == VSH_ERR_RANGE, "ny = 0");
    vsh_shader unlit = sh;
    unlit.light_set = 0;
    bad = src;
    bad.shader = &unlit;
    TU_CHECK(&t, vsh_render_shade_voxels(&bad, VSH_AXIS_X, 0, b) == VSH_ERR_NULL, "shader's status (no light)");
    tu_tally_done(&t);
    free(a);
    free(b);
    free(vox);
    free(sc.rgba);
    free(tables);
    free(mt);
}

static vsh_status failing_slice(void *ctx, vsh_axis axis, uint32_t k, uint32_t *rgba)
{
    unsigned *calls = ctx;
    (void)axis;
    (void)k;
    (void)rgba;
    return ++*calls == 3 ? VSH_ERR_SIZE : VSH_OK;
}

static vsh_status blank_slice(void *ctx, vsh_axis axis, uint32_t k, uint32_t *rgba)
{
    const vsh_render_view *v = ctx;
    (void)axis;
    (void)k;
    memset(rgba, 0, (size_t)v->ni * v->nj * 4u);
    return VSH_OK;
}

static void test_errors(void **state)
{
    (void)state;
    const unsigned n[3] = {8, 6, 5}, sp[3] = {1, 1, 1};
    const int dir[3] = {1, 2, 3}, up[3] = {0, 0, 1};
    vsh_render_params p = make_params(n, sp, dir, up, 32, 24, 62259), q;
    vsh_render_view v, bad;
    size_t ws_bytes, img_bytes, bytes;
    assert_int_equal(vsh_render_view_init(&v, NULL), VSH_ERR_NULL);
    assert_int_equal(vsh_render_view_init(NULL, &p), VSH_ERR_NULL);
#define BAD(field, value, status)                                    \
    do {                                                             \
        q = p;                                                       \
        q.field = value;                                             \
        assert_int_equal(vsh_render_view_init(&v, &q), status);      \
    } while (0)
    BAD(dir[0], 0, VSH_OK);
    q.dir[1] = 0;
    q.dir[2] = 0;
    assert_int_equal(vsh_render_view_init(&v, &q), VSH_ERR_ZERO);
    BAD(dir[0], VSH_RENDER_VEC_MAX + 1, VSH_ERR_RANGE);
    BAD(dir[2], -VSH_RENDER_VEC_MAX - 1, VSH_ERR_RANGE);
    BAD(up[1], VSH_RENDER_VEC_MAX + 1, VSH_ERR_RANGE);
    BAD(dir[0], -VSH_RENDER_VEC_MAX, VSH_OK);
    q = p; /* up parallel to dir, and the zero up */
    q.up[0] = -2;
    q.up[1] = -4;
    q.up[2] = -6;
    assert_int_equal(vsh_render_view_init(&v, &q), VSH_ERR_RANGE);
    q.up[0] = q.up[1] = q.up[2] = 0;
    assert_int_equal(vsh_render_view_init(&v, &q), VSH_ERR_RANGE);
    BAD(nx, 0, VSH_ERR_RANGE);
    BAD(ny, VSH_RENDER_DIM_MAX + 1, VSH_ERR_RANGE);
    BAD(nz, VSH_RENDER_DIM_MAX, VSH_OK);
    BAD(width, 0, VSH_ERR_RANGE);
    BAD(height, VSH_RENDER_DIM_MAX + 1, VSH_ERR_RANGE);
    BAD(spacing[1], 0, VSH_ERR_RANGE);
    BAD(spacing[2], VSH_RENDER_SPACING_MAX, VSH_OK);
    BAD(ert_threshold, 0, VSH_ERR_RANGE);
    BAD(ert_threshold, VSH_RENDER_ERT_MAX + 1, VSH_ERR_RANGE);
    BAD(ert_threshold, 1, VSH_OK);
#undef BAD

    assert_int_equal(vsh_render_view_init(&v, &p), VSH_OK);
    assert_int_equal(vsh_render_workspace_size(NULL, &ws_bytes), VSH_ERR_NULL);
    assert_int_equal(vsh_render_workspace_size(&v, NULL), VSH_ERR_NULL);
    assert_int_equal(vsh_render_workspace_size(&v, &ws_bytes), VSH_OK);
    assert_int_equal(ws_bytes, (size_t)v.inter_w * v.inter_h * 8u + (size_t)v.ni * (v.nj + 2u) * 4u);
    assert_int_equal(vsh_render_image_size(NULL, &img_bytes), VSH_ERR_NULL);
    assert_int_equal(vsh_render_image_size(&v, NULL), VSH_ERR_NULL);
    assert_int_equal(vsh_render_image_size(&v, &img_bytes), VSH_OK);
    assert_int_equal(vsh_render_workspace_bound(8, 6, 5, NULL), VSH_ERR_NULL);
    assert_int_equal(vsh_render_workspace_bound(0, 6, 5, &bytes), VSH_ERR_RANGE);
    assert_int_equal(vsh_render_workspace_bound(8, 6, VSH_RENDER_DIM_MAX + 1, &bytes), VSH_ERR_RANGE);
    assert_int_equal(vsh_render_workspace_bound(VSH_RENDER_DIM_MAX, VSH_RENDER_DIM_MAX, VSH_RENDER_DIM_MAX, &bytes),
                     VSH_OK);
    printf("  workspace for any view of 4096^3: %zu bytes; of 8x6x5: ", bytes);
    assert_int_equal(vsh_render_workspace_bound(8, 6, 5, &bytes), VSH_OK);
    printf("%zu (this view %zu)\n", bytes, ws_bytes);

    uint8_t *img = tu_alloc(img_bytes);
    unsigned char *ws = tu_alloc(ws_bytes + 4u);
    vsh_render_stats st;
    assert_int_equal(vsh_render(NULL, blank_slice, &v, ws, ws_bytes, img, img_bytes, &st), VSH_ERR_NULL);
    assert_int_equal(vsh_render(&v, NULL, &v, ws, ws_bytes, img, img_bytes, &st), VSH_ERR_NULL);
    assert_int_equal(vsh_render(&v, blank_slice, &v, NULL, ws_bytes, img, img_bytes, &st), VSH_ERR_NULL);
    assert_int_equal(vsh_render(&v, blank_slice, &v, ws, ws_bytes, NULL, img_bytes, &st), VSH_ERR_NULL);
    assert_int_equal(vsh_render(&v, blank_slice, &v, ws, ws_bytes - 1u, img, img_bytes, &st), VSH_ERR_SIZE);
    assert_int_equal(vsh_render(&v, blank_slice, &v, ws, ws_bytes, img, img_bytes - 1u, &st), VSH_ERR_SIZE);
    assert_int_equal(vsh_render(&v, blank_slice, &v, ws + 2, ws_bytes, img, img_bytes, &st), VSH_ERR_ALIGN);
    assert_int_equal(vsh_render_composite(&v, blank_slice, &v, ws + 1, ws_bytes, NULL), VSH_ERR_ALIGN);
    assert_int_equal(vsh_render_warp(&v, ws + 2, ws_bytes, img, img_bytes), VSH_ERR_ALIGN);
    assert_int_equal(vsh_render_warp(NULL, ws, ws_bytes, img, img_bytes), VSH_ERR_NULL);
    assert_int_equal(vsh_render_warp(&v, NULL, ws_bytes, img, img_bytes), VSH_ERR_NULL);
    assert_int_equal(vsh_render_warp(&v, ws, ws_bytes, NULL, img_bytes), VSH_ERR_NULL);
    assert_int_equal(vsh_render_warp(&v, ws, ws_bytes - 1u, img, img_bytes), VSH_ERR_SIZE);
    assert_int_equal(vsh_render_warp(&v, ws, ws_bytes, img, img_bytes - 1u), VSH_ERR_SIZE);
    /* the callback's status stops the render at once */
    unsigned calls = 0;
    assert_int_equal(vsh_render(&v, failing_slice, &calls, ws, ws_bytes, img, img_bytes, &st), VSH_ERR_SIZE);
    assert_int_equal(calls, 3);
    /* a blank volume renders black; stats may be NULL */
    memset(img, 0x5A, img_bytes);
    assert_int_equal(vsh_render(&v, blank_slice, &v, ws, ws_bytes, img, img_bytes, NULL), VSH_OK);
    for (size_t i = 0; i < img_bytes; i++) assert_int_equal(img[i], 0);
    /* views not made by vsh_render_view_init */
    bad = v;
    bad.axis = (vsh_axis)3;
    assert_int_equal(vsh_render_composite(&bad, blank_slice, &v, ws, ws_bytes, NULL), VSH_ERR_RANGE);
    bad = v;
    bad.inter_w = v.ni; /* too narrow for the slices */
    assert_int_equal(vsh_render_composite(&bad, blank_slice, &v, ws, ws_bytes, NULL), VSH_ERR_RANGE);
    bad = v;
    bad.trans_i = 65536 * (int32_t)(v.nk - 1u);
    bad.shear_i = 65536; /* offsets past the intermediate image */
    assert_int_equal(vsh_render_composite(&bad, blank_slice, &v, ws, ws_bytes, NULL), VSH_ERR_RANGE);
    bad = v;
    bad.trans_j = 0;
    bad.shear_j = -65536; /* negative offsets */
    assert_int_equal(vsh_render_composite(&bad, blank_slice, &v, ws, ws_bytes, NULL), VSH_ERR_RANGE);
    bad = v;
    bad.k_step = 2;
    assert_int_equal(vsh_render_composite(&bad, blank_slice, &v, ws, ws_bytes, NULL), VSH_ERR_RANGE);
    bad = v;
    bad.ni = v.ni + 1u;
    assert_int_equal(vsh_render_workspace_size(&bad, &bytes), VSH_ERR_RANGE);
    bad = v;
    bad.ert_threshold = 0;
    assert_int_equal(vsh_render_warp(&bad, ws, ws_bytes, img, img_bytes), VSH_ERR_RANGE);
    assert_int_equal(vsh_render_image_size(&bad, &bytes), VSH_ERR_RANGE);
    free(ws);
    free(img);
}

/* ---- anisotropic spacing: an analytic ellipsoid's outline ------------------------ */

/* Does the index-space line o + t d meet the ellipsoid of world semi-axes
 * r[a] + grow (mm) about index centre c, world = index * mm[a]? */
static int ray_meets_ellipsoid(const double o[3], const double d[3], const double c[3], const double mm[3],
                               const double r[3], double grow)
{
    double aa = 0, ab = 0, bb = 0;
    for (int a = 0; a < 3; a++) {
        double ra = r[a] + grow, p = (o[a] - c[a]) * mm[a] / ra, q = d[a] * mm[a] / ra;
        aa += p * p;
        ab += p * q;
        bb += q * q;
    }
    return aa - ab * ab / bb <= 1.0;
}

/* Pixels against the outline: lit (>= half level) wherever the ray meets the
 * ellipsoid shrunk by `margin` mm, black wherever it misses the grown one.
 * Returns the count of pixels that break either rule. */
static unsigned outline_faults(const shot *s, const double c[3], const double mm[3], const double r[3], double margin,
                               unsigned *inside, unsigned *outside)
{
    unsigned faults = 0;
    *inside = *outside = 0;
    for (unsigned py = 0; py < s->h; py++)
        for (unsigned px = 0; px < s->w; px++) {
            double o[3], d[3];
            const uint8_t *q = pixel(s, px, py);
            ro_pixel_ray(&s->ro, px, py, o, d);
            if (ray_meets_ellipsoid(o, d, c, mm, r, -margin)) {
                (*inside)++;
                faults += q[0] < 128u;
            } else if (!ray_meets_ellipsoid(o, d, c, mm, r, margin)) {
                (*outside)++;
                faults += q[0] != 0u || q[1] != 0u || q[2] != 0u;
            }
        }
    return faults;
}

/* A CT-like spacing of 0.957 x 0.957 x 1.5 mm, as the renderer's UQ8.8
 * (round(32768 s / s_max)), on an opaque ellipsoid of semi-axes 22, 17, 26
 * mm: every view's outline is the analytic one within 2 voxels of the
 * largest spacing (3 mm: the coverage supports, -1 and +2 voxels, and the
 * voxelisation's half voxel).
 * The same volume rendered as 1:1:2 - the integer ratio the renderer took
 * before - stretches z by 28 % (26 -> 33 mm) and must break the rule. */
static void test_anisotropic_ellipsoid(void **state)
{
    (void)state;
    const double mm[3] = {0.957, 0.957, 1.5}, r[3] = {22.0, 17.0, 26.0}, margin = 2.0 * 1.5;
    const unsigned sp[3] = {20906u, 20906u, 32768u}, stretched[3] = {256u, 256u, 512u};
    static const int dirs[][3] = {{1, 0, 0}, {0, -1, 0}, {0, 0, 1}, {1, -2, 3}, {-3, 1, 1}, {2, 3, -1}};
    static const int ups[][3] = {{0, 0, 1}, {0, 0, 1}, {0, 1, 0}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    scene sc;
    double c[3];
    scene_init(&sc, 56, 52, 44);
    for (int a = 0; a < 3; a++) c[a] = (sc.n[a] - 1) / 2.0;
    for (unsigned z = 0; z < sc.n[2]; z++)
        for (unsigned y = 0; y < sc.n[1]; y++)
            for (unsigned x = 0; x < sc.n[0]; x++) {
                double p[3] = {x, y, z}, q = 0;
                for (int a = 0; a < 3; a++) q += pow((p[a] - c[a]) * mm[a] / r[a], 2.0);
                if (q <= 1.0) sc.rgba[((size_t)z * sc.n[1] + y) * sc.n[0] + x] = vsh_rgba_pack(255, 255, 255, 255);
            }
    assert_int_equal(sp[0], (unsigned)lround(32768.0 * 0.957 / 1.5));
    tu_tally t;
    tu_tally_init(&t, "anisotropic spacing: ellipsoid outlines");
    unsigned detected = 0, z_in_plane = 0;
    for (unsigned q = 0; q < sizeof dirs / sizeof dirs[0]; q++) {
        shot s, wrong;
        unsigned in, out, in2, out2;
        shoot(&s, &sc, sp, dirs[q], ups[q], 90, 90, VSH_RENDER_ERT_MAX);
        unsigned f = outline_faults(&s, c, mm, r, margin, &in, &out);
        printf("  dir (%d, %d, %d): %u pixels inside, %u outside the margin band, %u break the outline\n", dirs[q][0],
               dirs[q][1], dirs[q][2], in, out, f);
        TU_CHECK(&t, f == 0 && in > 500u && out > 500u, "dir (%d, %d, %d): %u faults (%u in, %u out)", dirs[q][0],
                 dirs[q][1], dirs[q][2], f, in, out);
        /* the negative control: the true outline's rule on the stretched render */
        shoot(&wrong, &sc, stretched, dirs[q], ups[q], 90, 90, VSH_RENDER_ERT_MAX);
        ro_view_init(&wrong.ro, sc.n, sp, dirs[q], ups[q], 90, 90); /* the true camera and fit */
        unsigned f2 = outline_faults(&wrong, c, mm, r, margin, &in2, &out2);
        if (dirs[q][2] == 0 || abs(dirs[q][2]) < abs(dirs[q][0]) + abs(dirs[q][1])) {
            z_in_plane++;
            detected += f2 > 0u;
        }
        printf("     as 1:1:2: %u pixels break it\n", f2);
        free(s.img);
        free(wrong.img);
    }
    TU_CHECK(&t, detected == z_in_plane, "the 1:1:2 stretch went unseen in %u of %u views with z across the image",
             z_in_plane - detected, z_in_plane);
    free(sc.rgba);
    tu_tally_done(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_view_setup),
        cmocka_unit_test(test_opaque_slab_axis_views),
        cmocka_unit_test(test_semitransparent_stack),
        cmocka_unit_test(test_model_random),
        cmocka_unit_test(test_oblique_silhouette),
        cmocka_unit_test(test_anisotropic_ellipsoid),
        cmocka_unit_test(test_random_views),
        cmocka_unit_test(test_early_termination),
        cmocka_unit_test(test_shade_voxels_callback),
        cmocka_unit_test(test_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
