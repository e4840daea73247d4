/* test_hardcases.c - hard cases: zero gradients, tiny gradients, degenerate and overflowing shapes.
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
 * The integer-only paths are also built with the equivalent of -ftrapv:
 * `make SAN=1 test` compiles the library and these tests with
 * -fsanitize=address,undefined -fno-sanitize-recover=all, so a signed
 * overflow, an out-of-range shift or a read outside a buffer aborts the test
 * instead of passing silently.  Every table, LUT, material table, volume and
 * output here is its own exactly-sized malloc'd block, so AddressSanitizer
 * sees a read even one element past it.
 */
#include "support/testutil.h"

#include <fenv.h>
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

/* ---- 1. zero gradient --------------------------------------------------- */

typedef struct zero_vol {
    vsh_scalar type;
    uint32_t n[3];
    int32_t base, centre;
} zero_vol;

/* Constant volumes at each type's extremes, and spikes: a voxel whose six
 * neighbours are all equal has zero central differences, whatever its own
 * value, so it is a zero gradient inside a non-flat volume. */
static const zero_vol zero_vols[] = {
    {VSH_SCALAR_U8, {4, 3, 5}, 0, 0},          {VSH_SCALAR_U8, {4, 3, 5}, 255, 255},
    {VSH_SCALAR_S8, {4, 3, 5}, -128, -128},    {VSH_SCALAR_S8, {4, 3, 5}, 127, 127},
    {VSH_SCALAR_U16, {4, 3, 5}, 0, 0},         {VSH_SCALAR_U16, {4, 3, 5}, 65535, 65535},
    {VSH_SCALAR_S16, {4, 3, 5}, -32768, -32768}, {VSH_SCALAR_S16, {4, 3, 5}, 32767, 32767},
    {VSH_SCALAR_U16, {5, 5, 5}, 1000, 65535},  {VSH_SCALAR_S8, {5, 5, 5}, 127, -128},
    {VSH_SCALAR_U8, {1, 1, 1}, 9, 9},          {VSH_SCALAR_S16, {1, 6, 1}, -7, -7},
};
#define N_ZERO_VOLS (sizeof zero_vols / sizeof zero_vols[0])

typedef struct zero_set {
    uint32_t *words;
    vsh_trad_voxel *q15;
    vsh_float_voxel *flt;
    size_t n;
} zero_set;

/* Normalizes every zero_vols volume with both encoders and both trad voxel
 * builders, checks the zero-gradient voxels' fields, and collects them. */
static void collect_zero_gradients(tu_tally *t, zero_set *z)
{
    size_t cap = 0;
    for (unsigned vi = 0; vi < N_ZERO_VOLS; vi++) cap += (size_t)zero_vols[vi].n[0] * zero_vols[vi].n[1] * zero_vols[vi].n[2];
    cap += 256u;
    z->words = tu_alloc(cap * 4u);
    z->q15 = tu_alloc(cap * sizeof *z->q15);
    z->flt = tu_alloc(cap * sizeof *z->flt);
    z->n = 0;
    for (unsigned vi = 0; vi < N_ZERO_VOLS; vi++) {
        const zero_vol *zv = &zero_vols[vi];
        size_t n = (size_t)zv->n[0] * zv->n[1] * zv->n[2];
        int32_t *f = tu_alloc(n * sizeof *f);
        for (size_t i = 0; i < n; i++) f[i] = zv->base;
        f[((size_t)(zv->n[2] / 2) * zv->n[1] + zv->n[1] / 2) * zv->n[0] + zv->n[0] / 2] = zv->centre;
        vsh_volume v;
        void *data = fx_volume(zv->type, zv->n[0], zv->n[1], zv->n[2], f, &v);
        uint8_t *map = fx_classify_map(zv->type, fx_classify_shift256(zv->type), NULL);
        vsh_normalize_params p = {map, fx_classify_shift256(zv->type), {3, 1, 16}, 2};
        uint32_t *wi = tu_alloc(n * 4u), *wf = tu_alloc(n * 4u);
        vsh_trad_voxel *q = tu_alloc(n * sizeof *q);
        vsh_float_voxel *fl = tu_alloc(n * sizeof *fl);
        assert_int_equal(vsh_normalize(&v, &p, wi, n), VSH_OK);
        assert_int_equal(vsh_normalize_float(&v, &p, wf, n), VSH_OK);
        assert_int_equal(vsh_trad_voxels_q15(&v, &p, q, n), VSH_OK);
        assert_int_equal(vsh_trad_voxels_float(&v, &p, fl, n), VSH_OK);
        const uint32_t w[3] = {3, 1, 16};
        for (uint32_t zz = 0; zz < zv->n[2]; zz++)
            for (uint32_t y = 0; y < zv->n[1]; y++)
                for (uint32_t x = 0; x < zv->n[0]; x++) {
                    size_t i = ((size_t)zz * zv->n[1] + y) * zv->n[0] + x;
                    int64_t g[3];
                    or_gradient(f, zv->n, w, x, y, zz, g);
                    int zero = g[0] == 0 && g[1] == 0 && g[2] == 0;
                    uint32_t cls = map[(uint32_t)(f[i] - fx_type_min(zv->type)) >> fx_classify_shift256(zv->type)];
                    TU_CHECK(t, vsh_voxel_material(wi[i]) == cls, "volume %u voxel %zu: material %u want %u", vi, i,
                             vsh_voxel_material(wi[i]), cls);
                    TU_CHECK(t, (vsh_voxel_magnitude(wi[i]) == 0) == zero && (vsh_voxel_magnitude(wf[i]) == 0) == zero,
                             "volume %u voxel %zu g=(%lld,%lld,%lld): int 0x%08x float 0x%08x", vi, i, (long long)g[0],
                             (long long)g[1], (long long)g[2], wi[i], wf[i]);
                    if (!zero) continue;
                    TU_CHECK(t, (wi[i] & 0x00FFFFFFu) == 0 && wf[i] == wi[i],
                             "volume %u voxel %zu zero gradient: int 0x%08x float 0x%08x, want magnitude, phi, theta 0", vi,
                             i, wi[i], wf[i]);
                    TU_CHECK(t, q[i].n[0] == 0 && q[i].n[1] == 0 && q[i].n[2] == 0 && q[i].magnitude == 0,
                             "volume %u voxel %zu: q15 normal (%d,%d,%d) magnitude %u", vi, i, q[i].n[0], q[i].n[1],
                             q[i].n[2], q[i].magnitude);
                    TU_CHECK(t, fl[i].n[0] == 0.0f && fl[i].n[1] == 0.0f && fl[i].n[2] == 0.0f && fl[i].magnitude == 0,
                             "volume %u voxel %zu: float normal (%g,%g,%g)", vi, i, (double)fl[i].n[0],
                             (double)fl[i].n[1], (double)fl[i].n[2]);
                    z->words[z->n] = wi[i];
                    z->q15[z->n] = q[i];
                    z->flt[z->n] = fl[i];
                    z->n++;
                }
        free(f);
        free(data);
        free(map);
        free(wi);
        free(wf);
        free(q);
        free(fl);
    }
    /* shade.h: the magnitude code alone decides - any phi and theta with
     * magnitude 0 is shaded ambient only */
    for (uint32_t i = 0; i < 256u; i++) {
        z->words[z->n] = vsh_voxel_pack(i, 0, i, (i * 37u) & 0xFFu);
        memset(&z->q15[z->n], 0, sizeof z->q15[z->n]);
        memset(&z->flt[z->n], 0, sizeof z->flt[z->n]);
        z->q15[z->n].material = z->flt[z->n].material = (uint8_t)i;
        z->n++;
    }
}

