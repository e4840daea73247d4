/* plan.c - building a shading plan: which effects a scene needs, their tables, the kernel.
 *
 * Every multiplication of the plan happens here, once per table entry.  Lane
 * entries (lanes.h) are Q2 colour terms rounded to nearest; see plan.h for
 * the shading formula.  Products stay in 32 x 32 -> 64 bits (one `multu` on
 * MIPS I), so no libgcc helper is needed.
 */
#include "volshade/material.h"
#include "volshade/plan.h"
#include "internal.h"
#include "lanes.h"
#include "plan_internal.h"

#define LEVELS VSH_NL_LEVELS
#define SPEC_LEVELS ((1u << VSH_OPT_SPEC_BITS) + 1u)
#define LIGHT_LIMIT (1L << 24)

typedef struct needs {
    uint32_t effects;  /* in use */
    uint32_t rows;     /* material table rows */
    uint32_t lights;   /* lights with non-zero intensity and colour */
    uint32_t light_index[VSH_PLAN_MAX_LIGHTS];
    vsh_plan_kernel family;
} needs;

static int vector_ok(const int32_t v[3])
{
    int a;
    for (a = 0; a < 3; ++a)
        if (v[a] < -LIGHT_LIMIT || v[a] > LIGHT_LIMIT)
            return 0;
    return 1;
}

static int vector_zero(const int32_t v[3]) { return v[0] == 0 && v[1] == 0 && v[2] == 0; }

/* Checks the scene and works out what it needs. */
static vsh_status analyse(const vsh_scene *s, needs *n)
{
    uint32_t i, any_kd = 0, any_ks = 0, any_ramp = 0;
    size_t table_need;
    if (s == NULL || s->tables == NULL || s->materials == NULL || (s->n_lights > 0u && s->lights == NULL))
        return VSH_ERR_NULL;
    if (vsh_tables_size(s->layout, &table_need) != VSH_OK)
        return VSH_ERR_LAYOUT;
    if (s->table_bytes < table_need)
        return VSH_ERR_SIZE;
    if (!VSH_IS_ALIGNED(s->tables, 2))
        return VSH_ERR_ALIGN;
    if (vsh_material_table_rows(s->n_materials, &n->rows) != VSH_OK || s->n_lights > VSH_PLAN_MAX_LIGHTS
        || (s->sides != VSH_ONE_SIDED && s->sides != VSH_TWO_SIDED)
        || s->ambient > VSH_UQ15_ONE || s->depth_front > VSH_UQ15_ONE || s->depth_back > VSH_UQ15_ONE
        || (s->effects & ~VSH_EFFECTS_ALL) != 0u)
        return VSH_ERR_RANGE;
    for (i = 0; i < s->n_materials; ++i) {
        const vsh_scene_material *m = &s->materials[i];
        if (m->ka > VSH_UQ15_ONE || m->kd > VSH_UQ15_ONE || m->ks > VSH_UQ15_ONE || m->mag_lo > m->mag_hi
            || (m->ks > 0u && m->shininess == 0u))
            return VSH_ERR_RANGE;
        any_kd |= m->kd;
        any_ks |= m->ks;
        any_ramp |= m->mag_hi;
    }
    n->lights = 0;
    for (i = 0; i < s->n_lights; ++i) {
        const vsh_scene_light *l = &s->lights[i];
        if (!vector_ok(l->dir) || l->intensity > VSH_UQ15_ONE || l->colour[0] > VSH_UQ15_ONE
            || l->colour[1] > VSH_UQ15_ONE || l->colour[2] > VSH_UQ15_ONE)
            return VSH_ERR_RANGE;
        if (vector_zero(l->dir))
            return VSH_ERR_ZERO;
        if (l->intensity > 0u && (l->colour[0] | l->colour[1] | l->colour[2]) != 0u)
            n->light_index[n->lights++] = i;
    }
    n->effects = 0;
    if ((s->effects & VSH_EFFECT_DIFFUSE) && n->lights > 0u && any_kd)
        n->effects |= VSH_EFFECT_DIFFUSE;
    if ((s->effects & VSH_EFFECT_SPECULAR) && n->lights > 0u && any_ks) {
        if (!vector_ok(s->view))
            return VSH_ERR_RANGE;
        if (vector_zero(s->view))
            return VSH_ERR_ZERO;
        n->effects |= VSH_EFFECT_SPECULAR;
    }
    if ((s->effects & VSH_EFFECT_OPACITY) && any_ramp)
        n->effects |= VSH_EFFECT_OPACITY;
    if ((s->effects & VSH_EFFECT_DEPTH_CUE) && (s->depth_front != VSH_UQ15_ONE || s->depth_back != VSH_UQ15_ONE))
        n->effects |= VSH_EFFECT_DEPTH_CUE;
    if ((n->effects & (VSH_EFFECT_DIFFUSE | VSH_EFFECT_SPECULAR)) == 0u)
        n->family = VSH_PLAN_AMBIENT;
    else if (n->effects == VSH_EFFECT_DIFFUSE || n->effects == (VSH_EFFECT_DIFFUSE | VSH_EFFECT_DEPTH_CUE))
        n->family = n->lights == 1u ? VSH_PLAN_DIFFUSE1 : VSH_PLAN_LANES;
    else
        n->family = VSH_PLAN_LANES;
    return VSH_OK;
}

