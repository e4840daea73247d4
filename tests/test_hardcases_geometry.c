/* test_hardcases_geometry.c - hard cases: the poles, the theta seam, table index extremes, grazing light.
 *
 * Every bound is derived in the comment above its test, not tuned; each test
 * prints its worst measured value beside that bound on a "bound" line.  The
 * hard cases are spread over three files: test_hardcases.c (zero and tiny
 * gradients, shapes), test_hardcases_geometry.c (poles, the theta seam,
 * index extremes, grazing light) and test_hardcases_limits.c (saturation
 * and overflow, extreme materials, random pairs); tests/target/gen_golden.c
 * carries the same cases to the MIPS self-test, which re-checks them bit for
 * bit on both byte orders.
 *
 * B is the table bound derived in fixture.c (fx_table_nl_bound): every entry
 * within 1/2 LSB + (3E + 1) 2^-16 of exact, E the integer cosine's worst
 * error in Q30 LSB, so |N.L - 2^14 N.L(code directions)| <= 1 + 2 (3E + 1)
 * 2^-16 = 1.000137 LSB Q1.14 for every layout and LUT.
 *
 * The integer-only paths are also built with the equivalent of -ftrapv:
 * `make SAN=1 test` compiles the library and these tests with
 * -fsanitize=address,undefined -fno-sanitize-recover=all, so a signed
 * overflow, an out-of-range shift or a read outside a buffer aborts the test
 * instead of passing silently.  Every table, LUT, material table, volume and
 * output here is its own exactly-sized malloc'd block, so AddressSanitizer
 * sees a read even one element past it.
 */
#include "support/testutil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "support/fixture.h"
#include "support/oracle.h"
#include "volshade.h"
#include "volshade/host.h"

#define NV 65536u
/* An integer encoder's precision at a code boundary, in code steps (8 guard
 * bits below the 8-bit code; test_light.c), and the double encoder's (a few
 * ulp of pi; test_normalize.c). */
#define TAU (1.0 / 256.0)
#define FLOAT_TAU 1e-9

static const double *dir(uint32_t code)
{
    return &or_dir_table()[(code & 0xFFFFu) * 3u];
}

static double exact_nl(uint32_t ncode, vsh_light l)
{
    return 16384.0 * or_dot3(dir(ncode), dir((uint32_t)l.phi << 8 | l.theta));
}

static double phi_centre(uint32_t p)
{
    return ((double)p + 0.5) * OR_U;
}

static void code_nl_all(const vsh_shader *sh, vsh_q14 *out)
{
    for (uint32_t c = 0; c < NV; c++) out[c] = vsh_shader_code_nl(sh, c);
}

/* voxel.h's codes are symmetric: -N of (p, t) is exactly (255 - p, t + 128). */
static uint32_t antipode(uint32_t c)
{
    return (255u - (c >> 8)) << 8 | (((c & 0xFFu) + 128u) & 0xFFu);
}

/* ---- 3. poles ------------------------------------------------------------ */

/* Normals at and next to the poles (phi codes 0, 1, 254, 255), every theta.
 * Exact: N.L(t) = sin phiN sin phiL cos(dtheta) + cos phiN cos phiL, and the
 * 256 codes t reach dtheta = 0 and pi, so over t it spans exactly
 * S = 2^15 sin phiN sin phiL LSB (phiN the bin centre (p + 1/2) pi/256: 1.23
 * LSB for a normal and a light both at a pole, 201 LSB for a light on the
 * equator).  Each table value is within B of exact, so the table's spread
 * over theta is within 2B of S - that is "independent of theta" for a code
 * that stands half a bin off the pole.  Every table shader, every light phi
 * (LUTs: 24 lights).  A gradient exactly along z is coded (0, 0) or (255, 0)
 * by both encoders; its table N.L is then within 2^14 2 sin(u/4) + B of the
 * true pole's N.L (the code centre is u/2 from the pole: |C.L - P.L| <=
 * |C - P|).  trad_fixed and trad_float with the true pole normal depend on
 * theta_L not at all: bit for bit the same N.L for all 256 light thetas. */