static void free_zero_set(zero_set *z)
{
    free(z->words);
    free(z->q15);
    free(z->flt);
}

/* voxel.h: a zero gradient is magnitude 0, phi 0, theta 0, and every kernel
 * shades it with N.L = 0, i.e. ambient only.  Checked for both encoders and
 * both trad voxel builders on constant volumes at each type's extremes and
 * on spikes; then every zero-gradient word (and magnitude-0 words with any
 * phi and theta) is shaded by all eight kernels - paper768, paper128,
 * quarter, the LUT from each layout, trad_fixed, trad_float - under 44
 * lights, both sides, with the hard materials.  The bound is exact: N.L 0
 * and the RGBA word round(Ka colour) of the material (level 0), the same
 * bits from every kernel (trad: Ka colour is exact in Q23 and in float, and
 * both round half up, as the material table does). */
static void hard_zero_gradient_is_ambient_only_on_every_kernel(void **state)
{
    (void)state;
    tu_tally t;
    tu_tally_init(&t, "zero gradient: codes 0/0/0, N.L 0, ambient on 8 kernels");
    zero_set z;
    collect_zero_gradients(&t, &z);
    size_t mb;
    uint32_t *mt = fx_material_table(fx_hard_materials, FX_NHM, &mb);
    uint32_t amb[FX_NHM];
    for (unsigned m = 0; m < FX_NHM; m++) amb[m] = fx_material_word(&fx_hard_materials[m], 0);
    size_t tb = fx_trad_materials_size(FX_NHM), fb = fx_trad_float_materials_size(FX_NHM);
    vsh_trad_material *tm = tu_alloc(tb);
    vsh_trad_float_material *fm = tu_alloc(fb);
    assert_int_equal(vsh_trad_materials_build(fx_hard_materials, FX_NHM, tm, tb), VSH_OK);
    assert_int_equal(vsh_trad_float_materials_build(fx_hard_materials, FX_NHM, fm, fb), VSH_OK);
    fx_shaders s;
    fx_shaders_init(&s, NULL, mt, mb, FX_NHM, VSH_ONE_SIDED);
    uint32_t *out = tu_alloc(z.n * 4u);
    vsh_q14 *nl = tu_alloc(z.n * 2u);
    float *nlf = tu_alloc(z.n * sizeof *nlf);
    vsh_light lights[64];
    unsigned nlights = fx_lights(lights, 64, 8, 0x7A65726Fu);
    tu_worst wn;
    tu_worst_init(&wn, "|N.L| of zero-gradient voxels, 8 kernels");
    unsigned long long words = 0;
    for (int sides = 0; sides < 2; sides++) {
        fx_shaders_rebind(&s, mt, mb, FX_NHM, (vsh_sides)sides);
        for (unsigned li = 0; li < nlights; li++) {
            fx_shaders_set_light(&s, lights[li]);
            for (unsigned k = 0; k < FX_NSH; k++) {
                assert_int_equal(vsh_shade(&s.sh[k], z.words, out, z.n), VSH_OK);
                assert_int_equal(vsh_shade_nl(&s.sh[k], z.words, nl, z.n), VSH_OK);
                for (size_t i = 0; i < z.n; i++) {
                    tu_worst_add(&wn, fabs((double)nl[i]), "%s voxel 0x%08x", fx_shader_names[k], z.words[i]);
                    TU_CHECK(&t, nl[i] == 0 && out[i] == amb[vsh_voxel_material(z.words[i]) & 7u],
                             "%s %s light(%u,%u) voxel 0x%08x: nl %d rgba 0x%08x, ambient 0x%08x", fx_shader_names[k],
                             sides ? "two" : "one", lights[li].phi, lights[li].theta, z.words[i], nl[i], out[i],
                             amb[vsh_voxel_material(z.words[i]) & 7u]);
                }
                words += z.n;
            }
            vsh_trad_shader ts;
            assert_int_equal(vsh_trad_shader_init(&ts, &lights[li], (vsh_sides)sides, tm, tb, FX_NHM), VSH_OK);
            assert_int_equal(vsh_shade_trad_fixed(&ts, z.q15, out, z.n), VSH_OK);
            assert_int_equal(vsh_shade_nl_trad_fixed(&ts, z.q15, nl, z.n), VSH_OK);
            for (size_t i = 0; i < z.n; i++) {
                tu_worst_add(&wn, fabs((double)nl[i]), "trad_fixed material %u", z.q15[i].material);
                TU_CHECK(&t, nl[i] == 0 && out[i] == amb[z.q15[i].material & 7u],
                         "trad_fixed light(%u,%u) material %u: nl %d rgba 0x%08x, ambient 0x%08x", lights[li].phi,
                         lights[li].theta, z.q15[i].material, nl[i], out[i], amb[z.q15[i].material & 7u]);
            }
            vsh_trad_float_shader fs;
            assert_int_equal(vsh_trad_float_shader_init(&fs, &lights[li], (vsh_sides)sides, fm, fb, FX_NHM), VSH_OK);
            assert_int_equal(vsh_shade_trad_float(&fs, z.flt, out, z.n), VSH_OK);
            assert_int_equal(vsh_shade_nl_trad_float(&fs, z.flt, nlf, z.n), VSH_OK);
            for (size_t i = 0; i < z.n; i++) {
                tu_worst_add(&wn, fabs((double)nlf[i]) * 16384.0, "trad_float material %u", z.flt[i].material);
                TU_CHECK(&t, nlf[i] == 0.0f && out[i] == amb[z.flt[i].material & 7u],
                         "trad_float light(%u,%u) material %u: nl %g rgba 0x%08x, ambient 0x%08x", lights[li].phi,
                         lights[li].theta, z.flt[i].material, (double)nlf[i], out[i], amb[z.flt[i].material & 7u]);
            }
            words += 2u * z.n;
        }
    }
    printf("  %zu zero-gradient words x %u lights x 2 sides: %llu shaded words\n", z.n, nlights, words);
    tu_worst_bound_print(&wn, 0.0, "LSB Q1.14");
    tu_tally_done(&t);
    fx_shaders_free(&s);
    free_zero_set(&z);
    free(mt);
    free(tm);
    free(fm);
    free(out);
    free(nl);
    free(nlf);
}