/* Workspace words of each part, in layout order. */
typedef struct parts {
    size_t rgba, ambient_rgba, ambient_lanes, diffuse, specular, opacity_words;
} parts;

static size_t plan_parts(const needs *n, parts *p)
{
    const size_t per_light = (size_t)n->rows * LEVELS * 2u;
    p->rgba = n->family == VSH_PLAN_DIFFUSE1 ? (size_t)n->rows * VSH_MATERIAL_ROW_WORDS : 0u; /* material.h's rows */
    p->ambient_rgba = n->family == VSH_PLAN_AMBIENT ? n->rows : 0u;
    p->ambient_lanes = n->family == VSH_PLAN_LANES ? (size_t)n->rows * 2u : 0u;
    p->diffuse = n->family == VSH_PLAN_LANES && (n->effects & VSH_EFFECT_DIFFUSE) ? per_light * n->lights : 0u;
    p->specular = (n->effects & VSH_EFFECT_SPECULAR) ? (size_t)n->rows * SPEC_LEVELS * 2u * n->lights : 0u;
    p->opacity_words = (n->effects & VSH_EFFECT_OPACITY) ? (size_t)n->rows * 64u : 0u; /* 256 bytes a row */
    return (p->rgba + p->ambient_rgba + p->ambient_lanes + p->diffuse + p->specular + p->opacity_words) * 4u;
}

vsh_status vsh_plan_workspace_size(const vsh_scene *scene, size_t *bytes)
{
    needs n;
    parts p;
    vsh_status st;
    if (bytes == NULL)
        return VSH_ERR_NULL;
    if ((st = analyse(scene, &n)) != VSH_OK)
        return st;
    *bytes = plan_parts(&n, &p);
    return VSH_OK;
}

/* round(a * b / 2^15), a, b UQ1.15 */
static uint32_t uq15_mul(uint32_t a, uint32_t b) { return (a * b + (1u << 14)) >> 15; }

static uint32_t colour_of(const vsh_scene_material *m, int c) { return c == 0 ? m->r : c == 1 ? m->g : m->b; }

/* Q2 lane term of a diffuse entry: 4 I c Kd col level / 2^B, rounded. */
static uint32_t diffuse_term(uint32_t light_uq15, uint32_t kd, uint32_t col, uint32_t level)
{
    /* scale = 4 e Kd col / 2^30 in Q16: e Kd col < 2^15 * 2^23 */
    uint32_t scale = (uint32_t)(((uint64_t)light_uq15 * (kd * col)) >> 12);
    return (uint32_t)(((uint64_t)scale * level + (1u << (15 + VSH_OPT_NL_BITS))) >> (16 + VSH_OPT_NL_BITS));
}

