/* plan_kernels.c - the plan kernels: one loop body, instantiated for every effect set.
 *
 * in: packed voxels; tables: Q1.14 F/G entries (any layout); plan tables:
 * lane words (lanes.h, Q2 colour terms) and opacity bytes.  Per voxel:
 *   opacity  a = opacity[(material << 8) | magnitude]; a == 0 -> write 0, next
 *   ambient  rg, ba = ambient lanes of the material (alpha in ba's high lane)
 *   light l  N.L from the tables at the light's codes (int32 sum, clamped,
 *            sides, zero gradient -> 0) -> level -> add the diffuse lanes;
 *            N.H likewise at the half vector's codes -> add specular lanes
 *   out      lanes clamped to 255 and rounded; alpha from the opacity table
 *            when it is on.
 * No multiplication (row offsets are (row << B) + row), and no test of a
 * disabled effect: the flags are compile-time constants in each
 * instantiation, so a disabled effect's code is not there at all.
 */
#include "volshade/plan.h"
#include "internal.h"
#include "lanes.h"
#include "plan_internal.h"
#include "shade_word.h"
#include "table_index.h"

static VSH_ALWAYS_INLINE int32_t plan_nl(int layout, const vsh_q14 *t, uint32_t pl, uint32_t tl, uint32_t p, uint32_t th)
{
    if (layout == VSH_LAYOUT_PAPER768)
        return vshi_nl_paper768(t, pl, tl, p, th);
    if (layout == VSH_LAYOUT_PAPER128)
        return vshi_nl_paper128(t, pl, tl, p, th);
    return vshi_nl_quarter(t, pl, tl, p, th);
}

/* Level of a raw Q1.14 sum at `bits` of resolution (sides, clamp, zero rule). */
static VSH_ALWAYS_INLINE uint32_t plan_level(int32_t raw, uint32_t zero_mask, int two_sided, int bits)
{
    uint32_t nl = (uint32_t)vshi_sided_nl(raw, two_sided) & zero_mask;
    return (nl + (1u << (13 - bits))) >> (14 - bits);
}

static VSH_ALWAYS_INLINE void plan_body(const vsh_plan *pl, const uint32_t *in, uint32_t *out, size_t n, int layout,
                             int diffuse, int specular, int opacity, int two_sided, int one_light)
{
    const vsh_q14 *tables = pl->tables;
    const uint32_t mask = pl->material_mask;
    const uint32_t lights = one_light ? 1u : pl->n_lights;
    size_t i;
    for (i = 0; i < n; ++i) {
        uint32_t w = VSH_LD(&in[i]);
        uint32_t row = (w >> VSH_VOXEL_MATERIAL_SHIFT) & mask;
        uint32_t mag = (w >> VSH_VOXEL_MAGNITUDE_SHIFT) & 0xFFu;
        uint32_t p = vsh_voxel_phi(w), t = vsh_voxel_theta(w);
        uint32_t zero_mask = 0u - (uint32_t)(mag != 0u);
        uint32_t entry = (row << VSH_OPT_NL_BITS) + row;
        uint32_t spec_entry = (row << VSH_OPT_SPEC_BITS) + row;
        uint32_t alpha = 0, rg, ba, l;
        if (opacity) {
            alpha = VSH_LD(&pl->opacity[(row << 8) | mag]);
            if (alpha == 0u) {
                VSH_ST(&out[i], 0u);
                continue;
            }
        }
        rg = VSH_LD(&pl->ambient_lanes[row << 1]);
        ba = VSH_LD(&pl->ambient_lanes[(row << 1) + 1u]);
        for (l = 0; l < lights; ++l) {
            if (diffuse) {
                uint32_t level = plan_level(plan_nl(layout, tables, pl->light_phi[l], pl->light_theta[l], p, t),
                                            zero_mask, two_sided, VSH_OPT_NL_BITS);
                const uint32_t *e = pl->diffuse_lanes[l] + ((entry + level) << 1);
                rg += VSH_LD(&e[0]);
                ba += VSH_LD(&e[1]);
            }
            if (specular) {
                uint32_t level = plan_level(plan_nl(layout, tables, pl->half_phi[l], pl->half_theta[l], p, t),
                                            zero_mask, two_sided, VSH_OPT_SPEC_BITS);
                const uint32_t *e = pl->specular_lanes[l] + ((spec_entry + level) << 1);
                rg += VSH_LD(&e[0]);
                ba += VSH_LD(&e[1]);
            }
        }
        {
            uint32_t word = vshi_lanes_rgba(rg, ba);
            if (opacity)
                word = (word & 0x00FFFFFFu) | (alpha << 24);
            VSH_ST(&out[i], word);
        }
    }
}

