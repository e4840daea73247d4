/* test_plan.c - shading plans: the effects a scene gets, the kernel it binds, and its output against a double oracle.
 *
 * The oracle (plan.h's formula in double, N.L and N.H of the exact code
 * directions): out_c = min(255, round(Ka A col + sum_l I_l c_l (Kd col n_l +
 * Ks 255 h_l^s))).  Derived bound per channel: the kernel rounds N.L to 1/2^B
 * (<= 1/2^(B+1)) after the F/G sum's own <= 1.0002 LSB of Q1.14, so a diffuse
 * term is off by <= 255 (2^-(B+1) + 1.0002 2^-14) = 0.514 level; a specular
 * term by 255 s (2^-(S+1) + 1.0002 2^-14), s the shininess and S =
 * VSH_OPT_SPEC_BITS; lane kernels also round each term to Q2 (1/8 level).
 * With the two final roundings the output differs by at most
 * floor(1 + sum of the term bounds).
 */
#include "support/testutil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "support/fixture.h"
#include "support/oracle.h"
#include "volshade.h"
#include "vsh_instrument/mulcount.h"
#include "volshade/plan.h"

#define NV 65536u
#define ONE 32768u

static vsh_q14 *tables[VSH_LAYOUT_LAST + 1];
static size_t table_bytes[VSH_LAYOUT_LAST + 1];
static uint32_t *voxels, *out;

static int setup(void **state)
{
    uint32_t i;
    tu_rng r;
    (void)state;
    for (i = VSH_LAYOUT_FIRST; i <= VSH_LAYOUT_LAST; ++i)
        tables[i] = fx_tables((vsh_layout)i, &table_bytes[i]);
    voxels = tu_alloc(NV * 4);
    out = tu_alloc(NV * 4);
    tu_seed(&r, 0x5CE7E);
    /* every normal code once; materials 0..3; magnitudes incl. 0 */
    for (i = 0; i < NV; ++i)
        voxels[i] = (tu_below(&r, 4) << 24) | ((i % 23 == 0 ? 0u : tu_below(&r, 256)) << 16) | i;
    return 0;
}

static int teardown(void **state)
{
    uint32_t i;
    (void)state;
    for (i = VSH_LAYOUT_FIRST; i <= VSH_LAYOUT_LAST; ++i)
        free(tables[i]);
    free(voxels);
    free(out);
    return 0;
}

static vsh_scene scene_for(vsh_layout layout, const vsh_scene_light *lights, uint32_t n_lights,
                           const vsh_scene_material *materials, uint32_t n_materials, vsh_sides sides)
{
    vsh_scene s;
    memset(&s, 0, sizeof s);
    s.layout = layout;
    s.tables = tables[layout];
    s.table_bytes = table_bytes[layout];
    s.lights = lights;
    s.n_lights = n_lights;
    s.materials = materials;
    s.n_materials = n_materials;
    s.view[0] = -1;
    s.view[1] = -2;
    s.view[2] = -7;
    s.ambient = ONE;
    s.sides = sides;
    s.effects = VSH_EFFECTS_ALL;
    s.depth_front = s.depth_back = ONE;
    return s;
}

/* The layouts this build has plan kernels for (VSH_OPT_PLAN_LAYOUTS); a test over every layout
 * runs those, and test_errors checks that the others are refused. */
static int plan_layout_built(unsigned layout)
{
    return ((VSH_OPT_PLAN_LAYOUTS >> layout) & 1u) != 0;
}

/* PAPER128 when built, else the first layout that is. */
static vsh_layout some_plan_layout(void)
{
    unsigned layout;
    if (plan_layout_built(VSH_LAYOUT_PAPER128))
        return VSH_LAYOUT_PAPER128;
    for (layout = VSH_LAYOUT_FIRST; layout <= VSH_LAYOUT_LAST; ++layout)
        if (plan_layout_built(layout))
            return (vsh_layout)layout;
    return VSH_LAYOUT_QUARTER;
}