/* h^n in Q30 for h = level / 2^VSH_OPT_SPEC_BITS, by square and multiply. */
static uint32_t power_q30(uint32_t level, uint32_t exponent)
{
    int32_t base = (int32_t)(level << (30 - VSH_OPT_SPEC_BITS)), result = 1 << 30;
    if (level >= (1u << VSH_OPT_SPEC_BITS))
        return 1u << 30;
    while (exponent != 0u) {
        if (exponent & 1u)
            result = vshi_mul_q30(result, base);
        base = vshi_mul_q30(base, base);
        exponent >>= 1;
    }
    return (uint32_t)result;
}

/* Q2 lane term of a specular entry: 4 * 255 Ks e h^n, rounded. */
static uint32_t specular_term(uint32_t light_uq15, uint32_t ks, uint32_t h_n_q30)
{
    uint32_t k = uq15_mul(ks, light_uq15) * VSHI_LANE_MAX; /* Q15, <= 2^25 */
    return (uint32_t)(((uint64_t)k * h_n_q30 + ((uint64_t)1 << 44)) >> 45);
}

static void build_lanes(const vsh_scene *s, const needs *n, vsh_plan *plan, uint32_t *w, const parts *p)
{
    uint32_t m, l, level, c;
    const uint32_t rows = n->rows;
    /* ambient lanes, alpha in the B word's high lane (as Q2, so it rounds back exactly) */
    for (m = 0; m < rows; ++m) {
        uint32_t lane[4] = { 0, 0, 0, 0 };
        if (m < s->n_materials) {
            const vsh_scene_material *mat = &s->materials[m];
            uint32_t ka = uq15_mul(mat->ka, s->ambient);
            for (c = 0; c < 3; ++c)
                lane[c] = (ka * colour_of(mat, (int)c) * 4u + (1u << 14)) >> 15;
            lane[3] = (n->effects & VSH_EFFECT_OPACITY) ? 0u : (uint32_t)mat->a << 2;
        }
        w[2 * m] = lane[0] | (lane[1] << 16);
        w[2 * m + 1] = lane[2] | (lane[3] << 16);
    }
    plan->ambient_lanes = w;
    w += p->ambient_lanes;
    for (l = 0; l < n->lights; ++l) {
        const vsh_scene_light *light = &s->lights[n->light_index[l]];
        uint32_t e[3];
        for (c = 0; c < 3; ++c)
            e[c] = uq15_mul(light->intensity, light->colour[c]);
        if (n->effects & VSH_EFFECT_DIFFUSE) {
            plan->diffuse_lanes[l] = w;
            for (m = 0; m < rows; ++m)
                for (level = 0; level < LEVELS; ++level, w += 2) {
                    uint32_t t[3] = { 0, 0, 0 };
                    if (m < s->n_materials)
                        for (c = 0; c < 3; ++c)
                            t[c] = diffuse_term(e[c], s->materials[m].kd, colour_of(&s->materials[m], (int)c), level);
                    w[0] = t[0] | (t[1] << 16);
                    w[1] = t[2];
                }
        }
        if (n->effects & VSH_EFFECT_SPECULAR) {
            plan->specular_lanes[l] = w;
            for (m = 0; m < rows; ++m)
                for (level = 0; level < SPEC_LEVELS; ++level, w += 2) {
                    uint32_t t[3] = { 0, 0, 0 };
                    if (m < s->n_materials && s->materials[m].ks > 0u) {
                        uint32_t hn = power_q30(level, s->materials[m].shininess);
                        for (c = 0; c < 3; ++c)
                            t[c] = specular_term(e[c], s->materials[m].ks, hn);
                    }
                    w[0] = t[0] | (t[1] << 16);
                    w[1] = t[2];
                }
        }
    }
}