/* The float path never forms an undefined angle: the float encoder takes the
 * zero gradient before any atan2 (host.h), the float normal of a zero
 * gradient is (0, 0, 0) with no 0/0, and N.L is a finite value in [0, 1].
 * Checked with the floating-point exception flags (FE_INVALID for 0/0,
 * atan2 or acos out of domain; FE_DIVBYZERO; FE_OVERFLOW) raised by the whole
 * float path on the zero-gradient volumes, and with isnan/isfinite on every
 * output; every normal component and N.L lies in [-1, 1], where acos and
 * asin would be defined.  The flag check is shown to be live first: 0/0
 * must raise FE_INVALID here. */
static void hard_zero_gradient_float_path_raises_no_invalid_and_gives_no_nan(void **state)
{
    (void)state;
    tu_tally t;
    tu_tally_init(&t, "zero gradient, float path: no FE_INVALID/DIVBYZERO/OVERFLOW, no NaN");
    volatile double zero = 0.0;
    feclearexcept(FE_ALL_EXCEPT);
    volatile double nan_probe = zero / zero;
    TU_CHECK(&t, fetestexcept(FE_INVALID) != 0 && isnan(nan_probe), "the FE_INVALID probe is not live");
    feclearexcept(FE_ALL_EXCEPT);

    size_t fb = fx_trad_float_materials_size(FX_NHM);
    vsh_trad_float_material *fm = tu_alloc(fb);
    assert_int_equal(vsh_trad_float_materials_build(fx_hard_materials, FX_NHM, fm, fb), VSH_OK);
    vsh_light lights[64];
    unsigned nlights = fx_lights(lights, 64, 8, 0x666E616Eu);
    unsigned long long outputs = 0;
    for (unsigned vi = 0; vi < N_ZERO_VOLS; vi++) {
        const zero_vol *zv = &zero_vols[vi];
        size_t n = (size_t)zv->n[0] * zv->n[1] * zv->n[2];
        int32_t *f = tu_alloc(n * sizeof *f);
        for (size_t i = 0; i < n; i++) f[i] = zv->base;
        f[((size_t)(zv->n[2] / 2) * zv->n[1] + zv->n[1] / 2) * zv->n[0] + zv->n[0] / 2] = zv->centre;
        vsh_volume v;
        void *data = fx_volume(zv->type, zv->n[0], zv->n[1], zv->n[2], f, &v);
        uint8_t *map = fx_classify_map(zv->type, fx_classify_shift256(zv->type), NULL);
        vsh_normalize_params p = {map, fx_classify_shift256(zv->type), {3, 1, 16}, 2};
        uint32_t *wf = tu_alloc(n * 4u), *rgba = tu_alloc(n * 4u);
        vsh_float_voxel *fl = tu_alloc(n * sizeof *fl);
        float *nl = tu_alloc(n * sizeof *nl);
        feclearexcept(FE_ALL_EXCEPT);
        assert_int_equal(vsh_normalize_float(&v, &p, wf, n), VSH_OK);
        assert_int_equal(vsh_trad_voxels_float(&v, &p, fl, n), VSH_OK);
        for (unsigned li = 0; li < nlights; li++) {
            for (int sides = 0; sides < 2; sides++) {
                vsh_trad_float_shader fs;
                assert_int_equal(vsh_trad_float_shader_init(&fs, &lights[li], (vsh_sides)sides, fm, fb, FX_NHM), VSH_OK);
                assert_int_equal(vsh_shade_trad_float(&fs, fl, rgba, n), VSH_OK);
                assert_int_equal(vsh_shade_nl_trad_float(&fs, fl, nl, n), VSH_OK);
                for (size_t i = 0; i < n; i++)
                    TU_CHECK(&t, isfinite(nl[i]) && nl[i] >= 0.0f && nl[i] <= 1.0f, "volume %u voxel %zu: N.L %g", vi,
                             i, (double)nl[i]);
                outputs += n;
            }
        }
        for (uint32_t sh = 0; sh <= VSH_MAG_SHIFT_MAX; sh++) {
            int32_t g0[3] = {0, 0, 0};
            uint32_t m = 9, ph = 9, th = 9;
            assert_int_equal(vsh_encode_gradient_float(g0, sh, &m, &ph, &th), VSH_OK);
            TU_CHECK(&t, m == 0 && ph == 0 && th == 0, "float encoder, zero gradient, shift %u: (%u,%u,%u)", sh, m, ph, th);
        }
        int raised = fetestexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW);
        TU_CHECK(&t, raised == 0, "volume %u: float path raised%s%s%s", vi, raised & FE_INVALID ? " FE_INVALID" : "",
                 raised & FE_DIVBYZERO ? " FE_DIVBYZERO" : "", raised & FE_OVERFLOW ? " FE_OVERFLOW" : "");
        for (size_t i = 0; i < n; i++)
            for (int a = 0; a < 3; a++)
                TU_CHECK(&t, !isnan(fl[i].n[a]) && fl[i].n[a] >= -1.0f && fl[i].n[a] <= 1.0f,
                         "volume %u voxel %zu: normal component %d = %g", vi, i, a, (double)fl[i].n[a]);
        outputs += 3u * n;
        free(f);
        free(data);
        free(map);
        free(wf);
        free(rgba);
        free(fl);
        free(nl);
    }
    printf("  %llu float outputs checked\n", outputs);
    tu_worst wf;
    tu_worst_init(&wf, "FP exceptions raised + NaN or out-of-range outputs");
    tu_worst_add(&wf, (double)t.fails, "%u volumes, %u lights, both sides", (unsigned)N_ZERO_VOLS, nlights);
    tu_worst_bound_print(&wf, 0.0, "");
    tu_tally_done(&t);
    free(fm);
}