static void *build(vsh_plan *plan, const vsh_scene *s)
{
    size_t bytes = fx_plan_workspace_size(s);
    void *ws = tu_alloc(bytes ? bytes : 4);
    assert_true(bytes > 0);
    assert_int_equal(vsh_plan_build(plan, s, ws, bytes), VSH_OK);
    return ws;
}

static double sided(double v, vsh_sides sides)
{
    if (v < 0.0)
        v = sides == VSH_TWO_SIDED ? -v : 0.0;
    return v > 1.0 ? 1.0 : v;
}

/* The oracle's channels of one voxel. */
static void oracle(const vsh_scene *s, const vsh_plan *plan, uint32_t w, double ch[3], double *bound)
{
    const uint32_t m = vsh_voxel_material(w) & plan->material_mask;
    const int has_gradient = vsh_voxel_magnitude(w) != 0;
    const vsh_scene_material *mat = m < s->n_materials ? &s->materials[m] : NULL;
    double b = 1.0;
    uint32_t l, c;
    for (c = 0; c < 3; ++c)
        ch[c] = 0.0;
    if (mat == NULL) {
        *bound = 0.0;
        return;
    }
    for (c = 0; c < 3; ++c) {
        double col = c == 0 ? mat->r : c == 1 ? mat->g : mat->b;
        ch[c] = mat->ka / 32768.0 * s->ambient / 32768.0 * col;
    }
    for (l = 0; l < plan->n_lights; ++l) {
        const vsh_scene_light *light = &s->lights[l];
        double nl = has_gradient ? sided(or_code_nl(vsh_voxel_phi(w), vsh_voxel_theta(w), plan->light_phi[l], plan->light_theta[l]), s->sides) : 0.0;
        double nh = has_gradient ? sided(or_code_nl(vsh_voxel_phi(w), vsh_voxel_theta(w), plan->half_phi[l], plan->half_theta[l]), s->sides) : 0.0;
        for (c = 0; c < 3; ++c) {
            double col = c == 0 ? mat->r : c == 1 ? mat->g : mat->b;
            double e = light->intensity / 32768.0 * light->colour[c] / 32768.0;
            if (plan->effects & VSH_EFFECT_DIFFUSE)
                ch[c] += e * mat->kd / 32768.0 * col * nl;
            if ((plan->effects & VSH_EFFECT_SPECULAR) && mat->ks > 0)
                ch[c] += e * mat->ks / 32768.0 * 255.0 * pow(nh, mat->shininess);
        }
        if (plan->effects & VSH_EFFECT_DIFFUSE)
            b += 255.0 * (ldexp(1.0, -(VSH_OPT_NL_BITS + 1)) + 1.0002 * ldexp(1.0, -14)) + (plan->family == VSH_PLAN_LANES ? 0.125 : 0.0);
        if ((plan->effects & VSH_EFFECT_SPECULAR) && mat->ks > 0)
            b += 255.0 * mat->shininess * (ldexp(1.0, -(VSH_OPT_SPEC_BITS + 1)) + 1.0002 * ldexp(1.0, -14)) + 0.125;
    }
    if (plan->family == VSH_PLAN_LANES)
        b += 0.125; /* the ambient term's lane */
    *bound = floor(b);
}

/* Shades every normal code with the plan and checks each channel against the
 * oracle within its bound; alpha is the material's (or the opacity table's). */