/* One light, diffuse only: an RGBA8 table as material.h's (rows
 * VSH_MATERIAL_ROW_WORDS apart, padding words 0), light folded in:
 * channel = min(255, round(Ka A col + e_c Kd col level / 2^B)) in Q16. */
static void build_rgba(const vsh_scene *s, const needs *n, uint32_t *w)
{
    const vsh_scene_light *light = &s->lights[n->light_index[0]];
    uint32_t m, level, c, e[3];
    for (c = 0; c < 3; ++c)
        e[c] = uq15_mul(light->intensity, light->colour[c]);
    for (m = 0; m < n->rows; ++m)
        for (level = 0; level < VSH_MATERIAL_ROW_WORDS; ++level) {
            uint32_t word = 0;
            if (m < s->n_materials && level < LEVELS) {
                const vsh_scene_material *mat = &s->materials[m];
                uint32_t ka = uq15_mul(mat->ka, s->ambient);
                for (c = 0; c < 3; ++c) {
                    uint32_t col = colour_of(mat, (int)c);
                    uint32_t amb = ka * col * 2u;                                       /* Q16 */
                    uint32_t scale = (uint32_t)(((uint64_t)e[c] * (mat->kd * col)) >> 14); /* Q16 */
                    uint32_t dif = (uint32_t)(((uint64_t)scale * level) >> VSH_OPT_NL_BITS);
                    uint32_t ch = (amb + dif + (1u << 15)) >> 16;
                    word |= (ch > 255u ? 255u : ch) << (c << 3);
                }
                word |= (uint32_t)mat->a << 24;
            }
            *w++ = word;
        }
}

static void build_ambient_rgba(const vsh_scene *s, const needs *n, uint32_t *w)
{
    uint32_t m, c;
    for (m = 0; m < n->rows; ++m) {
        uint32_t word = 0;
        if (m < s->n_materials) {
            const vsh_scene_material *mat = &s->materials[m];
            uint32_t ka = uq15_mul(mat->ka, s->ambient);
            for (c = 0; c < 3; ++c)
                word |= ((ka * colour_of(mat, (int)c) + (1u << 14)) >> 15) << (c << 3);
            word |= (uint32_t)mat->a << 24;
        }
        w[m] = word;
    }
}

static void build_opacity(const vsh_scene *s, const needs *n, uint8_t *o)
{
    uint32_t m, mag;
    for (m = 0; m < n->rows; ++m)
        for (mag = 0; mag < 256u; ++mag) {
            uint32_t a = 0;
            if (m < s->n_materials) {
                const vsh_scene_material *mat = &s->materials[m];
                if (mat->mag_hi == 0u || mag >= mat->mag_hi)
                    a = mat->a;
                else if (mag > mat->mag_lo)
                    a = (mat->a * (mag - mat->mag_lo) + (uint32_t)(mat->mag_hi - mat->mag_lo) / 2u)
                      / (uint32_t)(mat->mag_hi - mat->mag_lo);
            }
            o[(m << 8) | mag] = (uint8_t)a;
        }
}

/* The codes of a direction, and its Q1.14 unit vector (the grid direction). */
static vsh_status snap(const int32_t v[3], vsh_light *codes, vsh_q14 q[3])
{
    vsh_status st = vsh_light_from_vector(v[0], v[1], v[2], codes);
    if (st != VSH_OK)
        return st;
    return vsh_light_vector_q14(codes, q);
}

/* The codes of each light and half vector, worked out before the plan is
 * written (so a failing build leaves the plan untouched). */
typedef struct light_codes {
    uint8_t phi[VSH_PLAN_MAX_LIGHTS], theta[VSH_PLAN_MAX_LIGHTS];
    uint8_t half_phi[VSH_PLAN_MAX_LIGHTS], half_theta[VSH_PLAN_MAX_LIGHTS];
} light_codes;

