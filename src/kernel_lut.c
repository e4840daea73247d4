/* kernel_lut.c - per-light LUT kernel (the VolPack / VTK approach).
 *
 * in: packed voxels; LUT: 65,536 Q1.14 entries of clamped N.L for the current
 * light, indexed by the voxel's low 16 bits (its normal code); out: RGBA8
 * words from the material table.  One lookup per voxel and no
 * multiplication; the price is the LUT rebuild at every light move
 * (vsh_shader_set_light: 65,536 entries, additions only).
 * vsh_kernel_lut_ref is the reference loop (shade_word.h).  With
 * VSH_OPT_TUNED = 1, vsh_kernel_lut is the tuned loop (tuned_kernel.h): it
 * reads the shader's optional level table (vsh_shader_attach_lut_levels: per
 * code the material level, sides, clamp and rounding applied by set_light)
 * when one is attached, else the LUT with the tuned tail; same bits either way.
 * On x86-64 hosts vsh_kernel_lut without a level table is the SSE2 loop of
 * src/host/kernel_lut_x86.c (same bits, tests/test_lut_simd.c); with one it is
 * the tuned loop below on every target, which measured faster there than the
 * SSE2 and AVX2 level-table loops (docs/per-voxel-limits.md section 5).  The
 * MIPS targets, the counted and traced builds and VSH_OPT_TUNED = 0 keep these
 * loops for both.
 */
#include "volshade/shade.h"
#include "internal.h"
#include "shade_word.h"
#include "tuned_kernel.h"
#if VSH_OPT_TUNED && defined(__x86_64__) && !defined(VSH_COUNT_MULS) && !defined(VSH_TRACE_MEM)
#include "host/kernel_lut_x86.h" /* x86-64 hosts: the SSE2 LUT loop, same bits (docs/per-voxel-limits.md section 4) */
#define VSHI_LUT_SIMD 1
#endif

/* The reference loop: one voxel at a time, the LUT's N.L and shade_word.h's tail. */
static VSH_ALWAYS_INLINE void lut_ref(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n, int two_sided)
{
    const uint32_t *materials = s->materials;
    const uint32_t mask = s->material_mask;
    const vsh_q14 *lut = s->lut;
    size_t i;
    for (i = 0; i < n; ++i) {
        const uint32_t w = VSH_LD(&in[i]);
        const int32_t raw = (int32_t)VSH_LD(&lut[vsh_voxel_normal_code(w)]);
        VSH_ST(&out[i], vshi_shade_word(vshi_voxel_nl(raw, w, two_sided), w, materials, mask));
    }
}

void VSH_VARIANT(vsh_kernel_lut_ref)(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n)
{
    if (s->sides == VSH_TWO_SIDED)
        lut_ref(s, in, out, n, 1);
    else
        lut_ref(s, in, out, n, 0);
}

#if VSH_OPT_TUNED
/* VSH_OPT_LUT_UNROLL: the block size, set in options.h (default) or with -D */
#if VSH_OPT_LUT_UNROLL != 1 && VSH_OPT_LUT_UNROLL != 4
#error "VSH_OPT_LUT_UNROLL must be 4 (the default) or 1"
#endif
#define LUT_STEP VSH_OPT_LUT_UNROLL /* every build, the counted and traced ones too */

/* One voxel from the LUT: its RGBA8 word.  LUT entries are clamped to
 * [-2^14, 2^14] (set_light), inside the tuned tail's range. */
static VSH_ALWAYS_INLINE uint32_t lut_voxel(const vsh_q14 *lut, const uint32_t *materials, uint32_t mask, uint32_t w,
                                            int two_sided)
{
    const uint32_t level = vshi_tuned_level((int32_t)VSH_LD(&lut[w & 0xFFFFu]), w, two_sided);
    return vshi_tuned_word(level, w, materials, mask);
}

/* One voxel from the level table, which already holds the sided, rounded
 * level as a byte offset in the material row: only the zero-gradient rule is
 * left, and with VSH_OPT_ZERO_CODE = 1 not even that (the zero gradient has
 * code 0 to itself, whose entry is level 0). */