static void check_against_oracle(const vsh_scene *s, const vsh_plan *plan, const char *what)
{
    tu_tally t;
    tu_worst worst;
    uint32_t i;
    tu_tally_init(&t, what);
    tu_worst_init(&worst, what);
    assert_int_equal(vsh_plan_shade(plan, voxels, out, NV), VSH_OK);
    for (i = 0; i < NV; ++i) {
        double ch[3], bound;
        uint32_t c, m = vsh_voxel_material(voxels[i]) & plan->material_mask;
        oracle(s, plan, voxels[i], ch, &bound);
        for (c = 0; c < 3; ++c) {
            double expect = fmin(255.0, floor(ch[c] + 0.5));
            double got = (out[i] >> (8 * c)) & 0xFFu;
            double d = fabs(got - expect);
            if ((plan->effects & VSH_EFFECT_OPACITY) && (out[i] >> 24) == 0u)
                d = got; /* transparent: skipped, written as 0 */
            tu_worst_add(&worst, d - bound, "voxel %08x channel %u: got %.0f, oracle %.3f, bound %.0f", voxels[i], c, got, ch[c], bound);
            TU_CHECK(&t, d <= bound, "%s voxel %08x channel %u: got %.0f oracle %.4f bound %.0f", what, voxels[i], c, got, ch[c], bound);
        }
        if (!(plan->effects & VSH_EFFECT_OPACITY))
            TU_CHECK(&t, (out[i] >> 24) == (m < s->n_materials ? s->materials[m].a : 0u), "%s voxel %08x: alpha %u", what, voxels[i], out[i] >> 24);
    }
    tu_worst_print(&worst, "levels over the bound (<= 0 passes)");
    tu_tally_done(&t);
}

static const vsh_scene_material four[4] = {
    {3277, 29491, 0, 1, 255, 255, 255, 255, 0, 0},
    {6000, 20000, 0, 1, 230, 160, 120, 128, 0, 0},
    {0, ONE, 0, 1, 40, 90, 250, 200, 0, 0},
    {ONE, ONE, 0, 1, 255, 200, 100, 255, 0, 0}, /* Ka + Kd = 2: clamps */
};

static vsh_scene_light light_at(int32_t x, int32_t y, int32_t z, uint32_t r, uint32_t g, uint32_t b, uint32_t intensity)
{
    vsh_scene_light l;
    l.dir[0] = x;
    l.dir[1] = y;
    l.dir[2] = z;
    l.colour[0] = (vsh_uq15)r;
    l.colour[1] = (vsh_uq15)g;
    l.colour[2] = (vsh_uq15)b;
    l.intensity = (vsh_uq15)intensity;
    return l;
}

/* Materials with Kd = Ks = 0 need no normal: the ambient kernel, and its
 * output does not depend on the normal code at all. */
static void test_ambient_only_skips_the_normal(void **state)
{
    vsh_scene_material m[2] = {{9000, 0, 0, 1, 200, 100, 50, 77, 0, 0}, {ONE, 0, 0, 1, 255, 255, 255, 255, 0, 0}};
    vsh_scene_light l = light_at(1, 2, 3, ONE, ONE, ONE, ONE);
    vsh_scene s = scene_for(VSH_LAYOUT_QUARTER, &l, 1, m, 2, VSH_ONE_SIDED);
    vsh_plan plan;
    void *ws = build(&plan, &s);
    uint32_t i;
    (void)state;
    assert_int_equal(plan.family, VSH_PLAN_AMBIENT);
    assert_int_equal(plan.effects & (VSH_EFFECT_DIFFUSE | VSH_EFFECT_SPECULAR), 0);
    check_against_oracle(&s, &plan, "ambient only");
    for (i = 1; i < NV; ++i) /* the word depends on the material alone, not the normal */
        if (vsh_voxel_material(voxels[i]) == vsh_voxel_material(voxels[0]))
            assert_int_equal(out[i], out[0]);
    free(ws);
}

/* One light, diffuse only: the plan binds the plain table kernel of shade.h
 * (the very same function), with the light's colour folded into its table. */
static void test_one_light_diffuse_is_the_plain_kernel(void **state)
{
    unsigned layout;
    (void)state;
    for (layout = VSH_LAYOUT_FIRST; layout <= VSH_LAYOUT_LAST; ++layout) {
        vsh_scene_light l = light_at(3, -5, 8, ONE, 30000, 20000, 30000);
        vsh_scene s = scene_for((vsh_layout)layout, &l, 1, four, 4, VSH_ONE_SIDED);
        vsh_plan plan;
        void *ws = build(&plan, &s);
        assert_int_equal(plan.family, VSH_PLAN_DIFFUSE1);
        assert_int_equal(plan.effects, VSH_EFFECT_DIFFUSE);
        assert_int_equal(plan.shader.kernel, (vsh_kernel)layout);
        check_against_oracle(&s, &plan, vsh_layout_name((vsh_layout)layout));
        free(ws);
    }
}