/* ---- 2. tiny gradients -------------------------------------------------- */

typedef struct code_diff {
    uint32_t mag, phi, theta;
} code_diff;

static void note_diff(code_diff *d, uint32_t mi, uint32_t pi, uint32_t ti, uint32_t mf, uint32_t pf, uint32_t tf)
{
    uint32_t dm = or_phi_diff(mi, mf), dp = or_phi_diff(pi, pf), dt = or_theta_diff(ti, tf);
    if (dm > d->mag) d->mag = dm;
    if (dp > d->phi) d->phi = dp;
    if (dt > d->theta) d->theta = dt;
}

/* Gradients of one or a few LSB: normalize.h promises that the integer
 * encoder agrees with the float one to one code, and that a non-zero
 * gradient is never given the zero magnitude code.  Part A, every gradient
 * with components in [-3, 3] and shifts 0, 1, 24: both encoders against each
 * other (bound: one code, theta circular), against the exact nearest code
 * (or_encode_int; the integer one within TAU of a boundary, the float one
 * within FLOAT_TAU), and deterministic - the same codes on a second call and
 * for 2^k g (the encoder brings every gradient to one scale by exact shifts,
 * so doubling cannot move a direction code).  Part B, volumes of one-LSB
 * noise, every type, three weightings: each int word is exactly the
 * encoding of the reference gradient, repeated and slab-by-slab runs give the
 * same bits, and int vs float differ by at most one code per field with the
 * zero rule identical.  Part C, a one-LSB step along each axis: the exact
 * axis codes from both encoders. */
