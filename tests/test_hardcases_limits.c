/* test_hardcases_limits.c - hard cases: saturation and overflow, extreme materials, 10^7 random pairs.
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

/* ---- 6. saturation and overflow ------------------------------------------- */

/* shade.h: F + G is summed in int32 and clamped to [-2^14, 2^14], never
 * wrapped in 16 bits.  With the real tables the sum never leaves
 * [-2^14 - 1, 2^14 + 1] (each entry within B < 2 of exact and |N.L| <= 1;
 * scanned over every (pL, p, dtheta), 16.7 M sums), so the clamp is
 * unreachable there and a 16-bit sum could not be caught.  The saturating
 * tables of fixture.c (every entry +-2^14, the real tables' symmetries) make
 * the sum reach +-2^15, which a 16-bit sum would wrap to -2^15: every layout
 * and every LUT must return clamp(E'(dphi) + E'(sigma)) - 2^14 where the sum
 * is 2^15 - after the sides, and as the RGBA word of that level.  Bound:
 * exact. */
static void hard_nl_sum_is_clamped_in_32_bits_never_wrapped_in_16(void **state)
{
    (void)state;
    tu_tally t;
    tu_tally_init(&t, "N.L = clamp(F + G) in int32, saturating tables");
    int32_t lo = 0, hi = 0;
    for (uint32_t pl = 0; pl < 256u; pl++)
        for (uint32_t p = 0; p < 256u; p++)
            for (uint32_t d = 0; d < 256u; d++) {
                int32_t v = fx_formula_raw(pl, d, p, 0);
                if (v < lo) lo = v;
                if (v > hi) hi = v;
            }
    TU_CHECK(&t, lo >= -16385 && hi <= 16385, "real tables: F + G in [%d, %d]", lo, hi);
    printf("  real tables: F + G over every (pL, p, dtheta) in [%d, %d] (the clamp is never needed)\n", lo, hi);

    vsh_q14 *sign[3];
    for (unsigned i = 0; i < 3; i++) sign[i] = fx_sign_tables(fx_layouts[i], NULL);
    size_t mb;
    uint32_t *mt = fx_material_table(fx_hard_materials, FX_NHM, &mb);
    fx_shaders s;
    fx_shaders_init(&s, sign, mt, mb, FX_NHM, VSH_ONE_SIDED);
    uint32_t *vox = tu_alloc(NV * 4u), *out = tu_alloc(NV * 4u);
    vsh_q14 *nl = tu_alloc(NV * 2u), *raw = tu_alloc(NV * 2u);
    for (uint32_t c = 0; c < NV; c++) vox[c] = vsh_voxel_pack(c % 7u, 200, c >> 8, c & 0xFFu);
    vsh_light lights[64];
    unsigned nlights = fx_lights(lights, 64, 8, 0x73617475u);
    tu_worst we;
    tu_worst_init(&we, "|N.L - clamp(int32 F + G)|, saturating tables");
    unsigned long long at_max = 0, at_min = 0;
    for (int sides = 0; sides < 2; sides++) {
        fx_shaders_rebind(&s, mt, mb, FX_NHM, (vsh_sides)sides);
        for (unsigned li = 0; li < nlights; li++) {
            const vsh_light L = lights[li];
            fx_shaders_set_light(&s, L);
            for (unsigned k = 0; k < FX_NSH; k++) {
                assert_int_equal(vsh_shade(&s.sh[k], vox, out, NV), VSH_OK);
                assert_int_equal(vsh_shade_nl(&s.sh[k], vox, nl, NV), VSH_OK);
                for (uint32_t c = 0; c < NV; c++) raw[c] = vsh_shader_code_nl(&s.sh[k], c);
                for (uint32_t c = 0; c < NV; c++) {
                    uint32_t p = c >> 8;
                    int32_t sum = fx_sign_entry((int32_t)L.phi - (int32_t)p) + fx_sign_entry((int32_t)(L.phi + p + 1u));
                    if (k == 0 && sides == 0) {
                        at_max += sum == 32768;
                        at_min += sum == -32768;
                    }
                    int32_t want = fx_sided(fx_clamp_q14(sum), (vsh_sides)sides);
                    uint32_t word = mt[vsh_voxel_material(vox[c]) * VSH_MATERIAL_ROW_WORDS + fx_level(want)];
                    tu_worst_add(&we, fabs((double)nl[c] - want), "%s light(%u,%u) code(%u,%u) sum %d", fx_shader_names[k],
                                 L.phi, L.theta, p, c & 0xFFu, sum);
                    TU_CHECK(&t, raw[c] == fx_clamp_q14(sum) && nl[c] == want && out[c] == word,
                             "%s %s light(%u,%u) code(%u,%u): F+G = %d, code_nl %d nl %d (want %d) rgba 0x%08x (0x%08x)",
                             fx_shader_names[k], sides ? "two" : "one", L.phi, L.theta, p, c & 0xFFu, sum, raw[c], nl[c],
                             want, out[c], word);
                }
            }
        }
    }
    TU_CHECK(&t, at_max > 0 && at_min > 0, "the saturating sums were not reached");
    printf("  saturating tables: %llu (light, code) sums at +2^15 and %llu at -2^15, per shader and side\n", at_max, at_min);
    tu_worst_bound_print(&we, 0.0, "LSB Q1.14");
    tu_tally_done(&t);
    fx_shaders_free(&s);
    for (unsigned i = 0; i < 3; i++) free(sign[i]);
    free(mt);
    free(vox);
    free(out);
    free(nl);
    free(raw);
}