static vsh_status set_lights(const vsh_scene *s, const needs *n, light_codes *out)
{
    uint32_t l;
    vsh_q14 vq[3] = { 0, 0, 0 };
    vsh_light codes;
    vsh_status st;
    if (n->effects & VSH_EFFECT_SPECULAR) {
        int32_t to_eye[3];
        to_eye[0] = -s->view[0];
        to_eye[1] = -s->view[1];
        to_eye[2] = -s->view[2];
        if ((st = snap(to_eye, &codes, vq)) != VSH_OK)
            return st;
    }
    for (l = 0; l < n->lights; ++l) {
        vsh_q14 lq[3];
        if ((st = snap(s->lights[n->light_index[l]].dir, &codes, lq)) != VSH_OK)
            return st;
        out->phi[l] = codes.phi;
        out->theta[l] = codes.theta;
        out->half_phi[l] = out->half_theta[l] = 0;
        if (n->effects & VSH_EFFECT_SPECULAR) {
            int32_t h[3];
            int a;
            for (a = 0; a < 3; ++a)
                h[a] = (int32_t)lq[a] + vq[a];
            if (vector_zero(h)) /* light straight from behind the eye's opposite: no highlight */
                return VSH_ERR_ZERO;
            if ((st = vsh_light_from_vector(h[0], h[1], h[2], &codes)) != VSH_OK)
                return st;
            out->half_phi[l] = codes.phi;
            out->half_theta[l] = codes.theta;
        }
    }
    return VSH_OK;
}

/* Field by field: a struct assignment from {0} would make GCC call memset. */
static void clear_plan(vsh_plan *p)
{
    uint32_t l;
    p->kernel = NULL;
    p->ambient_lanes = p->ambient_rgba = NULL;
    p->opacity = NULL;
    for (l = 0; l < VSH_PLAN_MAX_LIGHTS; ++l) {
        p->diffuse_lanes[l] = p->specular_lanes[l] = NULL;
        p->light_phi[l] = p->light_theta[l] = p->half_phi[l] = p->half_theta[l] = 0;
    }
}