static void hard_tiny_gradients_code_deterministically_and_int_float_agree_within_one_code(void **state)
{
    (void)state;
    tu_tally t;
    tu_tally_init(&t, "tiny gradients: deterministic codes, int ~ float to one code");
    code_diff enc = {0, 0, 0}, vol = {0, 0, 0};
    tu_worst wm;
    tu_worst_init(&wm, "int encoder's margin where it differs from exact");
    static const uint32_t shifts[3] = {0, 1, 24};
    long encodes = 0;
    for (int a = -3; a <= 3; a++)
        for (int b = -3; b <= 3; b++)
            for (int c = -3; c <= 3; c++) {
                if (a == 0 && b == 0 && c == 0) continue;
                for (unsigned si = 0; si < 3; si++) {
                    int32_t g[3] = {a, b, c};
                    uint32_t mi, pi, ti, mf, pf, tf, m2, p2, t2;
                    assert_int_equal(vsh_encode_gradient(g, shifts[si], &mi, &pi, &ti), VSH_OK);
                    assert_int_equal(vsh_encode_gradient_float(g, shifts[si], &mf, &pf, &tf), VSH_OK);
                    assert_int_equal(vsh_encode_gradient(g, shifts[si], &m2, &p2, &t2), VSH_OK);
                    encodes++;
                    TU_CHECK(&t, mi == m2 && pi == p2 && ti == t2, "g=(%d,%d,%d): second call differs", a, b, c);
                    TU_CHECK(&t, mi >= 1 && mf >= 1, "g=(%d,%d,%d) shift %u: magnitude %u / %u (0 is the zero code)", a,
                             b, c, shifts[si], mi, mf);
                    note_diff(&enc, mi, pi, ti, mf, pf, tf);
                    TU_CHECK(&t, or_phi_diff(mi, mf) <= 1 && or_phi_diff(pi, pf) <= 1 && or_theta_diff(ti, tf) <= 1,
                             "g=(%d,%d,%d) shift %u: int (%u,%u,%u) float (%u,%u,%u)", a, b, c, shifts[si], mi, pi, ti,
                             mf, pf, tf);
                    or_code ex;
                    or_encode_int(a, b, c, &ex);
                    TU_CHECK(&t, pf == ex.phi || ex.phi_margin <= FLOAT_TAU, "g=(%d,%d,%d): float phi %u exact %u", a, b,
                             c, pf, ex.phi);
                    TU_CHECK(&t, ex.theta_free || tf == ex.theta || ex.theta_margin <= FLOAT_TAU,
                             "g=(%d,%d,%d): float theta %u exact %u", a, b, c, tf, ex.theta);
                    double margin = 0.0;
                    if (pi != ex.phi) margin = ex.phi_margin;
                    if (!ex.theta_free && ti != ex.theta && ex.theta_margin > margin) margin = ex.theta_margin;
                    if (margin > 0.0) tu_worst_add(&wm, margin, "g=(%d,%d,%d) int (%u,%u)", a, b, c, pi, ti);
                    TU_CHECK(&t, margin <= TAU, "g=(%d,%d,%d): int (%u,%u) exact (%u,%u), margin %.3g", a, b, c, pi, ti,
                             ex.phi, ex.theta, margin);
                    uint32_t alt, mx = or_magnitude_code(g, shifts[si], &alt);
                    TU_CHECK(&t, (mi == mx || mi == alt) && (mf == mx || mf == alt),
                             "g=(%d,%d,%d) shift %u: magnitude int %u float %u exact %u", a, b, c, shifts[si], mi, mf, mx);
                    if (si != 0) continue;
                    for (int k = 1; k <= 22; k++) {
                        int32_t h[3] = {a * (1 << k), b * (1 << k), c * (1 << k)};
                        uint32_t mh, ph, th;
                        assert_int_equal(vsh_encode_gradient(h, 0, &mh, &ph, &th), VSH_OK);
                        TU_CHECK(&t, ph == pi && th == ti, "g=(%d,%d,%d) x 2^%d: codes (%u,%u), g itself (%u,%u)", a, b, c,
                                 k, ph, th, pi, ti);
                    }
                }
            }

    /* B: one-LSB noise volumes */
    static const vsh_scalar types[4] = {VSH_SCALAR_U8, VSH_SCALAR_S8, VSH_SCALAR_U16, VSH_SCALAR_S16};
    static const int32_t bases[4] = {77, -1, 40000, -1};
    static const uint8_t weights[3][3] = {{1, 1, 1}, {2, 2, 1}, {16, 16, 16}};
    static const uint8_t mshift[3] = {0, 3, 24};
    const uint32_t n3[3] = {9, 7, 5};
    const size_t n = 9u * 7u * 5u;
    tu_rng r;
    tu_seed(&r, 0x74696E79u);
    long voxels = 0, same = 0, zeros = 0;
    for (unsigned ti = 0; ti < 4; ti++) {
        for (unsigned wi = 0; wi < 3; wi++) {
            int32_t *f = tu_alloc(n * sizeof *f);
            for (size_t i = 0; i < n; i++) f[i] = bases[ti] + (int32_t)tu_below(&r, 2);
            vsh_volume v;
            void *data = fx_volume(types[ti], n3[0], n3[1], n3[2], f, &v);
            uint8_t *map = fx_classify_map(types[ti], fx_classify_shift256(types[ti]), NULL);
            vsh_normalize_params p = {map, fx_classify_shift256(types[ti]), {(uint16_t)(weights[wi][0] * VSH_WEIGHT_ONE), (uint16_t)(weights[wi][1] * VSH_WEIGHT_ONE),
                                       (uint16_t)(weights[wi][2] * VSH_WEIGHT_ONE)},
                                      mshift[wi]};
            uint32_t *w1 = tu_alloc(n * 4u), *w2 = tu_alloc(n * 4u), *ws = tu_alloc(n * 4u), *wf = tu_alloc(n * 4u);
            assert_int_equal(vsh_normalize(&v, &p, w1, n), VSH_OK);
            assert_int_equal(vsh_normalize(&v, &p, w2, n), VSH_OK);
            for (uint32_t z = 0; z < n3[2]; z++)
                assert_int_equal(vsh_normalize_slab(&v, &p, z, z + 1u, ws + (size_t)z * n3[0] * n3[1], n3[0] * n3[1]),
                                 VSH_OK);
            assert_int_equal(vsh_normalize_float(&v, &p, wf, n), VSH_OK);
            TU_CHECK(&t, memcmp(w1, w2, n * 4u) == 0, "type %d weights %u: second normalization differs", types[ti], wi);
            TU_CHECK(&t, memcmp(w1, ws, n * 4u) == 0, "type %d weights %u: slab-by-slab differs", types[ti], wi);
            const uint32_t wt[3] = {p.weight_q8[0], p.weight_q8[1], p.weight_q8[2]};
            for (uint32_t z = 0; z < n3[2]; z++)
                for (uint32_t y = 0; y < n3[1]; y++)
                    for (uint32_t x = 0; x < n3[0]; x++) {
                        size_t i = ((size_t)z * n3[1] + y) * n3[0] + x;
                        int64_t g[3];
                        or_gradient(f, n3, wt, x, y, z, g);
                        int32_t ngq[3] = {(int32_t)-g[0], (int32_t)-g[1], (int32_t)-g[2]}, ng[3];
                        uint32_t m, ph, th, es;
                        assert_int_equal(vsh_gradient_encoder_input(ngq, p.mag_shift, ng, &es), VSH_OK);
                        assert_int_equal(vsh_encode_gradient(ng, es, &m, &ph, &th), VSH_OK);
                        uint32_t want = vsh_voxel_pack(vsh_voxel_material(w1[i]), m, ph, th);
                        TU_CHECK(&t, w1[i] == want, "type %d (%u,%u,%u): word 0x%08x, encoding of -g 0x%08x", types[ti], x,
                                 y, z, w1[i], want);
                        int zero = g[0] == 0 && g[1] == 0 && g[2] == 0;
                        zeros += zero;
                        TU_CHECK(&t, (vsh_voxel_magnitude(w1[i]) == 0) == zero && (vsh_voxel_magnitude(wf[i]) == 0) == zero,
                                 "type %d (%u,%u,%u): zero rule int 0x%08x float 0x%08x", types[ti], x, y, z, w1[i], wf[i]);
                        note_diff(&vol, vsh_voxel_magnitude(w1[i]), vsh_voxel_phi(w1[i]), vsh_voxel_theta(w1[i]),
                                  vsh_voxel_magnitude(wf[i]), vsh_voxel_phi(wf[i]), vsh_voxel_theta(wf[i]));
                        TU_CHECK(&t, vsh_voxel_material(w1[i]) == vsh_voxel_material(wf[i]) &&
                                         or_phi_diff(vsh_voxel_magnitude(w1[i]), vsh_voxel_magnitude(wf[i])) <= 1 &&
                                         or_phi_diff(vsh_voxel_phi(w1[i]), vsh_voxel_phi(wf[i])) <= 1 &&
                                         or_theta_diff(vsh_voxel_theta(w1[i]), vsh_voxel_theta(wf[i])) <= 1,
                                 "type %d (%u,%u,%u): int 0x%08x float 0x%08x", types[ti], x, y, z, w1[i], wf[i]);
                        same += w1[i] == wf[i];
                        voxels++;
                    }
            free(f);
            free(data);
            free(map);
            free(w1);
            free(w2);
            free(ws);
            free(wf);
        }
    }

    /* C: a one-LSB step, f = 1000 + [coordinate >= 3] (or its mirror), seen
     * by the central difference at coordinates 2 and 3: the normal -grad f
     * is exactly along an axis; phi pi/2 is the lower edge of bin 128; +z is
     * theta 1 when code 0 is the zero gradient's (VSH_OPT_ZERO_CODE) */
    static const struct {
        int axis, sign;
        uint32_t phi, theta;
    } steps[6] = {{0, 1, 128, 128}, {0, -1, 128, 0}, {1, 1, 128, 192}, {1, -1, 128, 64}, {2, 1, 255, 0}, {2, -1, 0, VSH_OPT_ZERO_CODE ? 1u : 0u}};
    for (unsigned si = 0; si < 6; si++) {
        int32_t f[216];
        for (uint32_t i = 0; i < 216u; i++) {
            uint32_t c[3] = {i % 6u, (i / 6u) % 6u, i / 36u};
            f[i] = 1000 + (steps[si].sign > 0 ? (c[steps[si].axis] >= 3u) : (c[steps[si].axis] < 3u));
        }
        vsh_volume v;
        void *data = fx_volume(VSH_SCALAR_U16, 6, 6, 6, f, &v);
        uint8_t *map = fx_classify_map(VSH_SCALAR_U16, 8, NULL);
        vsh_normalize_params p = {map, 8, {256, 256, 256}, 0};
        uint32_t wi[216], wf[216];
        assert_int_equal(vsh_normalize(&v, &p, wi, 216), VSH_OK);
        assert_int_equal(vsh_normalize_float(&v, &p, wf, 216), VSH_OK);
        for (uint32_t i = 0; i < 216u; i++) {
            uint32_t c[3] = {i % 6u, (i / 6u) % 6u, i / 36u};
            uint32_t at = c[steps[si].axis];
            int on_step = at == 2u || at == 3u;
            uint32_t want = on_step ? vsh_voxel_pack(vsh_voxel_material(wi[i]), 1, steps[si].phi, steps[si].theta)
                                    : vsh_voxel_pack(vsh_voxel_material(wi[i]), 0, 0, 0);
            TU_CHECK(&t, wi[i] == want && wf[i] == want, "step axis %d sign %d at %u: int 0x%08x float 0x%08x want 0x%08x",
                     steps[si].axis, steps[si].sign, at, wi[i], wf[i], want);
        }
        free(data);
        free(map);
    }
    printf("  A: %ld encodings of gradients in [-3,3]^3; max |int - float| codes: magnitude %u, phi %u, theta %u\n",
           encodes, enc.mag, enc.phi, enc.theta);
    printf("  B: %ld noise voxels (%ld zero gradients): int and float words identical %.2f%%; max |int - float| codes:"
           " magnitude %u, phi %u, theta %u\n",
           voxels, zeros, 100.0 * (double)same / (double)voxels, vol.mag, vol.phi, vol.theta);
    tu_worst mx;
    tu_worst_init(&mx, "|int - float| code, any field, tiny gradients");
    uint32_t worst = enc.mag;
    if (enc.phi > worst) worst = enc.phi;
    if (enc.theta > worst) worst = enc.theta;
    if (vol.mag > worst) worst = vol.mag;
    if (vol.phi > worst) worst = vol.phi;
    if (vol.theta > worst) worst = vol.theta;
    tu_worst_add(&mx, (double)worst, "encoder and noise volumes");
    tu_worst_bound_print(&mx, 1.0, "codes");
    tu_worst_bound_print(&wm, TAU, "steps");
    tu_tally_done(&t);
}