/* Ka + Kd (N.L) above one clamps, and colour 255 with Ka + Kd = 1 gives 255.
 * Material table (material.h): I = Ka 2^B + Kd level is exactly 2^(15+B)
 * when Ka + Kd = 1 and level = 2^B, and channel = (I c + 2^(14+B)) >>
 * (15+B) = c exactly - for every one of the 32,769 splits and every colour;
 * above one I is clamped first, so every level gives exactly
 * round(min(1, Ka + Kd level/2^B) c) <= c, non-decreasing in the level.
 * Table kernels: a normal on its own light's code has N.L exactly 2^14
 * (F = E(0, 0) = 2^14, G = E(2p + 1, 128) = 0: cos 0 and cos(pi/2) are exact
 * in vsh_cos_q30), for all 65,536 codes, so it reads the top level.
 * trad_fixed, normal round(32767 L) on the light L: N.L falls short of 1 by at
 * most d = 2^-15 (the 32767 scale) + sqrt3 2^-16 (the normal's rounding) +
 * sqrt3 2^-14 (the light's Q1.14 rounding, 1 LSB per component) + 2^-16
 * (Q1.29 -> Q15) < 1.8e-4, and KdC = round(Kd c 2^8) costs 2^-9 more; so a
 * channel of c = 255 with Ka + Kd = 1 is within 255 d + 2^-9 < 0.05 below 255
 * and, clamped to the colour, rounds to exactly 255 (float: far closer).
 * With Ka = Kd = 1 and N.L clamped to 1, KaC + KdC N.L reaches 2^32 - 2^24:
 * still no uint32 wrap, clamped to the colour. */
