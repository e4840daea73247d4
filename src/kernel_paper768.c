/* kernel_paper768.c - table shading kernel over the paper's two unfolded tables F and G (786,432 bytes).
 *
 * in: packed voxels (voxel.h); tables: Q1.14 entries, |E| <= 2^14;
 * accumulator: F + G in int32 (cannot wrap: |F + G| <= 2^15), clamped to
 * [-2^14, 2^14]; out: RGBA8 words from the material table.  No
 * multiplication per voxel: VSH_MUL appears nowhere in the kernel.
 * vsh_kernel_paper768_ref is the reference loop (shade_word.h, table_index.h);
 * vsh_kernel_paper768 is the tuned loop (tuned_kernel.h, tuned_index.h) when
 * VSH_OPT_TUNED is 1, the reference loop again when it is 0: same bits.
 */
#include "volshade/shade.h"
#include "internal.h"
#include "shade_word.h"
#include "table_index.h"
#include "tuned_index.h"
#include "tuned_kernel.h"

/* The reference loop: one voxel at a time, table_index.h's F + G and shade_word.h's tail. */
static VSH_ALWAYS_INLINE void paper768_ref(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n, int two_sided)
{
    const uint32_t *materials = s->materials;
    const uint32_t mask = s->material_mask;
    const vsh_q14 *tables = s->tables;
    const uint32_t pl = s->light.phi;
    const uint32_t tl = s->light.theta;
    size_t i;
    for (i = 0; i < n; ++i) {
        const uint32_t w = VSH_LD(&in[i]);
        const int32_t raw = vshi_nl_paper768(tables, pl, tl, vsh_voxel_phi(w), vsh_voxel_theta(w));
        VSH_ST(&out[i], vshi_shade_word(vshi_voxel_nl(raw, w, two_sided), w, materials, mask));
    }
}

void VSH_VARIANT(vsh_kernel_paper768_ref)(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n)
{
    if (s->sides == VSH_TWO_SIDED)
        paper768_ref(s, in, out, n, 1);
    else
        paper768_ref(s, in, out, n, 0);
}

#if VSH_OPT_TUNED
/* VSH_OPT_PAPER768_UNROLL: the block size, set in options.h (default) or with -D */
#if VSH_OPT_PAPER768_UNROLL != 1 && VSH_OPT_PAPER768_UNROLL != 2
#error "VSH_OPT_PAPER768_UNROLL must be 2 (the default) or 1"
#endif
#define PAPER768_STEP VSH_OPT_PAPER768_UNROLL /* every build, the counted and traced ones too */

/* One voxel of the tuned loop: its RGBA8 word. */
static VSH_ALWAYS_INLINE uint32_t paper768_voxel(const vshi_tuned_bases *b, const uint32_t *materials, uint32_t mask,
                                                 uint32_t w, int two_sided)
{
    return vshi_tuned_word(vshi_tuned_level(vshi_tuned_nl_paper768(b, w), w, two_sided), w, materials, mask);
}

/* Blocks of two voxels, both words loaded first, then one voxel at a time;
 * each loop ends on a pointer compare. */
static VSH_ALWAYS_INLINE void paper768_tuned(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n,
                                             int two_sided)
{
    const uint32_t *materials = s->materials;
    const uint32_t mask = s->material_mask;
    const uint32_t *const end = in + n;
    const uint32_t *const body_end = in + (n - n % PAPER768_STEP);
    const vshi_tuned_bases bases = vshi_tuned_bases_of(s);
    if (PAPER768_STEP == 2) {
        for (; in != body_end; in += 2, out += 2) {
            const uint32_t w0 = VSH_LD(&in[0]), w1 = VSH_LD(&in[1]);
            const uint32_t c0 = paper768_voxel(&bases, materials, mask, w0, two_sided);
            const uint32_t c1 = paper768_voxel(&bases, materials, mask, w1, two_sided);
            VSH_ST(&out[0], c0);
            VSH_ST(&out[1], c1);
        }
    }
    for (; in != end; ++in, ++out)
        VSH_ST(out, paper768_voxel(&bases, materials, mask, VSH_LD(in), two_sided));
}

void VSH_VARIANT(vsh_kernel_paper768)(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n)
{
    if (s->sides == VSH_TWO_SIDED)
        paper768_tuned(s, in, out, n, 1);
    else
        paper768_tuned(s, in, out, n, 0);
}
#else
/* VSH_OPT_TUNED = 0: the public kernel is the reference loop. */
void VSH_VARIANT(vsh_kernel_paper768)(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n)
{
    VSH_VARIANT(vsh_kernel_paper768_ref)(s, in, out, n);
}
#endif