/* Several coloured lights, both sidednesses, every layout. */
static void test_lights_loop(void **state)
{
    unsigned layout, n, sides;
    vsh_scene_light lights[VSH_PLAN_MAX_LIGHTS];
    (void)state;
    for (n = 0; n < VSH_PLAN_MAX_LIGHTS; ++n)
        lights[n] = light_at((int32_t)n * 3 - 10, 7 - (int32_t)n * 2, (int32_t)(n % 3) * 5 - 4, ONE - n * 1000, 9000 + n * 2000, ONE / 2, 12000);
    for (layout = VSH_LAYOUT_FIRST; layout <= VSH_LAYOUT_LAST; ++layout)
        for (sides = 0; sides < 2 && plan_layout_built(layout); ++sides)
            for (n = 2; n <= VSH_PLAN_MAX_LIGHTS; n += 3) {
                vsh_scene s = scene_for((vsh_layout)layout, lights, n, four, 4, (vsh_sides)sides);
                vsh_plan plan;
                void *ws = build(&plan, &s);
                char what[64];
                assert_int_equal(plan.family, VSH_PLAN_LANES);
                assert_int_equal(plan.n_lights, n);
                snprintf(what, sizeof what, "%s, %u lights, %s", vsh_layout_name((vsh_layout)layout), n, sides ? "two-sided" : "one-sided");
                check_against_oracle(&s, &plan, what);
                free(ws);
            }
}

/* Specular through the same tables at H's codes; Ks = 0 everywhere means no
 * specular effect at all, even with the switch on. */
static void test_specular(void **state)
{
    vsh_scene_material shiny[4] = {
        {3277, 26000, 16000, 8, 255, 255, 255, 255, 0, 0}, {3000, 20000, ONE, 32, 200, 60, 60, 255, 0, 0},
        {0, 0, 20000, 1, 0, 0, 0, 255, 0, 0}, {6000, 20000, 0, 1, 100, 200, 100, 255, 0, 0}};
    vsh_scene_light l[2] = {light_at(2, 3, 9, ONE, ONE, ONE, ONE), light_at(-5, 1, 2, ONE, 20000, 10000, 20000)};
    vsh_scene s = scene_for(some_plan_layout(), l, 1, shiny, 4, VSH_ONE_SIDED);
    vsh_scene dull = scene_for(some_plan_layout(), l, 1, four, 4, VSH_ONE_SIDED);
    vsh_plan plan;
    void *ws = build(&plan, &s), *ws2;
    (void)state;
    assert_int_equal(plan.effects, VSH_EFFECT_DIFFUSE | VSH_EFFECT_SPECULAR);
    check_against_oracle(&s, &plan, "diffuse + specular, one light");
    free(ws);
    s.n_lights = 2;
    ws = build(&plan, &s);
    check_against_oracle(&s, &plan, "diffuse + specular, two lights");
    free(ws);
    s.effects = VSH_EFFECT_SPECULAR; /* switch diffuse off: specular only */
    ws = build(&plan, &s);
    assert_int_equal(plan.effects, VSH_EFFECT_SPECULAR);
    check_against_oracle(&s, &plan, "specular only");
    free(ws);
    ws2 = build(&plan, &dull); /* Ks = 0 everywhere: no specular work */
    assert_int_equal(plan.effects, VSH_EFFECT_DIFFUSE);
    assert_int_equal(plan.family, VSH_PLAN_DIFFUSE1);
    free(ws2);
}

/* Opacity from material and magnitude: alpha = a * ramp(magnitude); a voxel
 * the table makes transparent is written as 0 without shading. */