static void hard_material_above_one_clamps_and_colour_255_with_ka_plus_kd_one_stays_255(void **state)
{
    (void)state;
    tu_tally t;
    tu_tally_init(&t, "I = min(1, Ka + Kd N.L); colour 255 at Ka + Kd = 1 is 255");
    const uint32_t top = VSH_NL_LEVELS - 1u;
    for (uint32_t ka = 0; ka <= 32768u; ka++) {
        for (uint32_t c = 0; c < 256u; c += (ka % 64u == 0) ? 1u : 85u) {
            vsh_material m = {(vsh_uq15)ka, (vsh_uq15)(32768u - ka), (uint8_t)c, 255, (uint8_t)(255u - c), (uint8_t)ka};
            uint32_t w = vsh_material_shade_level(&m, top);
            TU_CHECK(&t, w == vsh_rgba_pack(c, 255, 255u - c, ka & 0xFFu), "Ka %u Kd %u colour (%u,255,%u): 0x%08x", ka,
                     32768u - ka, c, 255u - c, w);
        }
    }
    tu_rng r;
    tu_seed(&r, 0x636C616Du);
    for (unsigned i = 0; i < 3000; i++) {
        vsh_material m;
        if (i == 0) m = fx_hard_materials[4];
        else {
            m.ka = (vsh_uq15)tu_range(&r, 1, 32768);
            m.kd = (vsh_uq15)tu_range(&r, (int32_t)(32769u - m.ka), 32768);
            m.r = (uint8_t)tu_below(&r, 256);
            m.g = 255;
            m.b = (uint8_t)tu_below(&r, 256);
            m.a = (uint8_t)tu_below(&r, 256);
        }
        uint32_t prev = 0;
        for (uint32_t level = 0; level <= top; level++) {
            uint32_t w = vsh_material_shade_level(&m, level);
            TU_CHECK(&t, w == fx_material_word(&m, level), "Ka %u Kd %u level %u: 0x%08x want 0x%08x", m.ka, m.kd, level, w,
                     fx_material_word(&m, level));
            TU_CHECK(&t, vsh_rgba_r(w) <= m.r && vsh_rgba_g(w) <= m.g && vsh_rgba_b(w) <= m.b, "above the colour");
            TU_CHECK(&t, level == 0 || (vsh_rgba_r(w) >= vsh_rgba_r(prev) && vsh_rgba_g(w) >= vsh_rgba_g(prev) &&
                                        vsh_rgba_b(w) >= vsh_rgba_b(prev)),
                     "Ka %u Kd %u: decreasing at level %u", m.ka, m.kd, level);
            if ((uint64_t)m.ka * (top) + (uint64_t)m.kd * level >= 32768ull * top)
                TU_CHECK(&t, w == vsh_rgba_pack(m.r, m.g, m.b, m.a), "Ka %u Kd %u level %u: I >= 1 but 0x%08x", m.ka, m.kd,
                         level, w);
            prev = w;
        }
    }

    /* table kernels: every code on its own light */
    size_t mb;
    uint32_t *mt = fx_material_table(fx_hard_materials, FX_NHM, &mb);
    fx_shaders s;
    fx_shaders_init(&s, NULL, mt, mb, FX_NHM, VSH_ONE_SIDED);
    tu_worst wn;
    tu_worst_init(&wn, "|N.L - 2^14|, normal on its light, 3 table kernels");
    for (uint32_t c = 0; c < NV; c++) {
        uint32_t vox[FX_NHM], out[FX_NHM];
        for (uint32_t m = 0; m < FX_NHM; m++) vox[m] = vsh_voxel_pack(m, 1, c >> 8, c & 0xFFu);
        for (unsigned k = 0; k < (c % 1024u == 0 ? (unsigned)FX_NSH : 3u); k++) {
            assert_int_equal(vsh_shader_set_light(&s.sh[k], fx_light(c >> 8, c & 0xFFu)), VSH_OK);
            vsh_q14 v = vsh_shader_code_nl(&s.sh[k], c);
            tu_worst_add(&wn, fabs((double)v - 16384.0), "%s code(%u,%u)", fx_shader_names[k], c >> 8, c & 0xFFu);
            assert_int_equal(vsh_shade(&s.sh[k], vox, out, FX_NHM), VSH_OK);
            for (uint32_t m = 0; m < FX_NHM; m++)
                TU_CHECK(&t, v == 16384 && out[m] == fx_material_word(&fx_hard_materials[m], top),
                         "%s code(%u,%u) on its own light: N.L %d, material %u rgba 0x%08x want 0x%08x", fx_shader_names[k],
                         c >> 8, c & 0xFFu, v, m, out[m], fx_material_word(&fx_hard_materials[m], top));
        }
    }
    TU_CHECK(&t, fx_material_word(&fx_hard_materials[3], top) == 0xFFFFFFFFu && fx_material_word(&fx_hard_materials[6], top) == 0xFFFFFFFFu,
             "white, Ka + Kd = 1 at N.L 1 is not 255");

    /* trad_fixed / trad_float: the normal on the light */
    size_t tb = fx_trad_materials_size(FX_NHM), fb = fx_trad_float_materials_size(FX_NHM);
    vsh_trad_material *tm = tu_alloc(tb);
    vsh_trad_float_material *fm = tu_alloc(fb);
    assert_int_equal(vsh_trad_materials_build(fx_hard_materials, FX_NHM, tm, tb), VSH_OK);
    assert_int_equal(vsh_trad_float_materials_build(fx_hard_materials, FX_NHM, fm, fb), VSH_OK);
    static const uint32_t full[3] = {3, 4, 6}; /* Ka + Kd >= 1: the full colour at N.L ~ 1 */
    for (int sides = 0; sides < 2; sides++)
        for (uint32_t c = 0; c < NV; c += 1u + (uint32_t)sides * 6u) {
            vsh_light L = fx_light(c >> 8, c & 0xFFu);
            vsh_trad_voxel qv[3];
            vsh_float_voxel fv[3];
            for (unsigned i = 0; i < 3; i++) {
                for (int a = 0; a < 3; a++) {
                    qv[i].n[a] = (vsh_q15)floor(dir(c)[a] * 32767.0 + 0.5);
                    fv[i].n[a] = (float)dir(c)[a];
                }
                qv[i].material = fv[i].material = (uint8_t)full[i];
                qv[i].magnitude = fv[i].magnitude = 1;
            }
            vsh_trad_shader ts;
            vsh_trad_float_shader fs;
            uint32_t oq[3], of[3];
            assert_int_equal(vsh_trad_shader_init(&ts, &L, (vsh_sides)sides, tm, tb, FX_NHM), VSH_OK);
            assert_int_equal(vsh_trad_float_shader_init(&fs, &L, (vsh_sides)sides, fm, fb, FX_NHM), VSH_OK);
            assert_int_equal(vsh_shade_trad_fixed(&ts, qv, oq, 3), VSH_OK);
            assert_int_equal(vsh_shade_trad_float(&fs, fv, of, 3), VSH_OK);
            for (unsigned i = 0; i < 3; i++) {
                const vsh_material *m = &fx_hard_materials[full[i]];
                uint32_t want = vsh_rgba_pack(m->r, m->g, m->b, m->a);
                TU_CHECK(&t, oq[i] == want && of[i] == want, "light(%u,%u) material %u on the light: fixed 0x%08x float 0x%08x want 0x%08x",
                         c >> 8, c & 0xFFu, full[i], oq[i], of[i], want);
            }
        }
    /* N.L clamped to 1 with Ka = Kd = 1: KaC + KdC 2^15 = 2^32 - 2^24, no wrap */
    vsh_light diag;
    assert_int_equal(vsh_light_from_vector(1, 1, 1, &diag), VSH_OK);
    vsh_trad_shader ts;
    vsh_trad_voxel big[2] = {{{32767, 32767, 32767}, 4, 1}, {{32767, 32767, 32767}, 3, 1}};
    uint32_t ob[2];
    vsh_q14 nb[2];
    assert_int_equal(vsh_trad_shader_init(&ts, &diag, VSH_ONE_SIDED, tm, tb, FX_NHM), VSH_OK);
    assert_int_equal(vsh_shade_trad_fixed(&ts, big, ob, 2), VSH_OK);
    assert_int_equal(vsh_shade_nl_trad_fixed(&ts, big, nb, 2), VSH_OK);
    TU_CHECK(&t, nb[0] == 16384 && ob[0] == vsh_rgba_pack(255, 0, 128, 128) && ob[1] == 0xFFFFFFFFu,
             "non-unit normal, N.L clamped: nl %d rgba 0x%08x 0x%08x", nb[0], ob[0], ob[1]);
    tu_worst_bound_print(&wn, 0.0, "LSB Q1.14");
    tu_tally_done(&t);
    fx_shaders_free(&s);
    free(mt);
    free(tm);
    free(fm);
}

