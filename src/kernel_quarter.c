/* kernel_quarter.c - table shading kernel over one table Q[129][129], phi folded about pi/2 with
 * the sign applied and delta-theta folded about pi (33,282 bytes).
 *
 * in: packed voxels (voxel.h); tables: Q1.14 entries, |E| <= 2^14;
 * accumulator: F + G in int32 (cannot wrap: |F + G| <= 2^15), clamped to
 * [-2^14, 2^14]; out: RGBA8 words from the material table.  No
 * multiplication per voxel: VSH_MUL appears nowhere in the kernel.
 * vsh_kernel_quarter_ref is the reference loop (shade_word.h, table_index.h);
 * vsh_kernel_quarter is the tuned loop (tuned_kernel.h, tuned_index.h: the
 * row folds read from a constant 767-word table generated at build time, the
 * column fold branch-free) when VSH_OPT_TUNED is 1, the reference loop again
 * when it is 0: same bits.
 */
#include "volshade/shade.h"
#include "internal.h"
#include "shade_word.h"
#include "table_index.h"
#include "tuned_index.h"
#include "tuned_kernel.h"

/* The reference loop: one voxel at a time, table_index.h's F + G and shade_word.h's tail. */
static VSH_ALWAYS_INLINE void quarter_ref(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n, int two_sided)
{
    const uint32_t *materials = s->materials;
    const uint32_t mask = s->material_mask;
    const vsh_q14 *tables = s->tables;
    const uint32_t pl = s->light.phi;
    const uint32_t tl = s->light.theta;
    size_t i;
    for (i = 0; i < n; ++i) {
        const uint32_t w = VSH_LD(&in[i]);
        const int32_t raw = vshi_nl_quarter(tables, pl, tl, vsh_voxel_phi(w), vsh_voxel_theta(w));
        VSH_ST(&out[i], vshi_shade_word(vshi_voxel_nl(raw, w, two_sided), w, materials, mask));
    }
}

void VSH_VARIANT(vsh_kernel_quarter_ref)(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n)
{
    if (s->sides == VSH_TWO_SIDED)
        quarter_ref(s, in, out, n, 1);
    else
        quarter_ref(s, in, out, n, 0);
}

#if VSH_OPT_TUNED
/* The tuned loop's row folds, constant for every light and table: 767 words, 3,068 bytes of
 * .rodata, written at build time by tools/gentables from vshi_quarter_fold_entry (tuned_index.h,
 * which says what entry i is) into the build folder's gen/ (a plain const table: an init step would
 * move it to RAM and add a test per call).  tests/test_tracemem.c checks every entry against that
 * definition; tests/test_tuned.c (its lights at phi 0 and 255 take every entry) compares the
 * kernel's words with the reference loop's. */
#include "vsh_quarter_folds.h"

/* The kernel reads the fold table's address through this volatile pointer, once per call (one
 * load, 4 bytes of .data).  Without it gcc 12 -O2 for MIPS I keeps the table's address and each
 * per-call offset in two registers and adds them again for every fold read: the one-sided block
 * of 2 voxels is 111 instructions instead of 107 (executed, the clamp never taken: 54.5 instead
 * of 52.5 a voxel), the two-sided 109 instead of 106, the one-voxel tail 56 instead of 54.
 * Measured again with the generated table (25 Dec, loop lengths in objdump of the r3000-be
 * object): the same 107 / 106 / 54 with it, 111 / 109 / 56 without. */
static const uint32_t *const volatile quarter_folds_f = quarter_fold_table;

/* VSH_OPT_QUARTER_UNROLL: the block size, set in options.h (default) or with -D */
#if VSH_OPT_QUARTER_UNROLL != 1 && VSH_OPT_QUARTER_UNROLL != 2
#error "VSH_OPT_QUARTER_UNROLL must be 2 (the default) or 1"
#endif
#define QUARTER_STEP VSH_OPT_QUARTER_UNROLL /* every build, the counted and traced ones too */

/* One voxel of the tuned loop: its RGBA8 word. */
static VSH_ALWAYS_INLINE uint32_t quarter_voxel(const vshi_quarter_folds *folds, const uint32_t *materials, uint32_t mask,
                                                uint32_t w, int two_sided)
{
    return vshi_tuned_word(vshi_tuned_level(vshi_tuned_nl_quarter(folds, w), w, two_sided), w, materials, mask);
}

/* Blocks of two voxels, both words loaded first, then one voxel at a time;
 * each loop ends on a pointer compare.  Per voxel: F's and G's fold words, F's and G's entries,
 * the material word (tuned_index.h, tuned_kernel.h), in that order. */
static VSH_ALWAYS_INLINE void quarter_tuned(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n,
                                            int two_sided)
{
    const uint32_t *materials = s->materials;
    const uint32_t mask = s->material_mask;
    const uint32_t *const end = in + n;
    const uint32_t *const body_end = in + (n - n % QUARTER_STEP);
    const uint32_t *const folds_f = quarter_folds_f, *const folds_g = folds_f + 256;
    vshi_quarter_folds folds;
    folds.q = (const unsigned char *)(const void *)s->tables;
    folds.q256 = folds.q + 256;
    folds.f = (const unsigned char *)(const void *)(folds_f + s->light.phi + 255u);
    folds.g = (const unsigned char *)(const void *)(folds_g + s->light.phi);
    folds.tl2 = (uint32_t)s->light.theta << 1;
    if (QUARTER_STEP == 2) {
        for (; in != body_end; in += 2, out += 2) {
            const uint32_t w0 = VSH_LD(&in[0]), w1 = VSH_LD(&in[1]);
            const uint32_t c0 = quarter_voxel(&folds, materials, mask, w0, two_sided);
            const uint32_t c1 = quarter_voxel(&folds, materials, mask, w1, two_sided);
            VSH_ST(&out[0], c0);
            VSH_ST(&out[1], c1);
        }
    }
    for (; in != end; ++in, ++out)
        VSH_ST(out, quarter_voxel(&folds, materials, mask, VSH_LD(in), two_sided));
}

void VSH_VARIANT(vsh_kernel_quarter)(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n)
{
    if (s->sides == VSH_TWO_SIDED)
        quarter_tuned(s, in, out, n, 1);
    else
        quarter_tuned(s, in, out, n, 0);
}

#if defined(VSH_TRACE_MEM)
/* The traced build's fold table, for the programs that place its reads (tracemem.h). */
const uint32_t *vsh_trace_quarter_folds(size_t *bytes)
{
    *bytes = sizeof quarter_fold_table;
    return quarter_fold_table;
}
#endif
#else
/* VSH_OPT_TUNED = 0: the public kernel is the reference loop. */
void VSH_VARIANT(vsh_kernel_quarter)(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n)
{
    VSH_VARIANT(vsh_kernel_quarter_ref)(s, in, out, n);
}

#if defined(VSH_TRACE_MEM)
/* The reference loop reads no fold table (tracemem.h). */
const uint32_t *vsh_trace_quarter_folds(size_t *bytes)
{
    *bytes = 0;
    return NULL;
}
#endif
#endif