/* ---- 9. shapes ------------------------------------------------------------ */

/* 1x1x1, 1xNxM and its rotations, size-2 axes, odd and non-cubic sizes, every
 * scalar type with random samples (a seventh at the type's extremes) and
 * random weights and shifts.  normalize.h: 0 along an axis of size 1,
 * one-sided at a border, central inside - so the lone voxel of 1x1x1 is a zero
 * gradient (magnitude, phi, theta 0).  Each word must be exactly
 * pack(classify(f), encode(-g)) with g the reference gradient (both encoders;
 * the encoders themselves are test_normalize.c's), vsh_gradient must be g,
 * slab-by-slab normalization the same bits as the whole volume, and nothing
 * may be read or written outside the volume or the output (exactly-sized
 * buffers; without SAN a guard after a second output).  Bound: exact. */
static void hard_shapes_degenerate_odd_and_non_cubic_normalize_exactly(void **state)
{
    (void)state;
    static const uint32_t shapes[][3] = {{1, 1, 1}, {1, 1, 7}, {1, 6, 1}, {5, 1, 1}, {1, 4, 5}, {4, 1, 5}, {4, 5, 1},
                                         {2, 1, 1}, {1, 2, 1}, {1, 1, 2}, {2, 2, 2}, {3, 5, 7}, {7, 3, 2}, {17, 2, 3},
                                         {31, 1, 2}, {2, 13, 1}, {9, 9, 9}};
    static const vsh_scalar types[4] = {VSH_SCALAR_U8, VSH_SCALAR_S8, VSH_SCALAR_U16, VSH_SCALAR_S16};
    tu_rng r;
    tu_seed(&r, 0x73686170u);
    tu_tally t;
    tu_tally_init(&t, "shapes: words = pack(classify, encode(-g)), slabs, guards");
    long voxels = 0;
    for (unsigned si = 0; si < sizeof shapes / sizeof shapes[0]; si++)
        for (unsigned ti = 0; ti < 4; ti++) {
            const uint32_t *n3 = shapes[si];
            size_t n = (size_t)n3[0] * n3[1] * n3[2];
            int32_t *f = tu_alloc(n * sizeof *f);
            for (size_t i = 0; i < n; i++)
                f[i] = i % 7u == 3u ? (i % 2u ? fx_type_max(types[ti]) : fx_type_min(types[ti]))
                                    : tu_range(&r, fx_type_min(types[ti]), fx_type_max(types[ti]));
            vsh_volume v;
            void *data = fx_volume(types[ti], n3[0], n3[1], n3[2], f, &v);
            uint32_t cs = tu_below(&r, fx_classify_shift256(types[ti]) + 1u);
            uint8_t *map = fx_classify_map(types[ti], cs, NULL);
            vsh_normalize_params p;
            p.classify = map;
            p.classify_shift = cs;
            for (int a = 0; a < 3; a++) p.weight_q8[a] = (uint16_t)tu_range(&r, 1, VSH_WEIGHT_MAX);
            p.mag_shift = (uint8_t)tu_below(&r, 25);
            const uint32_t wt[3] = {p.weight_q8[0], p.weight_q8[1], p.weight_q8[2]};
            size_t cnt = 0;
            assert_int_equal(vsh_volume_voxels(&v, &cnt), VSH_OK);
            TU_CHECK(&t, cnt == n, "%ux%ux%u: %zu voxels", n3[0], n3[1], n3[2], cnt);
            uint32_t *wi = tu_alloc(n * 4u), *wf = tu_alloc(n * 4u), *ws = tu_alloc(n * 4u), *wg = tu_alloc((n + 8u) * 4u);
            for (size_t i = 0; i < n + 8u; i++) wg[i] = 0xA5A5A5A5u;
            assert_int_equal(vsh_normalize(&v, &p, wi, n), VSH_OK);
            assert_int_equal(vsh_normalize_float(&v, &p, wf, n), VSH_OK);
            assert_int_equal(vsh_normalize(&v, &p, wg, n), VSH_OK);
            for (size_t i = n; i < n + 8u; i++) TU_CHECK(&t, wg[i] == 0xA5A5A5A5u, "%ux%ux%u: written past the output", n3[0], n3[1], n3[2]);
            uint32_t z0 = 0;
            while (z0 < n3[2]) {
                uint32_t z1 = z0 + 1u + tu_below(&r, 3);
                if (z1 > n3[2]) z1 = n3[2];
                size_t at = (size_t)z0 * n3[0] * n3[1], len = (size_t)(z1 - z0) * n3[0] * n3[1];
                assert_int_equal(vsh_normalize_slab(&v, &p, z0, z1, ws + at, len), VSH_OK);
                z0 = z1;
            }
            TU_CHECK(&t, memcmp(wi, ws, n * 4u) == 0 && memcmp(wi, wg, n * 4u) == 0, "%ux%ux%u type %d: slabs differ", n3[0],
                     n3[1], n3[2], types[ti]);
            for (uint32_t z = 0; z < n3[2]; z++)
                for (uint32_t y = 0; y < n3[1]; y++)
                    for (uint32_t x = 0; x < n3[0]; x++) {
                        size_t i = ((size_t)z * n3[1] + y) * n3[0] + x;
                        int64_t g[3];
                        int32_t lg[3];
                        or_gradient(f, n3, wt, x, y, z, g);
                        assert_int_equal(vsh_gradient(&v, p.weight_q8, x, y, z, lg), VSH_OK);
                        TU_CHECK(&t, lg[0] == g[0] && lg[1] == g[1] && lg[2] == g[2],
                                 "%ux%ux%u (%u,%u,%u): gradient (%d,%d,%d) reference (%lld,%lld,%lld)", n3[0], n3[1], n3[2],
                                 x, y, z, lg[0], lg[1], lg[2], (long long)g[0], (long long)g[1], (long long)g[2]);
                        int32_t ngq[3] = {(int32_t)-g[0], (int32_t)-g[1], (int32_t)-g[2]}, ng[3];
                        uint32_t mi, pi, thi, mf, pf, tf, es;
                        assert_int_equal(vsh_gradient_encoder_input(ngq, p.mag_shift, ng, &es), VSH_OK);
                        assert_int_equal(vsh_encode_gradient(ng, es, &mi, &pi, &thi), VSH_OK);
                        assert_int_equal(vsh_encode_gradient_float(ng, es, &mf, &pf, &tf), VSH_OK);
                        uint32_t cls = map[(uint32_t)(f[i] - fx_type_min(types[ti])) >> cs];
                        TU_CHECK(&t, wi[i] == vsh_voxel_pack(cls, mi, pi, thi) && wf[i] == vsh_voxel_pack(cls, mf, pf, tf),
                                 "%ux%ux%u type %d (%u,%u,%u): int 0x%08x float 0x%08x, want 0x%08x / 0x%08x", n3[0], n3[1],
                                 n3[2], types[ti], x, y, z, wi[i], wf[i], vsh_voxel_pack(cls, mi, pi, thi),
                                 vsh_voxel_pack(cls, mf, pf, tf));
                        if (n == 1) TU_CHECK(&t, (wi[i] & 0xFFFFFFu) == 0, "1x1x1: not a zero gradient: 0x%08x", wi[i]);
                        voxels++;
                    }
            free(f);
            free(data);
            free(map);
            free(wi);
            free(wf);
            free(ws);
            free(wg);
        }
    printf("  %ld voxels over %zu shapes x 4 types\n", voxels, sizeof shapes / sizeof shapes[0]);
    tu_worst wb;
    tu_worst_init(&wb, "words or gradients not exactly the reference's");
    tu_worst_add(&wb, (double)t.fails, "%zu shapes x 4 types, int and float", sizeof shapes / sizeof shapes[0]);
    tu_worst_bound_print(&wb, 0.0, "");
    tu_tally_done(&t);
}