/* The largest 16-bit gradient: 0 beside 65535 (u16), -32768 beside 32767
 * (s16, offset to the same 0..65535), and the 8-bit extremes, weight 16 on
 * every axis, with the one-sided border difference that doubles it:
 * normalize.h bounds |g_a| by 16 2 65535 = 2,097,120 < 2^21, and that value
 * is reached on all three axes at once.  Every voxel's gradient is exactly
 * the reference (int64) - under SAN=1 a signed overflow anywhere in the
 * gradient or encoder arithmetic aborts - its magnitude code is exactly
 * round(|g| / 2^(shift + 1)) clamped to 1..255 (saturated at 255 for shift
 * <= 12; an exact .5 tie may go either way, the integer encoder also within
 * TAU of one), its direction the exact nearest code (integer within TAU of a
 * bin edge, float within FLOAT_TAU) and int vs float within one code.  The
 * encoder's own limit, components in {-2^25, 0, 2^25}, saturates too. */
static void hard_largest_16bit_gradient_saturates_the_magnitude_without_overflow(void **state)
{
    (void)state;
    tu_tally t;
    tu_tally_init(&t, "0 beside 65535: exact gradient, saturated magnitude");
    static const vsh_scalar types[4] = {VSH_SCALAR_U16, VSH_SCALAR_S16, VSH_SCALAR_U8, VSH_SCALAR_S8};
    static const uint8_t weights[2][3] = {{16, 16, 16}, {1, 16, 2}};
    static const uint8_t shifts[6] = {0, 8, 12, 13, 20, 24};
    static const uint32_t shapes[4][3] = {{2, 2, 2}, {2, 2, 2}, {3, 3, 3}, {5, 4, 3}};
    tu_worst wg;
    tu_worst_init(&wg, "|g_a|, 16-bit extremes beside each other");
    long saturated = 0, voxels = 0;
    for (unsigned ti = 0; ti < 4; ti++)
        for (unsigned pi = 0; pi < 4; pi++) {
            const uint32_t *n3 = shapes[pi];
            size_t n = (size_t)n3[0] * n3[1] * n3[2];
            int32_t *f = tu_alloc(n * sizeof *f);
            const int32_t lo = fx_type_min(types[ti]), hi = fx_type_max(types[ti]);
            for (uint32_t z = 0; z < n3[2]; z++)
                for (uint32_t y = 0; y < n3[1]; y++)
                    for (uint32_t x = 0; x < n3[0]; x++) {
                        int up;
                        switch (pi) {
                        case 0: up = x + y + z >= 1; break;               /* corner at 0: max on all axes */
                        case 1: up = x + y + z == 0; break;               /* the negative corner */
                        case 2: up = (x + 2 * y + 4 * z) & 1; break;      /* parity: max at borders only */
                        default: up = (x >= 2) != (y >= 2 && z != 1); break; /* steps */
                        }
                        f[((size_t)z * n3[1] + y) * n3[0] + x] = up ? hi : lo;
                    }
            vsh_volume v;
            void *data = fx_volume(types[ti], n3[0], n3[1], n3[2], f, &v);
            uint8_t *map = fx_classify_map(types[ti], fx_classify_shift256(types[ti]), NULL);
            for (unsigned wi = 0; wi < 2; wi++)
                for (unsigned si = 0; si < 6; si++) {
                    /* whole weights in UQ8.8: the codes are those of the integer gradient (normalize.h) */
                    vsh_normalize_params p = {map, fx_classify_shift256(types[ti]),
                                              {(uint16_t)(weights[wi][0] * VSH_WEIGHT_ONE),
                                               (uint16_t)(weights[wi][1] * VSH_WEIGHT_ONE),
                                               (uint16_t)(weights[wi][2] * VSH_WEIGHT_ONE)},
                                              shifts[si]};
                    const uint32_t wt[3] = {weights[wi][0], weights[wi][1], weights[wi][2]};
                    uint32_t *wi_ = tu_alloc(n * 4u), *wf = tu_alloc(n * 4u);
                    assert_int_equal(vsh_normalize(&v, &p, wi_, n), VSH_OK);
                    assert_int_equal(vsh_normalize_float(&v, &p, wf, n), VSH_OK);
                    for (uint32_t z = 0; z < n3[2]; z++)
                        for (uint32_t y = 0; y < n3[1]; y++)
                            for (uint32_t x = 0; x < n3[0]; x++) {
                                size_t i = ((size_t)z * n3[1] + y) * n3[0] + x;
                                int64_t g[3];
                                int32_t lg[3];
                                or_gradient(f, n3, wt, x, y, z, g);
                                assert_int_equal(vsh_gradient(&v, p.weight_q8, x, y, z, lg), VSH_OK);
                                for (int a = 0; a < 3; a++) {
                                    tu_worst_add(&wg, fabs((double)g[a]), "type %d shape %u weights %u (%u,%u,%u)",
                                                 types[ti], pi, wi, x, y, z);
                                    TU_CHECK(&t, lg[a] == 256 * g[a] && llabs(g[a]) <= 2097120,
                                             "type %d (%u,%u,%u) axis %d: gradient %d, reference %lld", types[ti], x, y,
                                             z, a, lg[a], (long long)g[a]);
                                }
                                int32_t ng[3] = {(int32_t)-g[0], (int32_t)-g[1], (int32_t)-g[2]};
                                uint32_t alt, mx = or_magnitude_code(ng, p.mag_shift, &alt);
                                uint32_t mi = vsh_voxel_magnitude(wi_[i]), mf = vsh_voxel_magnitude(wf[i]);
                                double len = sqrt((double)g[0] * g[0] + (double)g[1] * g[1] + (double)g[2] * g[2]);
                                double tie = len == 0.0 ? INFINITY : or_tie_distance(ldexp(len, -(int)(p.mag_shift + 1u)));
                                TU_CHECK(&t, mf == mx || mf == alt, "type %d (%u,%u,%u) shift %u: float magnitude %u exact %u",
                                         types[ti], x, y, z, p.mag_shift, mf, mx);
                                TU_CHECK(&t, mi == mx || mi == alt || (or_phi_diff(mi, mx) == 1 && tie <= TAU),
                                         "type %d (%u,%u,%u) shift %u: int magnitude %u exact %u", types[ti], x, y, z,
                                         p.mag_shift, mi, mx);
                                saturated += mi == 255;
                                if (len > 0.0) {
                                    or_code ex;
                                    or_encode_int(ng[0], ng[1], ng[2], &ex);
                                    uint32_t ph = vsh_voxel_phi(wi_[i]), th = vsh_voxel_theta(wi_[i]);
                                    uint32_t pf = vsh_voxel_phi(wf[i]), tf = vsh_voxel_theta(wf[i]);
                                    TU_CHECK(&t, (ph == ex.phi || ex.phi_margin <= TAU) &&
                                                     (ex.theta_free || th == ex.theta || ex.theta_margin <= TAU),
                                             "type %d -g=(%d,%d,%d): int (%u,%u) exact (%u,%u)", types[ti], ng[0], ng[1],
                                             ng[2], ph, th, ex.phi, ex.theta);
                                    TU_CHECK(&t, (pf == ex.phi || ex.phi_margin <= FLOAT_TAU) &&
                                                     (ex.theta_free || tf == ex.theta || ex.theta_margin <= FLOAT_TAU),
                                             "type %d -g=(%d,%d,%d): float (%u,%u) exact (%u,%u)", types[ti], ng[0], ng[1],
                                             ng[2], pf, tf, ex.phi, ex.theta);
                                } else {
                                    TU_CHECK(&t, (wi_[i] & 0xFFFFFFu) == 0 && (wf[i] & 0xFFFFFFu) == 0, "zero gradient word");
                                }
                                TU_CHECK(&t, vsh_voxel_material(wi_[i]) == map[(uint32_t)(f[i] - lo) >> p.classify_shift] &&
                                                 wi_[i] >> 24 == wf[i] >> 24,
                                         "material");
                                if (x == 0 && y == 0 && z == 0 && pi == 0 && wi == 0 && ti < 2 && p.mag_shift <= 12)
                                    TU_CHECK(&t, mi == 255 && mf == 255 && g[0] == 2097120 && g[1] == 2097120 && g[2] == 2097120,
                                             "the corner voxel: g=(%lld,%lld,%lld) magnitude %u/%u", (long long)g[0],
                                             (long long)g[1], (long long)g[2], mi, mf);
                                voxels++;
                            }
                    free(wi_);
                    free(wf);
                }
            free(f);
            free(data);
            free(map);
        }
    static const int32_t vals[3] = {-(1 << 25), 0, 1 << 25};
    for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++)
            for (int c = 0; c < 3; c++) {
                int32_t g[3] = {vals[a], vals[b], vals[c]};
                if (a == 1 && b == 1 && c == 1) continue;
                uint32_t m, ph, th, alt;
                assert_int_equal(vsh_encode_gradient(g, 0, &m, &ph, &th), VSH_OK);
                TU_CHECK(&t, m == 255 && m == or_magnitude_code(g, 0, &alt), "g=(%d,%d,%d): magnitude %u", g[0], g[1], g[2], m);
                or_code ex;
                or_encode_int(g[0], g[1], g[2], &ex);
                TU_CHECK(&t, ph == ex.phi && (ex.theta_free || th == ex.theta || ex.theta_margin <= TAU),
                         "g=(%d,%d,%d): (%u,%u) exact (%u,%u)", g[0], g[1], g[2], ph, th, ex.phi, ex.theta);
            }
    printf("  %ld voxels normalized, %ld with the magnitude saturated at 255\n", voxels, saturated);
    tu_worst_bound_print(&wg, 2097120.0, "(16 * 2 * 65535)");
    tu_tally_done(&t);
}