static void hard_poles_nl_is_independent_of_theta_within_derived_bound(void **state)
{
    (void)state;
    const double B = fx_table_nl_bound();
    size_t mb;
    uint32_t *mt = fx_material_table(fx_hard_materials, FX_NHM, &mb);
    fx_shaders s;
    fx_shaders_init(&s, NULL, mt, mb, FX_NHM, VSH_ONE_SIDED);
    tu_tally t;
    tu_tally_init(&t, "poles: N.L over theta spans 2^15 sin phiN sin phiL within 2B");
    tu_worst ws, wp, we, wq;
    tu_worst_init(&ws, "|spread over theta - 2^15 sinphiN sinphiL|");
    tu_worst_init(&wp, "spread over theta, normal and light at poles");
    tu_worst_init(&we, "|N.L - exact|, pole normal codes");
    tu_worst_init(&wq, "|N.L(pole code) - N.L(true pole)|");
    static const uint32_t poles[4] = {0, 1, 254, 255};
    static const uint8_t lut_phis[12] = {0, 1, 2, 64, 127, 128, 191, 192, 253, 254, 255, 100};
    static const uint8_t thetas[4] = {0, 1, 128, 255};
    for (unsigned k = 0; k < FX_NSH; k++) {
        unsigned nphi = k < 3 ? 256u : 12u, ntheta = k < 3 ? 4u : 2u;
        for (unsigned pi = 0; pi < nphi; pi++) {
            for (unsigned ti = 0; ti < ntheta; ti++) {
                uint32_t pl = k < 3 ? pi : lut_phis[pi];
                vsh_light L = fx_light(pl, ti == 1 && k >= 3 ? 255u : thetas[ti]);
                assert_int_equal(vsh_shader_set_light(&s.sh[k], L), VSH_OK);
                for (unsigned q = 0; q < 4; q++) {
                    int32_t lo = 1 << 20, hi = -(1 << 20);
                    for (uint32_t th = 0; th < 256u; th++) {
                        uint32_t c = poles[q] << 8 | th;
                        int32_t v = vsh_shader_code_nl(&s.sh[k], c);
                        double e = fabs((double)v - exact_nl(c, L));
                        tu_worst_add(&we, e, "%s light(%u,%u) code(%u,%u)", fx_shader_names[k], L.phi, L.theta, poles[q], th);
                        TU_CHECK(&t, e <= B, "%s light(%u,%u) code(%u,%u): %d, exact %.4f", fx_shader_names[k], L.phi,
                                 L.theta, poles[q], th, v, exact_nl(c, L));
                        if (v < lo) lo = v;
                        if (v > hi) hi = v;
                    }
                    double S = 32768.0 * sin(phi_centre(poles[q])) * sin(phi_centre(pl));
                    double d = fabs((double)(hi - lo) - S);
                    tu_worst_add(&ws, d, "%s light(%u,%u) phi code %u: spread %d, S %.4f", fx_shader_names[k], L.phi,
                                 L.theta, poles[q], hi - lo, S);
                    TU_CHECK(&t, d <= 2.0 * B, "%s light(%u,%u) phi code %u: spread %d, exact %.4f", fx_shader_names[k],
                             L.phi, L.theta, poles[q], hi - lo, S);
                    if ((poles[q] == 0 || poles[q] == 255) && (pl == 0 || pl == 255))
                        tu_worst_add(&wp, (double)(hi - lo), "%s light(%u,%u) phi code %u", fx_shader_names[k], L.phi,
                                     L.theta, poles[q]);
                }
            }
        }
    }
    const double pole_bound = 32768.0 * sin(OR_U / 2.0) * sin(OR_U / 2.0) + 2.0 * B;
    TU_CHECK(&t, wp.worst <= pole_bound, "pole-to-pole spread %g above %g", wp.worst, pole_bound);

    /* true pole gradients through both encoders, then the table kernels */
    static const int32_t mags[4] = {1, 3, 1 << 10, 1 << 25};
    for (unsigned mi = 0; mi < 4; mi++)
        for (int sg = -1; sg <= 1; sg += 2) {
            int32_t g[3] = {0, 0, sg * mags[mi]};
            uint32_t m, ph, th, mf, pf, tf;
            assert_int_equal(vsh_encode_gradient(g, 0, &m, &ph, &th), VSH_OK);
            assert_int_equal(vsh_encode_gradient_float(g, 0, &mf, &pf, &tf), VSH_OK);
            uint32_t want = sg > 0 ? 0u : 255u;
            uint32_t want_t = VSH_OPT_ZERO_CODE && sg > 0 ? 1u : 0u; /* code 0 reserved for the zero gradient */
            TU_CHECK(&t, ph == want && th == want_t && pf == want && tf == want_t, "g=(0,0,%d): int (%u,%u) float (%u,%u)",
                     g[2], ph, th, pf, tf);
        }
    const double qbound = 16384.0 * 2.0 * sin(OR_U / 4.0) + B;
    for (uint32_t pl = 0; pl < 256u; pl++)
        for (unsigned ti = 0; ti < 4; ti++) {
            vsh_light L = fx_light(pl, thetas[ti]);
            assert_int_equal(vsh_shader_set_light(&s.sh[0], L), VSH_OK);
            for (int sg = -1; sg <= 1; sg += 2) {
                uint32_t c = sg > 0 ? (VSH_OPT_ZERO_CODE ? 1u : 0u) : 255u << 8; /* the true pole's code */
                double truth = 16384.0 * sg * dir((uint32_t)pl << 8 | thetas[ti])[2];
                double e = fabs((double)vsh_shader_code_nl(&s.sh[0], c) - truth);
                tu_worst_add(&wq, e, "light(%u,%u) pole %+d", pl, thetas[ti], sg);
                TU_CHECK(&t, e <= qbound, "light(%u,%u) pole %+d: %d, true pole %.4f", pl, thetas[ti], sg,
                         vsh_shader_code_nl(&s.sh[0], c), truth);
            }
        }

    /* trad kernels, true pole normal: bit for bit independent of theta_L */
    size_t tb = fx_trad_materials_size(1), fb = fx_trad_float_materials_size(1);
    vsh_trad_material *tm = tu_alloc(tb);
    vsh_trad_float_material *fm = tu_alloc(fb);
    assert_int_equal(vsh_trad_materials_build(&fx_hard_materials[7], 1, tm, tb), VSH_OK);
    assert_int_equal(vsh_trad_float_materials_build(&fx_hard_materials[7], 1, fm, fb), VSH_OK);
    vsh_trad_voxel qv[2] = {{{0, 0, 32767}, 0, 1}, {{0, 0, -32767}, 0, 1}};
    vsh_float_voxel fv[2] = {{{0.0f, 0.0f, 1.0f}, 0, 1}, {{0.0f, 0.0f, -1.0f}, 0, 1}};
    for (int sides = 0; sides < 2; sides++)
        for (uint32_t pl = 0; pl < 256u; pl++) {
            vsh_q14 nq0[2], nq[2];
            float nf0[2], nf[2];
            uint32_t rq0[2], rq[2], rf0[2], rf[2];
            for (uint32_t tl = 0; tl < 256u; tl++) {
                vsh_light L = fx_light(pl, tl);
                vsh_trad_shader ts;
                vsh_trad_float_shader fs;
                assert_int_equal(vsh_trad_shader_init(&ts, &L, (vsh_sides)sides, tm, tb, 1), VSH_OK);
                assert_int_equal(vsh_trad_float_shader_init(&fs, &L, (vsh_sides)sides, fm, fb, 1), VSH_OK);
                assert_int_equal(vsh_shade_nl_trad_fixed(&ts, qv, tl ? nq : nq0, 2), VSH_OK);
                assert_int_equal(vsh_shade_trad_fixed(&ts, qv, tl ? rq : rq0, 2), VSH_OK);
                assert_int_equal(vsh_shade_nl_trad_float(&fs, fv, tl ? nf : nf0, 2), VSH_OK);
                assert_int_equal(vsh_shade_trad_float(&fs, fv, tl ? rf : rf0, 2), VSH_OK);
                if (tl == 0) continue;
                for (int i = 0; i < 2; i++)
                    TU_CHECK(&t, nq[i] == nq0[i] && rq[i] == rq0[i] && nf[i] == nf0[i] && rf[i] == rf0[i],
                             "trad, true pole %d, light(%u,%u) vs (%u,0): fixed %d/%d float %.9g/%.9g", i, pl, tl, pl,
                             nq[i], nq0[i], (double)nf[i], (double)nf0[i]);
            }
        }
    tu_worst_bound_print(&ws, 2.0 * B, "LSB Q1.14");
    tu_worst_bound_print(&wp, pole_bound, "LSB Q1.14");
    tu_worst_bound_print(&we, B, "LSB Q1.14");
    tu_worst_bound_print(&wq, qbound, "LSB Q1.14");
    tu_tally_done(&t);
    fx_shaders_free(&s);
    free(mt);
    free(tm);
    free(fm);
}