vsh_status vsh_plan_build(vsh_plan *plan, const vsh_scene *scene, void *workspace, size_t bytes)
{
    needs n;
    parts p;
    size_t need;
    uint32_t *w = workspace, l;
    vsh_status st;
    vsh_plan_fn kernel;
    light_codes codes;
    if (plan == NULL || workspace == NULL)
        return VSH_ERR_NULL;
    if ((st = analyse(scene, &n)) != VSH_OK)
        return st;
    need = plan_parts(&n, &p);
    if (bytes < need)
        return VSH_ERR_SIZE;
    if (!VSH_IS_ALIGNED(workspace, 4))
        return VSH_ERR_ALIGN;
    /* Every check before the first write: the plan and workspace are left
     * untouched by a failing build. */
    kernel = n.family == VSH_PLAN_DIFFUSE1 ? NULL
           : vshi_plan_kernel(scene->layout, n.effects, scene->sides == VSH_TWO_SIDED, n.lights == 1u);
    if (n.family != VSH_PLAN_DIFFUSE1 && kernel == NULL)
        return VSH_ERR_LAYOUT; /* not in VSH_OPT_PLAN_LAYOUTS */
    if ((st = set_lights(scene, &n, &codes)) != VSH_OK)
        return st;
    clear_plan(plan);
    plan->effects = n.effects;
    plan->family = n.family;
    plan->layout = scene->layout;
    plan->sides = scene->sides;
    plan->tables = scene->tables;
    plan->material_mask = n.rows - 1u;
    plan->n_lights = n.lights;
    plan->table_words = w;
    plan->table_bytes = need;
    plan->depth_front = (n.effects & VSH_EFFECT_DEPTH_CUE) ? scene->depth_front : VSH_UQ15_ONE;
    plan->depth_back = (n.effects & VSH_EFFECT_DEPTH_CUE) ? scene->depth_back : VSH_UQ15_ONE;
    for (l = 0; l < n.lights; ++l) {
        plan->light_phi[l] = codes.phi[l];
        plan->light_theta[l] = codes.theta[l];
        plan->half_phi[l] = codes.half_phi[l];
        plan->half_theta[l] = codes.half_theta[l];
    }

    switch (n.family) {
    case VSH_PLAN_AMBIENT:
        build_ambient_rgba(scene, &n, w);
        plan->ambient_rgba = w;
        w += p.ambient_rgba;
        break;
    case VSH_PLAN_DIFFUSE1: {
        vsh_shader_config c;
        build_rgba(scene, &n, w);
        c.lut = NULL;
        c.lut_bytes = 0;
        c.kernel = (vsh_kernel)scene->layout; /* the table kernels share the layouts' numbers */
        c.layout = scene->layout;
        c.tables = scene->tables;
        c.table_bytes = scene->table_bytes;
        c.materials = w;
        c.material_bytes = p.rgba * 4u;
        c.n_materials = scene->n_materials;
        c.sides = scene->sides;
        if ((st = vsh_shader_init(&plan->shader, &c)) != VSH_OK)
            return st;
        {
            vsh_light light;
            light.phi = plan->light_phi[0];
            light.theta = plan->light_theta[0];
            (void)vsh_shader_set_light(&plan->shader, light);
        }
        w += p.rgba;
        break;
    }
    case VSH_PLAN_LANES:
        build_lanes(scene, &n, plan, w, &p);
        w += p.ambient_lanes + p.diffuse + p.specular;
        break;
    }
    if (n.effects & VSH_EFFECT_OPACITY) {
        build_opacity(scene, &n, (uint8_t *)w);
        plan->opacity = (const uint8_t *)w;
    }
    plan->kernel = kernel;
    return VSH_OK;
}

vsh_status vsh_plan_shade(const vsh_plan *plan, const uint32_t *voxels, uint32_t *rgba, size_t n)
{
    if (plan == NULL || voxels == NULL || rgba == NULL)
        return VSH_ERR_NULL;
    if (plan->family == VSH_PLAN_DIFFUSE1)
        return vsh_shade(&plan->shader, voxels, rgba, n);
    if (plan->kernel == NULL)
        return VSH_ERR_NULL;
    plan->kernel(plan, voxels, rgba, n);
    return VSH_OK;
}

vsh_uq15 vsh_plan_depth_factor(const vsh_plan *plan, uint32_t k, uint32_t n_slices)
{
    int32_t front, back;
    if (plan == NULL)
        return VSH_UQ15_ONE;
    if (n_slices < 2u || n_slices > 65536u || k >= n_slices)
        return (vsh_uq15)plan->depth_front; /* <= VSH_UQ15_ONE (vsh_plan_build checks) */
    front = (int32_t)plan->depth_front;
    back = (int32_t)plan->depth_back;
    /* |back - front| <= 2^15 and k < 2^16: the product fits int32; the result lies between
       front and back, both <= VSH_UQ15_ONE, so it fits vsh_uq15 */
    return (vsh_uq15)(front + (back - front) * (int32_t)k / (int32_t)(n_slices - 1u));
}

vsh_status vsh_plan_set_opacity(vsh_plan *plan, const uint8_t *table, size_t bytes)
{
    if (plan == NULL || table == NULL)
        return VSH_ERR_NULL;
    if (plan->opacity == NULL || (plan->effects & VSH_EFFECT_OPACITY) == 0u)
        return VSH_ERR_RANGE;
    if (bytes < ((size_t)plan->material_mask + 1u) * 256u)
        return VSH_ERR_SIZE;
    plan->opacity = table;
    return VSH_OK;
}