/* ---- 8. extreme materials ------------------------------------------------- */

/* Ka = 0, Kd = 0, Ka + Kd = 1, Ka + Kd = 2, black, white, alpha 0 and 255
 * (fx_hard_materials), on all eight kernels.  Table kernels, every normal code, 40
 * lights, both sides: the word is exactly the material formula at the
 * kernel's level (oracle, exact), and by name: Ka = Kd = 0 and a black
 * colour give RGB 0; Kd = 0 gives round(Ka colour) under every light; Ka = 0
 * gives RGB 0 at level 0 (every back face, one-sided); alpha is the
 * material's, whatever the shading (also on zero gradients).  trad_fixed and
 * trad_float on the Q15 / float code directions: KaC = Ka colour is exact
 * (Q23; float), KdC = 0 when Kd = 0, so the same named words come out
 * exactly.  Bound: exact, 0 words differing. */
static void hard_extreme_materials_shade_exactly_on_every_kernel(void **state)
{
    (void)state;
    size_t mb;
    uint32_t *mt = fx_material_table(fx_hard_materials, FX_NHM, &mb);
    fx_shaders s;
    fx_shaders_init(&s, NULL, mt, mb, FX_NHM, VSH_ONE_SIDED);
    uint32_t *vox = tu_alloc(NV * 4u), *out = tu_alloc(NV * 4u);
    vsh_q14 *nl = tu_alloc(NV * 2u);
    for (uint32_t c = 0; c < NV; c++) vox[c] = vsh_voxel_pack((c ^ (c >> 8)) & 7u, c % 53u == 0 ? 0u : 77u, c >> 8, c & 0xFFu);
    vsh_light lights[64];
    unsigned nlights = fx_lights(lights, 64, 4, 0x6D617465u);
    tu_tally t;
    tu_tally_init(&t, "extreme materials: exact words on 8 kernels");
    tu_worst wd;
    tu_worst_init(&wd, "|channel - formula channel| at the kernel's level");
    unsigned long long words = 0;
    for (int sides = 0; sides < 2; sides++) {
        fx_shaders_rebind(&s, mt, mb, FX_NHM, (vsh_sides)sides);
        for (unsigned li = 0; li < nlights; li++) {
            fx_shaders_set_light(&s, lights[li]);
            for (unsigned k = 0; k < FX_NSH; k++) {
                assert_int_equal(vsh_shade(&s.sh[k], vox, out, NV), VSH_OK);
                assert_int_equal(vsh_shade_nl(&s.sh[k], vox, nl, NV), VSH_OK);
                for (uint32_t c = 0; c < NV; c++) {
                    uint32_t m = vsh_voxel_material(vox[c]), level = fx_level(nl[c]), w = out[c];
                    uint32_t want = fx_material_word(&fx_hard_materials[m], level);
                    double d = 0.0;
                    for (int ch = 0; ch < 4; ch++) d = fmax(d, fabs((double)((w >> (8 * ch)) & 0xFFu) - ((want >> (8 * ch)) & 0xFFu)));
                    tu_worst_add(&wd, d, "%s material %u level %u", fx_shader_names[k], m, level);
                    int named = 1;
                    if (m == 2 || m == 5) named = (w & 0xFFFFFFu) == 0;
                    if (m == 1) named = w == fx_material_word(&fx_hard_materials[1], 0);
                    if (m == 0 && level == 0) named = (w & 0xFFFFFFu) == 0;
                    TU_CHECK(&t, w == want && named && (w >> 24) == fx_hard_materials[m].a,
                             "%s %s light(%u,%u) voxel 0x%08x: 0x%08x want 0x%08x (level %u)", fx_shader_names[k],
                             sides ? "two" : "one", lights[li].phi, lights[li].theta, vox[c], w, want, level);
                }
                words += NV;
            }
        }
    }
    /* trad kernels */
    const double *dirs = or_dir_table();
    vsh_trad_voxel *qv = tu_alloc(NV * sizeof *qv);
    vsh_float_voxel *fv = tu_alloc(NV * sizeof *fv);
    for (uint32_t c = 0; c < NV; c++) {
        int zero = c % 53u == 0;
        for (int a = 0; a < 3; a++) {
            qv[c].n[a] = zero ? 0 : (vsh_q15)floor(dirs[c * 3u + a] * 32767.0 + 0.5);
            fv[c].n[a] = zero ? 0.0f : (float)dirs[c * 3u + a];
        }
        qv[c].material = fv[c].material = (uint8_t)((c ^ (c >> 8)) & 7u);
        qv[c].magnitude = fv[c].magnitude = zero ? 0 : 77;
    }
    size_t tb = fx_trad_materials_size(FX_NHM), fb = fx_trad_float_materials_size(FX_NHM);
    vsh_trad_material *tm = tu_alloc(tb);
    vsh_trad_float_material *fm = tu_alloc(fb);
    assert_int_equal(vsh_trad_materials_build(fx_hard_materials, FX_NHM, tm, tb), VSH_OK);
    assert_int_equal(vsh_trad_float_materials_build(fx_hard_materials, FX_NHM, fm, fb), VSH_OK);
    uint32_t *of = tu_alloc(NV * 4u);
    vsh_q14 *nq = tu_alloc(NV * 2u);
    float *nf = tu_alloc(NV * sizeof *nf);
    for (int sides = 0; sides < 2; sides++)
        for (unsigned li = 0; li < nlights; li++) {
            vsh_trad_shader ts;
            vsh_trad_float_shader fs;
            int16_t lq[3];
            assert_int_equal(vsh_light_vector_q14(&lights[li], lq), VSH_OK);
            assert_int_equal(vsh_trad_shader_init(&ts, &lights[li], (vsh_sides)sides, tm, tb, FX_NHM), VSH_OK);
            assert_int_equal(vsh_trad_float_shader_init(&fs, &lights[li], (vsh_sides)sides, fm, fb, FX_NHM), VSH_OK);
            assert_int_equal(vsh_shade_trad_fixed(&ts, qv, out, NV), VSH_OK);
            assert_int_equal(vsh_shade_trad_float(&fs, fv, of, NV), VSH_OK);
            assert_int_equal(vsh_shade_nl_trad_fixed(&ts, qv, nq, NV), VSH_OK);
            assert_int_equal(vsh_shade_nl_trad_float(&fs, fv, nf, NV), VSH_OK);
            for (uint32_t c = 0; c < NV; c++) {
                uint32_t m = qv[c].material;
                /* trad.h's dot product, Q15 n . Q1.14 l: at or below 0 one-sided (or 0) the kernel's N.L is 0 */
                int64_t d = (int64_t)qv[c].n[0] * lq[0] + (int64_t)qv[c].n[1] * lq[1] + (int64_t)qv[c].n[2] * lq[2];
                for (int kk = 0; kk < 2; kk++) {
                    uint32_t w = kk ? of[c] : out[c];
                    int dark = kk ? nf[c] == 0.0f : (d == 0 || (d < 0 && sides == VSH_ONE_SIDED));
                    int named = 1;
                    if (m == 2 || m == 5) named = (w & 0xFFFFFFu) == 0;
                    if (m == 1 || dark) named = named && w == fx_material_word(&fx_hard_materials[m], 0);
                    TU_CHECK(&t, named && (w >> 24) == fx_hard_materials[m].a, "%s %s light(%u,%u) normal %u material %u: 0x%08x",
                             kk ? "trad_float" : "trad_fixed", sides ? "two" : "one", lights[li].phi, lights[li].theta, c,
                             m, w);
                }
            }
            words += 2u * NV;
        }
    printf("  %llu words shaded with the eight extreme materials\n", words);
    tu_worst_bound_print(&wd, 0.0, "levels of 8 bits");
    tu_tally_done(&t);
    fx_shaders_free(&s);
    free(mt);
    free(vox);
    free(out);
    free(nl);
    free(qv);
    free(fv);
    free(tm);
    free(fm);
    free(of);
    free(nq);
    free(nf);
}