/* A light at either pole (phi code 0 or 255), every theta_L: every normal code
 * within B of exact, from the LUT built from each layout (the three LUTs bit
 * for bit the same, and the same as the table kernels for six theta_L).  And
 * the same spread argument seen from the light: over the 256 theta_L, the
 * exact N.L of a fixed normal spans 2^15 sin phiN sin(pi/512) LSB (at most
 * 1.23), the table's within 2B of it.  vsh_light_from_vector puts +z and -z
 * on the pole codes (0, 0) and (255, 0). */
static void hard_pole_lights_shade_every_normal_code_within_bound(void **state)
{
    (void)state;
    const double B = fx_table_nl_bound();
    size_t mb;
    uint32_t *mt = fx_material_table(fx_hard_materials, FX_NHM, &mb);
    fx_shaders s;
    fx_shaders_init(&s, NULL, mt, mb, FX_NHM, VSH_TWO_SIDED);
    tu_tally t;
    tu_tally_init(&t, "pole lights: every code within B, spread over theta_L");
    tu_worst we, ws;
    tu_worst_init(&we, "|N.L - exact|, lights at the poles");
    tu_worst_init(&ws, "|spread over theta_L - 2^15 sinphiN sin(u/2)|");
    vsh_q14 *lo = tu_alloc(NV * 2u), *hi = tu_alloc(NV * 2u), *tab = tu_alloc(NV * 2u);
    for (uint32_t pole = 0; pole < 2; pole++) {
        uint32_t pl = pole ? 255u : 0u;
        for (uint32_t c = 0; c < NV; c++) {
            lo[c] = 32767;
            hi[c] = -32768;
        }
        for (uint32_t tl = 0; tl < 256u; tl++) {
            vsh_light L = fx_light(pl, tl);
            for (unsigned k = 3; k < FX_NSH; k++) assert_int_equal(vsh_shader_set_light(&s.sh[k], L), VSH_OK);
            TU_CHECK(&t, memcmp(s.lut[0], s.lut[1], VSH_LUT_BYTES) == 0 && memcmp(s.lut[0], s.lut[2], VSH_LUT_BYTES) == 0,
                     "light(%u,%u): LUTs of the three layouts differ", pl, tl);
            const vsh_q14 *lut = s.lut[2];
            if (tl == 0 || tl == 1 || tl == 127 || tl == 128 || tl == 254 || tl == 255)
                for (unsigned k = 0; k < 3; k++) {
                    assert_int_equal(vsh_shader_set_light(&s.sh[k], L), VSH_OK);
                    code_nl_all(&s.sh[k], tab);
                    TU_CHECK(&t, memcmp(tab, lut, NV * 2u) == 0, "light(%u,%u): %s differs from the LUT", pl, tl,
                             fx_shader_names[k]);
                }
            const double *ld = dir((uint32_t)pl << 8 | tl);
            for (uint32_t c = 0; c < NV; c++) {
                double e = fabs((double)lut[c] - 16384.0 * or_dot3(dir(c), ld));
                tu_worst_add(&we, e, "light(%u,%u) code(%u,%u) %d", pl, tl, c >> 8, c & 0xFFu, lut[c]);
                TU_CHECK(&t, e <= B, "light(%u,%u) code(%u,%u): %d exact %.4f", pl, tl, c >> 8, c & 0xFFu, lut[c],
                         16384.0 * or_dot3(dir(c), ld));
                if (lut[c] < lo[c]) lo[c] = lut[c];
                if (lut[c] > hi[c]) hi[c] = lut[c];
            }
        }
        for (uint32_t c = 0; c < NV; c++) {
            double S = 32768.0 * sin(phi_centre(c >> 8)) * sin(OR_U / 2.0);
            double d = fabs((double)(hi[c] - lo[c]) - S);
            tu_worst_add(&ws, d, "pole %u code(%u,%u) spread %d S %.4f", pl, c >> 8, c & 0xFFu, hi[c] - lo[c], S);
            TU_CHECK(&t, d <= 2.0 * B, "light at pole %u, code(%u,%u): spread over theta_L %d, exact %.4f", pl, c >> 8,
                     c & 0xFFu, hi[c] - lo[c], S);
        }
    }
    static const int32_t zs[3] = {1, 1000, 1 << 24};
    for (unsigned i = 0; i < 3; i++) {
        vsh_light l;
        assert_int_equal(vsh_light_from_vector(0, 0, zs[i], &l), VSH_OK);
        TU_CHECK(&t, l.phi == 0 && l.theta == 0, "light (0,0,%d): (%u,%u)", zs[i], l.phi, l.theta);
        assert_int_equal(vsh_light_from_vector(0, 0, -zs[i], &l), VSH_OK);
        TU_CHECK(&t, l.phi == 255 && l.theta == 0, "light (0,0,-%d): (%u,%u)", zs[i], l.phi, l.theta);
    }
    tu_worst_bound_print(&we, B, "LSB Q1.14");
    tu_worst_bound_print(&ws, 2.0 * B, "LSB Q1.14");
    tu_tally_done(&t);
    fx_shaders_free(&s);
    free(mt);
    free(lo);
    free(hi);
    free(tab);
}

/* ---- 4. the theta seam ---------------------------------------------------- */