static void test_opacity_ramp(void **state)
{
    vsh_scene_material m[2] = {{3277, 29491, 0, 1, 255, 255, 255, 200, 20, 120}, {3277, 29491, 0, 1, 255, 128, 0, 255, 0, 0}};
    vsh_scene_light l = light_at(1, 1, 1, ONE, ONE, ONE, ONE);
    vsh_scene s = scene_for(VSH_LAYOUT_QUARTER, &l, 1, m, 2, VSH_ONE_SIDED);
    vsh_plan plan;
    void *ws = build(&plan, &s);
    tu_tally t;
    uint32_t i;
    (void)state;
    assert_int_equal(plan.effects, VSH_EFFECT_DIFFUSE | VSH_EFFECT_OPACITY);
    check_against_oracle(&s, &plan, "diffuse + opacity");
    tu_tally_init(&t, "opacity = round(a (mag - lo) / (hi - lo)), 0 -> skipped");
    for (i = 0; i < NV; ++i) {
        uint32_t mat = vsh_voxel_material(voxels[i]) & plan.material_mask, mag = vsh_voxel_magnitude(voxels[i]);
        uint32_t expect = 0;
        if (mat < 2) {
            const vsh_scene_material *x = &m[mat];
            expect = x->mag_hi == 0 || mag >= x->mag_hi ? x->a : mag <= x->mag_lo ? 0u
                   : (uint32_t)floor(x->a * (double)(mag - x->mag_lo) / (x->mag_hi - x->mag_lo) + 0.5);
        }
        TU_CHECK(&t, (out[i] >> 24) == expect, "voxel %08x: alpha %u, expected %u", voxels[i], out[i] >> 24, expect);
        if (expect == 0)
            TU_CHECK(&t, out[i] == 0u, "voxel %08x: transparent but written %08x", voxels[i], out[i]);
    }
    tu_tally_done(&t);
    free(ws);
}

/* A caller's opacity table (a piecewise gradient ramp by vsh_tf_opacity_table)
 * replaces the plan's: every voxel's alpha is the table's entry, 0 skipped. */
static void test_opacity_table_replaced(void **state)
{
    vsh_scene_material m[2] = {{3277, 29491, 0, 1, 255, 255, 255, 200, 0, 1}, {3277, 29491, 0, 1, 255, 128, 0, 255, 0, 1}};
    vsh_scene_light l = light_at(1, 1, 1, ONE, ONE, ONE, ONE);
    vsh_scene s = scene_for(VSH_LAYOUT_QUARTER, &l, 1, m, 2, VSH_ONE_SIDED);
    const vsh_tf_point ramp[4] = {{10, 0}, {40, 32768}, {90, 32768}, {200, 8192}};
    const uint8_t alpha[2] = {200, 255};
    static uint8_t table[256 * 256];
    const size_t bytes = fx_tf_opacity_table_size(2);
    vsh_plan plan, flat;
    void *ws = build(&plan, &s), *ws2;
    tu_tally t;
    uint32_t i;
    (void)state;
    s.effects = VSH_EFFECT_DIFFUSE;
    ws2 = build(&flat, &s);
    assert_true(bytes >= 512u && bytes <= sizeof table);
    assert_int_equal(vsh_tf_opacity_table(alpha, 2, ramp, 4, table, bytes), VSH_OK);
    assert_int_equal(vsh_plan_set_opacity(&plan, table, bytes - 1), VSH_ERR_SIZE);
    assert_int_equal(vsh_plan_set_opacity(&plan, NULL, bytes), VSH_ERR_NULL);
    assert_int_equal(vsh_plan_set_opacity(&flat, table, bytes), VSH_ERR_RANGE);
    assert_int_equal(vsh_plan_set_opacity(&plan, table, bytes), VSH_OK);
    assert_int_equal(vsh_plan_shade(&plan, voxels, out, NV), VSH_OK);
    tu_tally_init(&t, "alpha = caller's table[material][magnitude], 0 -> skipped");
    for (i = 0; i < NV; ++i) {
        uint32_t mat = vsh_voxel_material(voxels[i]) & plan.material_mask, mag = vsh_voxel_magnitude(voxels[i]);
        /* the ramp in double: 0 to 10, rising to 1 at 40, 1 to 90, falling to 0.25 at 200 and after */
        double g = mag <= 10 ? 0.0 : mag < 40 ? (mag - 10) / 30.0 : mag <= 90 ? 1.0 : mag < 200 ? 1.0 - 0.75 * (mag - 90) / 110.0 : 0.25;
        uint32_t expect = mat < 2 ? (uint32_t)floor(alpha[mat] * g + 0.5) : 0u;
        TU_CHECK(&t, abs((int)(out[i] >> 24) - (int)expect) <= 1, "voxel %08x: alpha %u, expected %u", voxels[i],
                 out[i] >> 24, expect);
        TU_CHECK(&t, (out[i] >> 24) == table[(mat << 8) | mag], "voxel %08x: alpha %u, table %u", voxels[i], out[i] >> 24,
                 table[(mat << 8) | mag]);
        if ((out[i] >> 24) == 0u)
            TU_CHECK(&t, out[i] == 0u, "voxel %08x: transparent but written %08x", voxels[i], out[i]);
    }
    tu_tally_done(&t);
    free(ws);
    free(ws2);
}