/* Sizes whose byte count overflows: normalize.h and nvol.h reject with
 * VSH_ERR_OVERFLOW a voxel count, or its byte count as uint32 words (plus
 * the 32-byte header for a .vshn), that does not fit size_t - they never
 * wrap.  The oracle multiplies in 128 bits and compares with SIZE_MAX, so
 * this test is right for any host; on this 64-bit host the shapes that
 * overflow 32 bits (2^30 voxels, 65537 x 65537, 2048 x 2048 x 1024, ...) must
 * be accepted with their exact count, and the MIPS self-test checks that a
 * 32-bit size_t rejects them (gen_golden.c's overflow shapes).  A rejected or
 * oversized shape is refused before any sample is read (a 16-byte dummy
 * volume). */
static void hard_shapes_whose_byte_count_overflows_are_rejected_never_wrapped(void **state)
{
    (void)state;
    static const uint32_t shapes[][3] = {
        {1024, 1024, 1024},  {4, 268435456, 1},    {3, 357913941, 1}, {5, 214748363, 1},          {8, 134217727, 1},
        {65536, 65536, 1},   {65537, 65537, 1},    {65535, 65537, 1}, {2048, 2048, 1024},         {1625, 1625, 1627},
        {0x80000000u, 0x40000000u, 1}, {0x80000000u, 0x40000000u, 2}, {0x80000000u, 0x40000000u, 8},
        {0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu}, {65536, 65536, 65536},
    };
    static uint16_t dummy[8];
    static uint8_t map[256];
    tu_tally t;
    tu_tally_init(&t, "overflowing shapes: OVERFLOW, never a wrapped count");
    unsigned wraps32 = 0;
    for (unsigned si = 0; si < sizeof shapes / sizeof shapes[0]; si++) {
        const uint32_t *n3 = shapes[si];
        __extension__ typedef unsigned __int128 u128;
        u128 voxels = (u128)n3[0] * n3[1] * n3[2];
        int fits = voxels * 4u <= (u128)SIZE_MAX;
        int nvol_fits = voxels * 4u + 32u <= (u128)SIZE_MAX;
        wraps32 += voxels * 4u > 0xFFFFFFFFu;
        vsh_volume v = {dummy, VSH_SCALAR_U16, n3[0], n3[1], n3[2]};
        size_t c = 12345;
        vsh_status st = vsh_volume_voxels(&v, &c);
        TU_CHECK(&t, fits ? (st == VSH_OK && (u128)c == voxels) : st == VSH_ERR_OVERFLOW,
                 "%ux%ux%u: vsh_volume_voxels %s, count %zu", n3[0], n3[1], n3[2], vsh_status_name(st), c);
        vsh_normalize_params p = {map, 8, {256, 256, 256}, 0};
        uint32_t out[4] = {0, 0, 0, 0};
        vsh_status want = fits ? VSH_ERR_SIZE : VSH_ERR_OVERFLOW;
        st = vsh_normalize(&v, &p, out, 4);
        TU_CHECK(&t, st == want, "%ux%ux%u: vsh_normalize %s, want %s", n3[0], n3[1], n3[2], vsh_status_name(st),
                 vsh_status_name(want));
        st = vsh_normalize_slab(&v, &p, 0, 1, out, 4);
        TU_CHECK(&t, st == want || (fits && n3[0] * (uint64_t)n3[1] <= 4u && st == VSH_OK), "%ux%ux%u: slab %s", n3[0],
                 n3[1], n3[2], vsh_status_name(st));
        TU_CHECK(&t, vsh_normalize_float(&v, &p, out, 4) < 0, "%ux%ux%u: float normalization accepted", n3[0], n3[1], n3[2]);
        if (!fits) {
            int32_t g[3];
            uint16_t w[3] = {256, 256, 256};
            st = vsh_gradient(&v, w, 0, 0, 0, g);
            TU_CHECK(&t, st == VSH_ERR_OVERFLOW, "%ux%ux%u: vsh_gradient %s", n3[0], n3[1], n3[2], vsh_status_name(st));
        }
        uint8_t hdr[VSH_NVOL_HEADER_BYTES];
        assert_int_equal(vsh_nvol_make_header(1, 1, 1, VSH_NVOL_BIG_ENDIAN, out, 1, hdr), VSH_OK);
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 4; b++) hdr[12 + 4 * a + b] = (uint8_t)(n3[a] >> (24 - 8 * b));
        hdr[24] = hdr[25] = hdr[26] = hdr[27] = 0;
        vsh_nvol_info info;
        st = vsh_nvol_parse_header(hdr, VSH_NVOL_HEADER_BYTES + 4u, &info);
        want = nvol_fits ? VSH_ERR_SIZE : VSH_ERR_OVERFLOW;
        TU_CHECK(&t, st == want, "%ux%ux%u: nvol header %s, want %s", n3[0], n3[1], n3[2], vsh_status_name(st),
                 vsh_status_name(want));
        printf("  %10u x %10u x %10u = %.4g voxels: %s here; with a 32-bit size_t: volume %s, .vshn %s\n", n3[0], n3[1],
               n3[2], (double)voxels, fits ? "fits" : "OVERFLOW", voxels * 4u > 0xFFFFFFFFu ? "OVERFLOW" : "fits",
               voxels * 4u + 32u > 0xFFFFFFFFu ? "OVERFLOW" : "fits");
    }
    TU_CHECK(&t, wraps32 >= 10, "too few shapes overflow 32 bits");
    tu_worst wb;
    tu_worst_init(&wb, "statuses other than OVERFLOW / exact count");
    tu_worst_add(&wb, (double)t.fails, "%zu shapes, 6 entry points", sizeof shapes / sizeof shapes[0]);
    tu_worst_bound_print(&wb, 0.0, "");
    tu_tally_done(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(hard_zero_gradient_is_ambient_only_on_every_kernel),
        cmocka_unit_test(hard_zero_gradient_float_path_raises_no_invalid_and_gives_no_nan),
        cmocka_unit_test(hard_tiny_gradients_code_deterministically_and_int_float_agree_within_one_code),
        cmocka_unit_test(hard_shapes_degenerate_odd_and_non_cubic_normalize_exactly),
        cmocka_unit_test(hard_shapes_whose_byte_count_overflows_are_rejected_never_wrapped),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