/* Theta codes 255 and 0 are neighbours.  (a) Exact wrap: a kernel sees only
 * dtheta = (tL - t) mod 256, so turning light and normal together by s codes
 * - across the seam for any s - gives the same N.L bits, and so does the
 * mirror t = tL - d for t = tL + d (cos even).  (b) Continuity: N.L(p, 255)
 * and N.L(p, 0) differ exactly by sin phiN sin phiL |cos a - cos(a + 2u)| <=
 * 2^15 sin(u) sin phiN sin phiL LSB (u = pi/256), the same as any two
 * neighbouring theta codes; with each value within B, the table step is
 * within 2B of the exact step, and at most 2^15 sin u sinphiN sinphiL + 2B
 * (402 + 2 LSB at most).  (c) The encoders at the seam: directions within
 * 1.5 theta steps of +x (codes 255, 0, 1) and of -x (127, 128, 129) coded as
 * the exact nearest code (integer within TAU of a bin edge, float within
 * FLOAT_TAU), the axes themselves exactly 0 and 128. */
static void hard_theta_seam_wraps_exactly_and_nl_is_continuous_across_it(void **state)
{
    (void)state;
    const double B = fx_table_nl_bound();
    size_t mb;
    uint32_t *mt = fx_material_table(fx_hard_materials, FX_NHM, &mb);
    fx_shaders s;
    fx_shaders_init(&s, NULL, mt, mb, FX_NHM, VSH_ONE_SIDED);
    tu_tally t;
    tu_tally_init(&t, "theta seam: exact wrap, continuity, encoders");
    vsh_q14 *a = tu_alloc(NV * 2u), *b = tu_alloc(NV * 2u);
    static const uint8_t phis[8] = {0, 1, 64, 127, 128, 200, 254, 255};
    static const uint8_t thetas[4] = {0, 255, 1, 128};
    static const uint32_t shifts[3] = {1, 128, 255};
    unsigned long long wraps = 0;
    for (unsigned k = 0; k < FX_NSH; k++) {
        if (k == 3 || k == 4) continue; /* the LUTs are bit for bit alike (test_tables.c); lut/quarter stands for them */
        for (unsigned pi = 0; pi < 8; pi++)
            for (unsigned ti = 0; ti < 4; ti++) {
                vsh_light L = fx_light(phis[pi], thetas[ti]);
                assert_int_equal(vsh_shader_set_light(&s.sh[k], L), VSH_OK);
                code_nl_all(&s.sh[k], a);
                for (uint32_t c = 0; c < NV; c++) {
                    uint32_t d = ((c & 0xFFu) - L.theta) & 0xFFu;
                    uint32_t mirror = (c & 0xFF00u) | ((L.theta - d) & 0xFFu);
                    TU_CHECK(&t, a[c] == a[mirror], "%s light(%u,%u): code(%u,%u) %d, mirror (%u,%u) %d", fx_shader_names[k],
                             L.phi, L.theta, c >> 8, c & 0xFFu, a[c], mirror >> 8, mirror & 0xFFu, a[mirror]);
                }
                for (unsigned si = 0; si < 3; si++) {
                    vsh_light M = fx_light(L.phi, (L.theta + shifts[si]) & 0xFFu);
                    assert_int_equal(vsh_shader_set_light(&s.sh[k], M), VSH_OK);
                    code_nl_all(&s.sh[k], b);
                    for (uint32_t c = 0; c < NV; c++) {
                        uint32_t cs = (c & 0xFF00u) | (((c & 0xFFu) + shifts[si]) & 0xFFu);
                        TU_CHECK(&t, a[c] == b[cs], "%s light(%u,%u) code(%u,%u) %d; both turned by %u: %d",
                                 fx_shader_names[k], L.phi, L.theta, c >> 8, c & 0xFFu, a[c], shifts[si], b[cs]);
                    }
                    wraps += NV;
                }
            }
    }

    /* (b) continuity */
    tu_worst wstep, wdiff;
    tu_worst_init(&wstep, "|N.L(p,0) - N.L(p,255)| / its bound");
    tu_worst_init(&wdiff, "|table step - exact step| across the seam");
    double worst_seam = 0.0;
    static const uint8_t few[12] = {0, 1, 2, 63, 64, 127, 128, 191, 192, 253, 254, 255};
    static const uint8_t seam_side[4] = {0, 255, 64, 192}; /* 64, 192: dtheta ~ pi/2 at the seam, the steepest */
    for (unsigned k = 0; k < FX_NSH; k++) {
        unsigned nl = k == 1 ? 256u : 12u;
        for (unsigned li = 0; li < nl * 4u; li++) {
            uint32_t pl = k == 1 ? li / 4u : few[li / 4u];
            vsh_light L = fx_light(pl, seam_side[li & 3u]);
            assert_int_equal(vsh_shader_set_light(&s.sh[k], L), VSH_OK);
            code_nl_all(&s.sh[k], a);
            for (uint32_t p = 0; p < 256u; p++) {
                double bound = 32768.0 * sin(OR_U) * sin(phi_centre(p)) * sin(phi_centre(pl)) + 2.0 * B;
                for (uint32_t th = 0; th < 256u; th++) {
                    uint32_t c0 = p << 8 | th, c1 = p << 8 | ((th + 1u) & 0xFFu);
                    double step = fabs((double)a[c1] - (double)a[c0]);
                    TU_CHECK(&t, step <= bound, "%s light(%u,%u) p %u: theta %u -> %u step %.0f > %.4f",
                             fx_shader_names[k], L.phi, L.theta, p, th, (th + 1u) & 0xFFu, step, bound);
                    if (th != 255u) continue;
                    double ex = exact_nl(c1, L) - exact_nl(c0, L);
                    double dd = fabs(((double)a[c1] - (double)a[c0]) - ex);
                    tu_worst_add(&wstep, step / bound, "%s light(%u,%u) p %u step %.0f bound %.3f", fx_shader_names[k],
                                 L.phi, L.theta, p, step, bound);
                    tu_worst_add(&wdiff, dd, "%s light(%u,%u) p %u", fx_shader_names[k], L.phi, L.theta, p);
                    if (step > worst_seam) worst_seam = step;
                    TU_CHECK(&t, dd <= 2.0 * B, "%s light(%u,%u) p %u: seam step %.0f, exact %.4f", fx_shader_names[k],
                             L.phi, L.theta, p, (double)a[c1] - (double)a[c0], ex);
                }
            }
        }
    }

    /* (c) encoders at the seam */
    tu_rng r;
    tu_seed(&r, 0x7365616Du);
    tu_worst wm;
    tu_worst_init(&wm, "int encoder's margin where it differs, at the seam");
    long encodes = 0;
    for (int i = 0; i < 200000; i++) {
        double ang = (tu_unit(&r) * 3.0 - 1.5) * 2.0 * OR_U;
        int32_t X = tu_range(&r, 1 << 10, 1 << 24);
        int32_t y = (int32_t)llround((double)X * tan(ang));
        int32_t z = tu_range(&r, -(1 << 24), 1 << 24);
        int side = i & 1 ? -1 : 1;
        int32_t g[3] = {side * X, side * y, z};
        uint32_t m, pi, ti, mf, pf, tf;
        assert_int_equal(vsh_encode_gradient(g, 0, &m, &pi, &ti), VSH_OK);
        assert_int_equal(vsh_encode_gradient_float(g, 0, &mf, &pf, &tf), VSH_OK);
        or_code ex;
        or_encode_int(g[0], g[1], g[2], &ex);
        or_reserve_zero_code(g[1], &ex);
        uint32_t centre = side > 0 ? 0u : 128u;
        TU_CHECK(&t, or_theta_diff(ti, centre) <= 1 && or_theta_diff(tf, centre) <= 1, "g=(%d,%d,%d): theta %u / %u", g[0],
                 g[1], g[2], ti, tf);
        TU_CHECK(&t, tf == ex.theta || ex.theta_margin <= FLOAT_TAU, "g=(%d,%d,%d): float theta %u exact %u (pos %.9f)",
                 g[0], g[1], g[2], tf, ex.theta, ex.theta_pos);
        if (ti != ex.theta) tu_worst_add(&wm, ex.theta_margin, "g=(%d,%d,%d) theta %u exact %u", g[0], g[1], g[2], ti, ex.theta);
        TU_CHECK(&t, ti == ex.theta || ex.theta_margin <= TAU, "g=(%d,%d,%d): int theta %u exact %u (pos %.9f)", g[0],
                 g[1], g[2], ti, ex.theta, ex.theta_pos);
        encodes++;
    }
    static const int32_t Xs[4] = {1, 256, 65535, 1 << 25};
    for (unsigned i = 0; i < 4; i++)
        for (int dy = -1; dy <= 1; dy++) {
            if (Xs[i] < 256 && dy != 0) continue; /* atan(1/X) must stay inside half a step */
            for (int side = -1; side <= 1; side += 2) {
                int32_t g[3] = {side * Xs[i], dy, 7};
                uint32_t m, pi, ti, mf, pf, tf;
                assert_int_equal(vsh_encode_gradient(g, 0, &m, &pi, &ti), VSH_OK);
                assert_int_equal(vsh_encode_gradient_float(g, 0, &mf, &pf, &tf), VSH_OK);
                uint32_t want = side > 0 ? 0u : 128u;
                TU_CHECK(&t, ti == want && tf == want, "g=(%d,%d,7): theta int %u float %u, want %u", g[0], dy, ti, tf, want);
            }
        }
    printf("  (a) %llu code pairs turned by 1, 128 and 255 codes, bit for bit; (c) %ld seam encodings\n", wraps, encodes);
    printf("  largest seam step measured %.0f LSB (the bound with sin phiN = sin phiL = 1: %.4f)\n", worst_seam,
           32768.0 * sin(OR_U) + 2.0 * B);
    tu_worst_bound_print(&wstep, 1.0, "of the bound");
    tu_worst_bound_print(&wdiff, 2.0 * B, "LSB Q1.14");
    tu_worst_bound_print(&wm, TAU, "steps");
    tu_tally_done(&t);
    fx_shaders_free(&s);
    free(mt);
    free(a);
    free(b);
}