static VSH_ALWAYS_INLINE uint32_t lut_levels_voxel(const uint16_t *levels, const uint32_t *materials, uint32_t mask,
                                                   uint32_t w)
{
#if VSH_OPT_ZERO_CODE
    const uint32_t level_bytes = (uint32_t)VSH_LD(&levels[w & 0xFFFFu]);
#else
    const uint32_t level_bytes = (uint32_t)VSH_LD(&levels[w & 0xFFFFu]) & vshi_gradient_mask(w);
#endif
    return vshi_tuned_word_at(level_bytes, w, materials, mask);
}

/* Blocks of four voxels, their words loaded first, then one voxel at a time;
 * each loop ends on a pointer compare. */
static VSH_ALWAYS_INLINE void lut_tuned(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n, int two_sided)
{
    const uint32_t *materials = s->materials;
    const uint32_t mask = s->material_mask;
    const uint32_t *const end = in + n;
    const uint32_t *const body_end = in + (n - n % LUT_STEP);
    const vsh_q14 *lut = s->lut;
    if (LUT_STEP == 4) {
        for (; in != body_end; in += 4, out += 4) {
            const uint32_t w0 = VSH_LD(&in[0]), w1 = VSH_LD(&in[1]);
            const uint32_t w2 = VSH_LD(&in[2]), w3 = VSH_LD(&in[3]);
            const uint32_t c0 = lut_voxel(lut, materials, mask, w0, two_sided);
            const uint32_t c1 = lut_voxel(lut, materials, mask, w1, two_sided);
            const uint32_t c2 = lut_voxel(lut, materials, mask, w2, two_sided);
            const uint32_t c3 = lut_voxel(lut, materials, mask, w3, two_sided);
            VSH_ST(&out[0], c0);
            VSH_ST(&out[1], c1);
            VSH_ST(&out[2], c2);
            VSH_ST(&out[3], c3);
        }
    }
    for (; in != end; ++in, ++out)
        VSH_ST(out, lut_voxel(lut, materials, mask, VSH_LD(in), two_sided));
}

/* The same loop over the level table (sides already applied). */
static VSH_ALWAYS_INLINE void lut_levels_tuned(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n)
{
    const uint32_t *materials = s->materials;
    const uint32_t mask = s->material_mask;
    const uint32_t *const end = in + n;
    const uint32_t *const body_end = in + (n - n % LUT_STEP);
    const uint16_t *levels = s->lut_levels;
    if (LUT_STEP == 4) {
        for (; in != body_end; in += 4, out += 4) {
            const uint32_t w0 = VSH_LD(&in[0]), w1 = VSH_LD(&in[1]);
            const uint32_t w2 = VSH_LD(&in[2]), w3 = VSH_LD(&in[3]);
            const uint32_t c0 = lut_levels_voxel(levels, materials, mask, w0);
            const uint32_t c1 = lut_levels_voxel(levels, materials, mask, w1);
            const uint32_t c2 = lut_levels_voxel(levels, materials, mask, w2);
            const uint32_t c3 = lut_levels_voxel(levels, materials, mask, w3);
            VSH_ST(&out[0], c0);
            VSH_ST(&out[1], c1);
            VSH_ST(&out[2], c2);
            VSH_ST(&out[3], c3);
        }
    }
    for (; in != end; ++in, ++out)
        VSH_ST(out, lut_levels_voxel(levels, materials, mask, VSH_LD(in)));
}

void VSH_VARIANT(vsh_kernel_lut)(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n)
{
    if (s->lut_levels != NULL)
        lut_levels_tuned(s, in, out, n); /* x86-64 too: 3-27 % less time than SSE2 (per-voxel-limits.md 5) */
#if defined(VSHI_LUT_SIMD)
    else
        vshi_kernel_lut_x86(s, in, out, n); /* 26-36 % less time than the scalar LUT loops below on Zen 4 */
#else
    else if (s->sides == VSH_TWO_SIDED)
        lut_tuned(s, in, out, n, 1);
    else
        lut_tuned(s, in, out, n, 0);
#endif
}
#else
/* VSH_OPT_TUNED = 0: the public kernel is the reference loop. */
void VSH_VARIANT(vsh_kernel_lut)(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n)
{
    VSH_VARIANT(vsh_kernel_lut_ref)(s, in, out, n);
}
#endif
