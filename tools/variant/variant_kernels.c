/* variant_kernels.c - one configuration's shading kernels, one per layout and the LUT, specialised per sidedness.
 *
 * in: voxel words of the configuration (variant.h); tables: entries in Q1.Q
 * (Q = 14 for 16-bit, 6 for 8-bit entries), |E| <= 2^Q; accumulator: F + G
 * in int32 (cannot wrap: |F + G| <= 2^(Q+1)), clamped to [-2^Q, 2^Q], sides
 * (one: max(0, .), two: |.|), magnitude code 0 -> N.L = 0; level: N.L
 * rounded to the material table's 2^B + 1 levels (B = VSH_OPT_NL_BITS; Q1.6
 * is shifted up exactly); out: the material table's RGBA8 word.  No
 * multiplication per voxel: the kernels hold none (the row offset of the
 * material table is (row << B) + row).  Compiled again with VSHV_TRACE_MEM
 * for the address-traced copies.
 */
#include "variant_config.h"
#include "variant_index.h"

#define VSHV_DEFINE_KERNEL(NAME, NL)                                                               \
    static VSHV_ALWAYS_INLINE void NAME##_run(const vshv_shader *s, const uint32_t *in, uint32_t *out, \
                                              size_t n, int two_sided)                              \
    {                                                                                               \
        const vshv_entry *tables = (const vshv_entry *)s->tables;                                   \
        const uint32_t *materials = s->materials;                                                   \
        const uint32_t mask = s->material_mask;                                                     \
        const uint32_t pl = s->light_phi, tl = s->light_theta;                                      \
        size_t i;                                                                                   \
        (void)pl;                                                                                   \
        (void)tl;                                                                                   \
        for (i = 0; i < n; ++i) {                                                                   \
            uint32_t w = VSHV_LD(&in[i]);                                                           \
            uint32_t p = (w >> VSHV_PHI_SHIFT) & VSHV_CODE_MASK;                                    \
            uint32_t t = w & VSHV_CODE_MASK;                                                        \
            int32_t raw = NL;                                                                       \
            (void)p;                                                                                \
            (void)t;                                                                                \
            VSHV_ST(&out[i], vshv_shade_word(vshv_voxel_nl(raw, w, two_sided), w, materials, mask)); \
        }                                                                                           \
    }                                                                                               \
    void VSHV_KERNEL_NAME(NAME)(const vshv_shader *s, const uint32_t *in, uint32_t *out, size_t n)  \
    {                                                                                               \
        if (s->sides == VSH_TWO_SIDED)                                                              \
            NAME##_run(s, in, out, n, 1);                                                           \
        else                                                                                        \
            NAME##_run(s, in, out, n, 0);                                                           \
    }

VSHV_DEFINE_KERNEL(kernel_paper768, vshv_nl_paper768(tables, pl, tl, p, t))
VSHV_DEFINE_KERNEL(kernel_paper128, vshv_nl_paper128(tables, pl, tl, p, t))
VSHV_DEFINE_KERNEL(kernel_quarter, vshv_nl_quarter(tables, pl, tl, p, t))
VSHV_DEFINE_KERNEL(kernel_lut, (int32_t)VSHV_LD(&tables[w & (VSHV_N * VSHV_N - 1u)]))

#if defined(VSHV_TRACE_MEM)
const vshv_kernel_set VSHV_NAME(traced_kernels) = {
    { VSHV_NAME(kernel_paper768_traced), VSHV_NAME(kernel_paper128_traced), VSHV_NAME(kernel_quarter_traced),
      VSHV_NAME(kernel_lut_traced) }
};
#else
const vshv_kernel_set VSHV_NAME(kernels) = {
    { VSHV_NAME(kernel_paper768), VSHV_NAME(kernel_paper128), VSHV_NAME(kernel_quarter), VSHV_NAME(kernel_lut) }
};
#endif