/* Depth cueing is a per-slice factor for the renderer, linear front to back. */
static void test_depth_cue_factor(void **state)
{
    vsh_scene_light l = light_at(1, 1, 1, ONE, ONE, ONE, ONE);
    vsh_scene s = scene_for(VSH_LAYOUT_QUARTER, &l, 1, four, 4, VSH_ONE_SIDED);
    vsh_plan plan;
    void *ws;
    (void)state;
    s.depth_front = ONE;
    s.depth_back = 8192;
    ws = build(&plan, &s);
    assert_true(plan.effects & VSH_EFFECT_DEPTH_CUE);
    assert_int_equal(vsh_plan_depth_factor(&plan, 0, 113), ONE);
    assert_int_equal(vsh_plan_depth_factor(&plan, 112, 113), 8192);
    assert_int_equal(vsh_plan_depth_factor(&plan, 56, 113), ONE - (ONE - 8192) / 2);
    free(ws);
    s.effects &= ~VSH_EFFECT_DEPTH_CUE;
    ws = build(&plan, &s);
    assert_int_equal(vsh_plan_depth_factor(&plan, 112, 113), ONE);
    free(ws);
}

/* Every plan kernel does its work without a multiplication per voxel: the
 * counted build of each (the same source, every product through VSH_MUL)
 * counts 0, and produces the same words. */
static void test_plans_multiply_nothing_per_voxel(void **state)
{
    vsh_scene_material shiny[2] = {{3277, 26000, 16000, 8, 255, 255, 255, 255, 10, 60}, {3277, 29491, 0, 1, 200, 100, 50, 255, 0, 0}};
    vsh_scene_light l[3] = {light_at(2, 3, 9, ONE, ONE, ONE, ONE), light_at(-5, 1, 2, ONE, 20000, 10000, 20000),
                            light_at(1, -7, 3, 9000, ONE, 9000, 25000)};
    uint32_t *counted = tu_alloc(NV * 4);
    unsigned layout, lights, effects;
    (void)state;
    for (layout = VSH_LAYOUT_FIRST; layout <= VSH_LAYOUT_LAST; ++layout)
        for (lights = 1; lights <= 3 && plan_layout_built(layout); lights += 2)
            for (effects = 0; effects <= VSH_EFFECTS_ALL; effects += 3) {
                vsh_scene s = scene_for((vsh_layout)layout, l, lights, shiny, 2, VSH_ONE_SIDED);
                vsh_plan plan;
                void *ws;
                s.effects = effects;
                ws = build(&plan, &s);
                assert_int_equal(vsh_plan_shade(&plan, voxels, out, NV), VSH_OK);
                vsh_mul_count = 0;
                assert_int_equal(vsh_plan_shade_counted(&plan, voxels, counted, NV), VSH_OK);
                assert_int_equal(vsh_mul_count, 0);
                assert_memory_equal(out, counted, NV * 4);
                free(ws);
            }
    printf("  plans: 0 multiplications counted per voxel, counted output identical (24 plans)\n");
    free(counted);
}

