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
 */
#include "volshade/shade.h"
#include "internal.h"
#include "shade_word.h"
#include "tuned_kernel.h"

#define LUT_REF_SETUP const vsh_q14 *lut = s->lut;
#define LUT_REF_NL (int32_t)VSH_LD(&lut[vsh_voxel_normal_code(w)])

VSHI_DEFINE_KERNEL(vsh_kernel_lut_ref, LUT_REF_SETUP, LUT_REF_NL)

#if VSH_OPT_TUNED
#ifndef LUT_UNROLL
#define LUT_UNROLL 4 /* voxels per iteration of the tuned loops */
#endif
/* LUT entries are clamped to [-2^14, 2^14] (set_light), inside the tuned tail's range. */
#define LUT_LEVEL(w) vshi_tuned_level((int32_t)VSH_LD(&lut[(w) & 0xFFFFu]), (w), two_sided)
VSHI_DEFINE_TUNED_LOOP(lut_tuned, LUT_UNROLL, const vsh_q14 *lut = s->lut;, LUT_LEVEL, vshi_tuned_word)

/* The level table already holds the sided, rounded level as a byte offset in
 * the material row: only the zero-gradient rule is left. */
#define LUT_LEVELS_LEVEL(w) ((uint32_t)VSH_LD(&levels[(w) & 0xFFFFu]) & vshi_gradient_mask(w))
VSHI_DEFINE_TUNED_LOOP(lut_levels_tuned, LUT_UNROLL, const uint16_t *levels = s->lut_levels;, LUT_LEVELS_LEVEL,
                       vshi_tuned_word_at)

void VSH_VARIANT(vsh_kernel_lut)(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n)
{
    if (s->lut_levels != NULL)
        lut_levels_tuned(s, in, out, n, 0);
    else if (s->sides == VSH_TWO_SIDED)
        lut_tuned(s, in, out, n, 1);
    else
        lut_tuned(s, in, out, n, 0);
}
#else
VSHI_DEFINE_KERNEL(vsh_kernel_lut, LUT_REF_SETUP, LUT_REF_NL)
#endif