/* ---- 10. random property test ---------------------------------------------- */

/* 10,000,128 random (normal, light) pairs - 39,063 random lights with 256
 * random normal codes each - on the three table kernels: the signed N.L within
 * B of 2^14 N.L of the code directions (B: fixture.c), the three kernels'
 * bits identical, and the kernel's RGBA the material word at the level of
 * that N.L; then the LUT of each layout for 48 more random lights, every
 * code. */
static void hard_random_pairs_stay_within_the_derived_table_bound(void **state)
{
    (void)state;
    const double B = fx_table_nl_bound();
    size_t mb;
    uint32_t *mt = fx_material_table(fx_hard_materials, FX_NHM, &mb);
    fx_shaders s;
    fx_shaders_init(&s, NULL, mt, mb, FX_NHM, VSH_TWO_SIDED);
    tu_rng r;
    tu_seed(&r, 0x72616E64u);
    tu_tally t;
    tu_tally_init(&t, "random pairs: |N.L - exact| <= B");
    tu_worst w;
    tu_worst_init(&w, "|N.L - exact|, 10^7 random pairs");
    double sum2 = 0.0;
    unsigned long long pairs = 0, not_nearest = 0;
    uint32_t vox[256], out[256];
    for (unsigned batch = 0; batch < 39063u; batch++) {
        vsh_light L = fx_light(tu_below(&r, 256), tu_below(&r, 256));
        const double *ld = dir((uint32_t)L.phi << 8 | L.theta);
        for (unsigned k = 0; k < 3; k++) assert_int_equal(vsh_shader_set_light(&s.sh[k], L), VSH_OK);
        for (unsigned i = 0; i < 256; i++) vox[i] = (uint32_t)tu_next(&r) | 0x00010000u;
        unsigned ks = batch % 3u;
        assert_int_equal(vsh_shade(&s.sh[ks], vox, out, 256), VSH_OK);
        for (unsigned i = 0; i < 256; i++) {
            uint32_t c = vox[i] & 0xFFFFu;
            vsh_q14 v = vsh_shader_code_nl(&s.sh[0], c);
            double ex = 16384.0 * or_dot3(dir(c), ld), e = fabs((double)v - ex);
            sum2 += e * e;
            not_nearest += e > 0.5;
            tu_worst_add(&w, e, "light(%u,%u) code(%u,%u) N.L %d exact %.4f", L.phi, L.theta, c >> 8, c & 0xFFu, v, ex);
            TU_CHECK(&t, e <= B, "light(%u,%u) code(%u,%u): %d exact %.4f", L.phi, L.theta, c >> 8, c & 0xFFu, v, ex);
            TU_CHECK(&t, vsh_shader_code_nl(&s.sh[1], c) == v && vsh_shader_code_nl(&s.sh[2], c) == v,
                     "light(%u,%u) code %u: the table kernels differ", L.phi, L.theta, c);
            uint32_t word = mt[(vsh_voxel_material(vox[i]) & 7u) * VSH_MATERIAL_ROW_WORDS + fx_level(v < 0 ? -v : v)];
            TU_CHECK(&t, out[i] == word, "%s light(%u,%u) voxel 0x%08x: 0x%08x want 0x%08x", fx_shader_names[ks], L.phi,
                     L.theta, vox[i], out[i], word);
            pairs++;
        }
    }
    for (unsigned li = 0; li < 48u; li++) {
        vsh_light L = fx_light(tu_below(&r, 256), tu_below(&r, 256));
        const double *ld = dir((uint32_t)L.phi << 8 | L.theta);
        for (unsigned k = 3; k < FX_NSH; k++) assert_int_equal(vsh_shader_set_light(&s.sh[k], L), VSH_OK);
        for (uint32_t c = 0; c < NV; c++) {
            double ex = 16384.0 * or_dot3(dir(c), ld);
            for (unsigned k = 3; k < FX_NSH; k++) {
                double e = fabs((double)s.lut[k - 3][c] - ex);
                tu_worst_add(&w, e, "%s light(%u,%u) code(%u,%u)", fx_shader_names[k], L.phi, L.theta, c >> 8, c & 0xFFu);
                TU_CHECK(&t, e <= B, "%s light(%u,%u) code(%u,%u): %d exact %.4f", fx_shader_names[k], L.phi, L.theta,
                         c >> 8, c & 0xFFu, s.lut[k - 3][c], ex);
            }
        }
    }
    printf("  %llu random pairs on 3 table kernels + 48 lights x 65536 codes on 3 LUTs; rms %.4f LSB, %.3f%% not the"
           " nearest integer\n",
           pairs, sqrt(sum2 / (double)pairs), 100.0 * (double)not_nearest / (double)pairs);
    tu_worst_bound_print(&w, B, "LSB Q1.14");
    tu_tally_done(&t);
    fx_shaders_free(&s);
    free(mt);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(hard_nl_sum_is_clamped_in_32_bits_never_wrapped_in_16),
        cmocka_unit_test(hard_material_above_one_clamps_and_colour_255_with_ka_plus_kd_one_stays_255),
        cmocka_unit_test(hard_largest_16bit_gradient_saturates_the_magnitude_without_overflow),
        cmocka_unit_test(hard_extreme_materials_shade_exactly_on_every_kernel),
        cmocka_unit_test(hard_random_pairs_stay_within_the_derived_table_bound),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