static void test_plan_errors(void **state)
{
    vsh_scene_light l = light_at(0, 0, 0, ONE, ONE, ONE, ONE);
    vsh_scene s = scene_for(VSH_LAYOUT_QUARTER, &l, 1, four, 4, VSH_ONE_SIDED);
    vsh_scene_material bad = {ONE + 1, 0, 0, 1, 0, 0, 0, 0, 0, 0};
    vsh_plan plan;
    uint32_t ws[16];
    (void)state;
    assert_int_equal(vsh_plan_build(&plan, &s, ws, sizeof ws), VSH_ERR_ZERO); /* zero light vector */
    l.dir[2] = 1;
    assert_int_equal(vsh_plan_build(NULL, &s, ws, sizeof ws), VSH_ERR_NULL);
    assert_int_equal(vsh_plan_build(&plan, &s, NULL, 0), VSH_ERR_NULL);
    assert_int_equal(vsh_plan_build(&plan, &s, ws, sizeof ws), VSH_ERR_SIZE);
    s.n_lights = VSH_PLAN_MAX_LIGHTS + 1;
    FX_SIZE_FAILS(VSH_ERR_RANGE, vsh_plan_workspace_size, &s);
    s.n_lights = 1;
    s.materials = &bad;
    s.n_materials = 1;
    assert_int_equal(vsh_plan_build(&plan, &s, ws, sizeof ws), VSH_ERR_RANGE);
    s.materials = four;
    s.n_materials = 4;
    s.layout = (vsh_layout)9;
    assert_int_equal(vsh_plan_build(&plan, &s, ws, sizeof ws), VSH_ERR_LAYOUT);
    /* A layout the build left out (VSH_OPT_PLAN_LAYOUTS) is refused for a scene that needs its
     * plan kernels (two lights). */
    {
        unsigned layout, left_out = 0;
        vsh_scene_light two[2] = {light_at(2, 3, 9, ONE, ONE, ONE, ONE), light_at(-5, 1, 2, ONE, 20000, 10000, 20000)};
        for (layout = VSH_LAYOUT_FIRST; layout <= VSH_LAYOUT_LAST; ++layout) {
            vsh_scene t2 = scene_for((vsh_layout)layout, two, 2, four, 4, VSH_ONE_SIDED);
            size_t bytes = fx_plan_workspace_size(&t2);
            void *w2 = tu_alloc(bytes ? bytes : 4);
            vsh_status st = vsh_plan_build(&plan, &t2, w2, bytes);
            if (plan_layout_built(layout)) {
                assert_int_equal(st, VSH_OK);
            } else {
                assert_int_equal(st, VSH_ERR_LAYOUT);
                left_out++;
            }
            free(w2);
        }
        printf("  plan layouts built 0x%x: %u left out, each refused with VSH_ERR_LAYOUT\n", (unsigned)VSH_OPT_PLAN_LAYOUTS,
               left_out);
    }
    assert_int_equal(vsh_plan_shade(NULL, voxels, out, 1), VSH_ERR_NULL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_ambient_only_skips_the_normal), cmocka_unit_test(test_one_light_diffuse_is_the_plain_kernel),
        cmocka_unit_test(test_lights_loop), cmocka_unit_test(test_specular), cmocka_unit_test(test_opacity_ramp), cmocka_unit_test(test_opacity_table_replaced),
        cmocka_unit_test(test_depth_cue_factor), cmocka_unit_test(test_plans_multiply_nothing_per_voxel),
        cmocka_unit_test(test_plan_errors),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