/* ---- 5. index extremes ---------------------------------------------------- */

/* dphi = pL - p reaches -255 and +255, sigma = pL + p + 1 reaches 1 and 511,
 * dtheta 0 and 255: the ends of every layout's index range (tables.h).
 * Every normal code, lights at both poles, on both sides of the seam and at
 * random, both sides, all six shaders through the kernels (vsh_shade) and
 * vsh_shade_nl, with 256 materials so the last material row and level are
 * read too.  Every table, LUT and material table is its own exactly-sized
 * malloc'd buffer: under SAN=1 AddressSanitizer turns any read outside one
 * into a failure.  The values: N.L exactly tables.h's formula
 * clamp(E(dphi, d) + E(sigma, d + 128)) with the sides applied (bound 0),
 * within B of exact, and the RGBA word exactly the material table's entry at
 * the kernel's level; a 1- and a 5-material table (mask 0 and 7, padding
 * rows) read inside too. */
static void hard_index_extremes_read_only_inside_every_table(void **state)
{
    (void)state;
    const double B = fx_table_nl_bound();
    vsh_material mats[256];
    tu_rng r;
    tu_seed(&r, 0x65787472u);
    for (unsigned i = 0; i < 256; i++) {
        if (i < FX_NHM) {
            mats[i] = fx_hard_materials[i];
            continue;
        }
        mats[i].ka = (vsh_uq15)tu_below(&r, 32769);
        mats[i].kd = (vsh_uq15)tu_below(&r, 32769);
        mats[i].r = (uint8_t)tu_below(&r, 256);
        mats[i].g = (uint8_t)tu_below(&r, 256);
        mats[i].b = (uint8_t)tu_below(&r, 256);
        mats[i].a = (uint8_t)tu_below(&r, 256);
    }
    size_t mb;
    uint32_t *mt = fx_material_table(mats, 256, &mb);
    fx_shaders s;
    fx_shaders_init(&s, NULL, mt, mb, 256, VSH_ONE_SIDED);
    uint32_t *vox = tu_alloc(NV * 4u), *out = tu_alloc(NV * 4u);
    vsh_q14 *nl = tu_alloc(NV * 2u);
    int32_t *want = tu_alloc(NV * sizeof *want);
    for (uint32_t c = 0; c < NV; c++) vox[c] = vsh_voxel_pack((c * 7u + (c >> 8)) & 0xFFu, 1u + c % 255u, c >> 8, c & 0xFFu);
    vsh_light lights[48];
    unsigned n = 0;
    static const uint8_t pt[6] = {0, 1, 127, 128, 254, 255};
    static const uint8_t sp[8] = {1, 2, 64, 127, 128, 191, 253, 254};
    for (unsigned i = 0; i < 6; i++) {
        lights[n++] = fx_light(0, pt[i]);
        lights[n++] = fx_light(255, pt[i]);
    }
    for (unsigned i = 0; i < 8; i++) {
        lights[n++] = fx_light(sp[i], 0);
        lights[n++] = fx_light(sp[i], 255);
    }
    while (n < 44) lights[n++] = fx_light(tu_below(&r, 256), tu_below(&r, 256));
    tu_tally t;
    tu_tally_init(&t, "index extremes: formula bits, inside every table");
    tu_worst we;
    tu_worst_init(&we, "|N.L - exact|, index-extreme lights");
    int dmin = 1000, dmax = -1000, smin = 1000, smax = -1000;
    unsigned long long ends[4] = {0, 0, 0, 0}, shaded = 0;
    for (unsigned li = 0; li < n; li++) {
        const vsh_light L = lights[li];
        for (uint32_t c = 0; c < NV; c++) {
            int dphi = (int)L.phi - (int)(c >> 8), sphi = (int)L.phi + (int)(c >> 8) + 1;
            if (dphi < dmin) dmin = dphi;
            if (dphi > dmax) dmax = dphi;
            if (sphi < smin) smin = sphi;
            if (sphi > smax) smax = sphi;
            ends[0] += dphi == -255;
            ends[1] += dphi == 255;
            ends[2] += sphi == 1;
            ends[3] += sphi == 511;
            want[c] = fx_clamp_q14(fx_formula_raw(L.phi, L.theta, c >> 8, c & 0xFFu));
            double e = fabs((double)want[c] - exact_nl(c, L));
            tu_worst_add(&we, e, "light(%u,%u) code(%u,%u)", L.phi, L.theta, c >> 8, c & 0xFFu);
            TU_CHECK(&t, e <= B, "light(%u,%u) code(%u,%u): formula %d, exact %.4f", L.phi, L.theta, c >> 8, c & 0xFFu,
                     want[c], exact_nl(c, L));
        }
        for (int sides = 0; sides < 2; sides++) {
            fx_shaders_rebind(&s, mt, mb, 256, (vsh_sides)sides);
            fx_shaders_set_light(&s, L);
            for (unsigned k = 0; k < FX_NSH; k++) {
                assert_int_equal(vsh_shade(&s.sh[k], vox, out, NV), VSH_OK);
                assert_int_equal(vsh_shade_nl(&s.sh[k], vox, nl, NV), VSH_OK);
                for (uint32_t c = 0; c < NV; c++) {
                    int32_t w = fx_sided(want[c], (vsh_sides)sides);
                    uint32_t word = mt[vsh_voxel_material(vox[c]) * VSH_MATERIAL_ROW_WORDS + fx_level(w)];
                    TU_CHECK(&t, nl[c] == w && out[c] == word,
                             "%s %s light(%u,%u) code(%u,%u): nl %d want %d, rgba 0x%08x want 0x%08x", fx_shader_names[k],
                             sides ? "two" : "one", L.phi, L.theta, c >> 8, c & 0xFFu, nl[c], w, out[c], word);
                }
                shaded += NV;
            }
        }
    }
    TU_CHECK(&t, dmin == -255 && dmax == 255 && smin == 1 && smax == 511, "index ranges dphi [%d,%d] sigma [%d,%d]", dmin,
             dmax, smin, smax);
    TU_CHECK(&t, ends[0] && ends[1] && ends[2] && ends[3], "an index end was not reached");
    /* masked material rows: 1 material (mask 0), 5 (rows 8, padding 5..7) */
    static const uint32_t nms[2] = {1, 5};
    for (unsigned mi = 0; mi < 2; mi++) {
        size_t sb;
        uint32_t *small = fx_material_table(mats, nms[mi], &sb);
        uint32_t rows = 0;
        assert_int_equal(vsh_material_table_rows(nms[mi], &rows), VSH_OK);
        fx_shaders_rebind(&s, small, sb, nms[mi], VSH_TWO_SIDED);
        fx_shaders_set_light(&s, lights[mi]);
        for (uint32_t c = 0; c < NV; c++)
            want[c] = fx_sided(fx_clamp_q14(fx_formula_raw(lights[mi].phi, lights[mi].theta, c >> 8, c & 0xFFu)),
                               VSH_TWO_SIDED);
        for (unsigned k = 0; k < FX_NSH; k++) {
            assert_int_equal(vsh_shade(&s.sh[k], vox, out, NV), VSH_OK);
            for (uint32_t c = 0; c < NV; c++) {
                uint32_t row = vsh_voxel_material(vox[c]) & (rows - 1u);
                uint32_t word = row < nms[mi] ? small[row * VSH_MATERIAL_ROW_WORDS + fx_level(want[c])] : 0u;
                TU_CHECK(&t, out[c] == word, "%s %u materials, voxel 0x%08x: 0x%08x want 0x%08x", fx_shader_names[k],
                         nms[mi], vox[c], out[c], word);
            }
        }
        free(small);
    }
    printf("  %u lights, %llu voxels shaded; dphi [%d, %d] (ends hit %llu, %llu times), sigma [%d, %d] (%llu, %llu)\n", n,
           shaded, dmin, dmax, ends[0], ends[1], smin, smax, ends[2], ends[3]);
    tu_worst_bound_print(&we, B, "LSB Q1.14");
    tu_tally_done(&t);
    fx_shaders_free(&s);
    free(mt);
    free(vox);
    free(out);
    free(nl);
    free(want);
}