VSH_STATIC_ASSERT(VSH_LAYOUT_PAPER768 == 1 && VSH_LAYOUT_PAPER128 == 2 && VSH_LAYOUT_QUARTER == 3,
                  plan_layout_bits_follow_the_layout_numbers);

/* One instantiation per (layout, diffuse, specular, opacity, sides, one light). */
#define PLAN_KERNEL(NAME, LAYOUT, DIF, SPEC, OPA, TWO, ONE)                                        \
    static void NAME(const vsh_plan *pl, const uint32_t *in, uint32_t *out, size_t n)              \
    {                                                                                              \
        plan_body(pl, in, out, n, LAYOUT, DIF, SPEC, OPA, TWO, ONE);                               \
    }
#define PLAN_KERNELS_SIDES_ONE(P, LAYOUT, DIF, SPEC, OPA)                                          \
    PLAN_KERNEL(P##_s1_l1, LAYOUT, DIF, SPEC, OPA, 0, 1)                                          \
    PLAN_KERNEL(P##_s1_ln, LAYOUT, DIF, SPEC, OPA, 0, 0)                                          \
    PLAN_KERNEL(P##_s2_l1, LAYOUT, DIF, SPEC, OPA, 1, 1)                                          \
    PLAN_KERNEL(P##_s2_ln, LAYOUT, DIF, SPEC, OPA, 1, 0)
#define PLAN_KERNELS_LAYOUT(P, LAYOUT)                                                             \
    PLAN_KERNELS_SIDES_ONE(P##_d, LAYOUT, 1, 0, 0)                                                 \
    PLAN_KERNELS_SIDES_ONE(P##_do, LAYOUT, 1, 0, 1)                                                \
    PLAN_KERNELS_SIDES_ONE(P##_ds, LAYOUT, 1, 1, 0)                                                \
    PLAN_KERNELS_SIDES_ONE(P##_dso, LAYOUT, 1, 1, 1)                                               \
    PLAN_KERNELS_SIDES_ONE(P##_s, LAYOUT, 0, 1, 0)                                                 \
    PLAN_KERNELS_SIDES_ONE(P##_so, LAYOUT, 0, 1, 1)

#define PLAN_ROW(P) { P##_s1_l1, P##_s1_ln, P##_s2_l1, P##_s2_ln }
#define PLAN_ROWS(P) { PLAN_ROW(P##_d), PLAN_ROW(P##_do), PLAN_ROW(P##_ds), PLAN_ROW(P##_dso), PLAN_ROW(P##_s), PLAN_ROW(P##_so) }
#define PLAN_NO_ROW { NULL, NULL, NULL, NULL }
#define PLAN_NO_ROWS { PLAN_NO_ROW, PLAN_NO_ROW, PLAN_NO_ROW, PLAN_NO_ROW, PLAN_NO_ROW, PLAN_NO_ROW }

#if VSH_OPT_PLAN_LAYOUTS & 0x2u /* 1 << VSH_LAYOUT_PAPER768 */
PLAN_KERNELS_LAYOUT(k768, VSH_LAYOUT_PAPER768)
#define ROWS_768 PLAN_ROWS(k768)
#else
#define ROWS_768 PLAN_NO_ROWS
#endif
#if VSH_OPT_PLAN_LAYOUTS & 0x4u /* 1 << VSH_LAYOUT_PAPER128 */
PLAN_KERNELS_LAYOUT(k128, VSH_LAYOUT_PAPER128)
#define ROWS_128 PLAN_ROWS(k128)
#else
#define ROWS_128 PLAN_NO_ROWS
#endif
#if VSH_OPT_PLAN_LAYOUTS & 0x8u /* 1 << VSH_LAYOUT_QUARTER */
PLAN_KERNELS_LAYOUT(kq, VSH_LAYOUT_QUARTER)
#define ROWS_QUARTER PLAN_ROWS(kq)
#else
#define ROWS_QUARTER PLAN_NO_ROWS
#endif

/* [layout - 1][effect set][sides * 2 + many lights]; NULL: layout not built */
static const vsh_plan_fn lane_kernels[3][6][4] = { ROWS_768, ROWS_128, ROWS_QUARTER };

/* Ambient only: no normal lookup. */
static VSH_ALWAYS_INLINE void ambient_body(const vsh_plan *pl, const uint32_t *in, uint32_t *out, size_t n, int opacity)
{
    const uint32_t mask = pl->material_mask;
    size_t i;
    for (i = 0; i < n; ++i) {
        uint32_t w = VSH_LD(&in[i]);
        uint32_t row = (w >> VSH_VOXEL_MATERIAL_SHIFT) & mask;
        uint32_t word = VSH_LD(&pl->ambient_rgba[row]);
        if (opacity) {
            uint32_t alpha = VSH_LD(&pl->opacity[(row << 8) | ((w >> VSH_VOXEL_MAGNITUDE_SHIFT) & 0xFFu)]);
            word = alpha == 0u ? 0u : (word & 0x00FFFFFFu) | (alpha << 24);
        }
        VSH_ST(&out[i], word);
    }
}

static void ambient_plain(const vsh_plan *pl, const uint32_t *in, uint32_t *out, size_t n)
{
    ambient_body(pl, in, out, n, 0);
}

static void ambient_opacity(const vsh_plan *pl, const uint32_t *in, uint32_t *out, size_t n)
{
    ambient_body(pl, in, out, n, 1);
}

#if !defined(VSH_COUNT_MULS) && !defined(VSH_TRACE_MEM)
vsh_plan_fn vshi_plan_kernel(vsh_layout layout, uint32_t effects, int two_sided, int one_light)
#else
static vsh_plan_fn variant_kernel(vsh_layout layout, uint32_t effects, int two_sided, int one_light)
#endif
{
    int d = (effects & VSH_EFFECT_DIFFUSE) != 0u, s = (effects & VSH_EFFECT_SPECULAR) != 0u;
    int o = (effects & VSH_EFFECT_OPACITY) != 0u;
    int set;
    if (!d && !s)
        return o ? ambient_opacity : ambient_plain;
    if (layout < VSH_LAYOUT_FIRST || layout > VSH_LAYOUT_LAST)
        return NULL;
    set = d ? (s ? 2 : 0) + o : 4 + o;
    return lane_kernels[layout - 1][set][(two_sided ? 2 : 0) + (one_light ? 0 : 1)];
}

#if defined(VSH_COUNT_MULS) || defined(VSH_TRACE_MEM)
#include "vsh_instrument/mulcount.h"
#include "vsh_instrument/tracemem.h"

/* vsh_plan_shade with this build's variant of every kernel (host only):
 * vsh_plan_shade_counted / vsh_plan_shade_traced. */
vsh_status VSH_VARIANT(vsh_plan_shade)(const vsh_plan *plan, const uint32_t *voxels, uint32_t *rgba, size_t n)
{
    if (plan == NULL || voxels == NULL || rgba == NULL)
        return VSH_ERR_NULL;
    if (plan->family == VSH_PLAN_DIFFUSE1) {
        switch (plan->layout) {
        case VSH_LAYOUT_PAPER768: VSH_VARIANT(vsh_kernel_paper768)(&plan->shader, voxels, rgba, n); break;
        case VSH_LAYOUT_PAPER128: VSH_VARIANT(vsh_kernel_paper128)(&plan->shader, voxels, rgba, n); break;
        case VSH_LAYOUT_QUARTER: VSH_VARIANT(vsh_kernel_quarter)(&plan->shader, voxels, rgba, n); break;
        }
        return VSH_OK;
    }
    {
        vsh_plan_fn k = variant_kernel(plan->layout, plan->effects, plan->sides == VSH_TWO_SIDED, plan->n_lights == 1u);
        if (k == NULL)
            return VSH_ERR_NULL;
        k(plan, voxels, rgba, n);
    }
    return VSH_OK;
}
#endif