/* ---- 7. grazing light ----------------------------------------------------- */

/* N.L near 0.  One-sided: a back-facing code (exact N.L < 0) gets N.L =
 * max(0, raw) with raw <= exact + B < B, so at most 1 LSB, and exactly 0 once
 * exact <= -B; either way below half a level (2^(13 - NL_BITS) LSB), so its
 * colour is the ambient word, level 0, exactly.  Two-sided is symmetric: the
 * antipode of code (p, t) is code (255 - p, t + 128) exactly, and the
 * entries' exact symmetries (odd about k = 256, even, periodic; tables.h)
 * make its raw N.L exactly the negative, so two-sided N.L(-N) = N.L(N) bit
 * for bit and one-sided N.L(N) + N.L(-N) = two-sided N.L(N).  The table sum
 * is also reciprocal, N.L = L.N bit for bit (swapping normal and light).
 * trad_fixed and trad_float: -n is exact in Q15 and in float, so their
 * two-sided N.L is bit for bit symmetric too; back-facing gives 0 one-sided
 * once exact is below minus their bound (test_kernels.c: the light's Q1.14
 * rounding + 3/4 LSB; 5 2^-24 in float). */
static void hard_grazing_light_back_faces_give_zero_one_sided_and_two_sided_is_symmetric(void **state)
{
    (void)state;
    const double B = fx_table_nl_bound();
    size_t mb;
    uint32_t *mt = fx_material_table(fx_hard_materials, FX_NHM, &mb);
    fx_shaders one, two;
    fx_shaders_init(&one, NULL, mt, mb, FX_NHM, VSH_ONE_SIDED);
    fx_shaders_init(&two, one.tab, mt, mb, FX_NHM, VSH_TWO_SIDED);
    uint32_t *vox = tu_alloc(NV * 4u), *out = tu_alloc(NV * 4u);
    vsh_q14 *raw = tu_alloc(NV * 2u), *n1 = tu_alloc(NV * 2u), *n2 = tu_alloc(NV * 2u);
    for (uint32_t c = 0; c < NV; c++) vox[c] = vsh_voxel_pack(c & 7u, 9, c >> 8, c & 0xFFu);
    uint32_t amb[FX_NHM];
    for (unsigned m = 0; m < FX_NHM; m++) amb[m] = fx_material_word(&fx_hard_materials[m], 0);
    vsh_light lights[64];
    unsigned nlights = fx_lights(lights, 64, 8, 0x67726Au);
    tu_tally t;
    tu_tally_init(&t, "grazing: back faces 0 one-sided, two-sided symmetric");
    tu_worst wb, wg;
    tu_worst_init(&wb, "one-sided N.L of back-facing codes");
    tu_worst_init(&wg, "| two-sided N.L - |exact| |, |exact| <= B");
    unsigned long long back = 0, back_one = 0, grazing = 0;
    for (unsigned li = 0; li < nlights; li++) {
        const vsh_light L = lights[li];
        fx_shaders_set_light(&one, L);
        fx_shaders_set_light(&two, L);
        code_nl_all(&one.sh[0], raw);
        for (unsigned k = 0; k < FX_NSH; k++) {
            assert_int_equal(vsh_shade_nl(&one.sh[k], vox, n1, NV), VSH_OK);
            assert_int_equal(vsh_shade_nl(&two.sh[k], vox, n2, NV), VSH_OK);
            assert_int_equal(vsh_shade(&one.sh[k], vox, out, NV), VSH_OK);
            for (uint32_t c = 0; c < NV; c++) {
                uint32_t a = antipode(c);
                double ex = exact_nl(c, L);
                if (k == 0) {
                    TU_CHECK(&t, raw[a] == -raw[c], "light(%u,%u) code(%u,%u) raw %d, antipode (%u,%u) raw %d", L.phi,
                             L.theta, c >> 8, c & 0xFFu, raw[c], a >> 8, a & 0xFFu, raw[a]);
                    if (ex < 0.0) {
                        back++;
                        back_one += n1[c] != 0;
                    }
                    if (fabs(ex) <= B) {
                        grazing++;
                        tu_worst_add(&wg, fabs((double)n2[c] - fabs(ex)), "light(%u,%u) code(%u,%u)", L.phi, L.theta,
                                     c >> 8, c & 0xFFu);
                    }
                }
                TU_CHECK(&t, n2[c] == n2[a] && n1[c] + n1[a] == n2[c],
                         "%s light(%u,%u) code(%u,%u): one %d two %d; antipode one %d two %d", fx_shader_names[k], L.phi,
                         L.theta, c >> 8, c & 0xFFu, n1[c], n2[c], n1[a], n2[a]);
                if (ex < 0.0) {
                    tu_worst_add(&wb, (double)n1[c], "%s light(%u,%u) code(%u,%u) exact %.4f", fx_shader_names[k], L.phi,
                                 L.theta, c >> 8, c & 0xFFu, ex);
                    TU_CHECK(&t, (double)n1[c] <= fmax(0.0, ex + B) && (ex > -B || n1[c] == 0) && out[c] == amb[c & 7u],
                             "%s light(%u,%u) back-facing code(%u,%u) exact %.4f: one-sided %d, rgba 0x%08x ambient 0x%08x",
                             fx_shader_names[k], L.phi, L.theta, c >> 8, c & 0xFFu, ex, n1[c], out[c], amb[c & 7u]);
                }
            }
        }
        /* reciprocity, on the three table kernels (a light move is free there) */
        uint32_t lc = (uint32_t)L.phi << 8 | L.theta;
        if (li % 4 == 0)
            for (unsigned k = 0; k < 3; k++)
                for (uint32_t c = 0; c < NV; c++) {
                    assert_int_equal(vsh_shader_set_light(&one.sh[k], fx_light(c >> 8, c & 0xFFu)), VSH_OK);
                    vsh_q14 v = vsh_shader_code_nl(&one.sh[k], lc);
                    TU_CHECK(&t, v == raw[c], "%s: N.L(light %u, normal %u) = %d, N.L(light %u, normal %u) = %d",
                             fx_shader_names[k], c, lc, v, lc, c, raw[c]);
                }
    }
    TU_CHECK(&t, wb.worst <= floor(B), "a back-facing code got one-sided N.L %g", wb.worst);

    /* traditional kernels */
    const double *dirs = or_dir_table();
    vsh_trad_voxel *qv = tu_alloc(2u * NV * sizeof *qv);
    vsh_float_voxel *fv = tu_alloc(2u * NV * sizeof *fv);
    for (uint32_t c = 0; c < NV; c++)
        for (int a = 0; a < 3; a++) {
            qv[c].n[a] = (vsh_q15)floor(dirs[c * 3u + a] * 32767.0 + 0.5);
            qv[NV + c].n[a] = (vsh_q15)-qv[c].n[a];
            fv[c].n[a] = (float)dirs[c * 3u + a];
            fv[NV + c].n[a] = -fv[c].n[a];
            qv[c].material = qv[NV + c].material = fv[c].material = fv[NV + c].material = 0;
            qv[c].magnitude = qv[NV + c].magnitude = fv[c].magnitude = fv[NV + c].magnitude = 1;
        }
    size_t tb = fx_trad_materials_size(1), fb = fx_trad_float_materials_size(1);
    vsh_trad_material *tm = tu_alloc(tb);
    vsh_trad_float_material *fm = tu_alloc(fb);
    assert_int_equal(vsh_trad_materials_build(&fx_hard_materials[7], 1, tm, tb), VSH_OK);
    assert_int_equal(vsh_trad_float_materials_build(&fx_hard_materials[7], 1, fm, fb), VSH_OK);
    vsh_q14 *q1 = tu_alloc(2u * NV * 2u), *q2 = tu_alloc(2u * NV * 2u);
    float *f1 = tu_alloc(2u * NV * sizeof *f1), *f2 = tu_alloc(2u * NV * sizeof *f2);
    for (unsigned li = 0; li < nlights; li++) {
        const vsh_light L = lights[li];
        int16_t lq[3];
        assert_int_equal(vsh_light_vector_q14(&L, lq), VSH_OK);
        const double *ld = dir((uint32_t)L.phi << 8 | L.theta);
        vsh_trad_shader ts1, ts2;
        vsh_trad_float_shader fs1, fs2;
        assert_int_equal(vsh_trad_shader_init(&ts1, &L, VSH_ONE_SIDED, tm, tb, 1), VSH_OK);
        assert_int_equal(vsh_trad_shader_init(&ts2, &L, VSH_TWO_SIDED, tm, tb, 1), VSH_OK);
        assert_int_equal(vsh_trad_float_shader_init(&fs1, &L, VSH_ONE_SIDED, fm, fb, 1), VSH_OK);
        assert_int_equal(vsh_trad_float_shader_init(&fs2, &L, VSH_TWO_SIDED, fm, fb, 1), VSH_OK);
        assert_int_equal(vsh_shade_nl_trad_fixed(&ts1, qv, q1, 2u * NV), VSH_OK);
        assert_int_equal(vsh_shade_nl_trad_fixed(&ts2, qv, q2, 2u * NV), VSH_OK);
        assert_int_equal(vsh_shade_nl_trad_float(&fs1, fv, f1, 2u * NV), VSH_OK);
        assert_int_equal(vsh_shade_nl_trad_float(&fs2, fv, f2, 2u * NV), VSH_OK);
        for (uint32_t c = 0; c < 2u * NV; c++) {
            uint32_t a = c < NV ? c + NV : c - NV;
            TU_CHECK(&t, q2[c] == q2[a] && q1[c] + q1[a] == q2[c], "trad_fixed light(%u,%u) normal %u: one %d/%d two %d/%d",
                     L.phi, L.theta, c, q1[c], q1[a], q2[c], q2[a]);
            TU_CHECK(&t, f2[c] == f2[a] && (f1[c] == 0.0f || f1[a] == 0.0f) && f1[c] + f1[a] == f2[c],
                     "trad_float light(%u,%u) normal %u: one %.9g/%.9g two %.9g/%.9g", L.phi, L.theta, c, (double)f1[c],
                     (double)f1[a], (double)f2[c], (double)f2[a]);
            double nq[3] = {qv[c].n[0] / 32768.0, qv[c].n[1] / 32768.0, qv[c].n[2] / 32768.0};
            double exq = 16384.0 * or_dot3(nq, ld);
            double bound = fabs(nq[0]) * fabs(lq[0] - 16384.0 * ld[0]) + fabs(nq[1]) * fabs(lq[1] - 16384.0 * ld[1]) +
                           fabs(nq[2]) * fabs(lq[2] - 16384.0 * ld[2]) + 0.75;
            if (exq <= -bound) TU_CHECK(&t, q1[c] == 0, "trad_fixed light(%u,%u) back-facing normal %u: %d", L.phi, L.theta, c, q1[c]);
            double nf[3] = {fv[c].n[0], fv[c].n[1], fv[c].n[2]};
            if (or_dot3(nf, ld) <= -5.0 * ldexp(1.0, -24))
                TU_CHECK(&t, f1[c] == 0.0f, "trad_float light(%u,%u) back-facing normal %u: %.9g", L.phi, L.theta, c,
                         (double)f1[c]);
        }
    }
    printf("  %llu back-facing code/light pairs, %llu of them (within B of the terminator) at one-sided N.L 1; %llu"
           " grazing (|exact| <= B)\n",
           back, back_one, grazing);
    tu_worst_bound_print(&wb, B, "LSB Q1.14");
    tu_worst_bound_print(&wg, B, "LSB Q1.14");
    tu_tally_done(&t);
    fx_shaders_free(&two);
    fx_shaders_free(&one);
    free(mt);
    free(vox);
    free(out);
    free(raw);
    free(n1);
    free(n2);
    free(qv);
    free(fv);
    free(tm);
    free(fm);
    free(q1);
    free(q2);
    free(f1);
    free(f2);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(hard_poles_nl_is_independent_of_theta_within_derived_bound),
        cmocka_unit_test(hard_pole_lights_shade_every_normal_code_within_bound),
        cmocka_unit_test(hard_theta_seam_wraps_exactly_and_nl_is_continuous_across_it),
        cmocka_unit_test(hard_index_extremes_read_only_inside_every_table),
        cmocka_unit_test(hard_grazing_light_back_faces_give_zero_one_sided_and_two_sided_is_symmetric),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
