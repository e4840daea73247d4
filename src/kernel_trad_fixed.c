/* kernel_trad_fixed.c - the traditional fixed-point shading kernel (trad.h).
 *
 * in: Q15 unit normal per voxel, light Q1.14; products Q1.29, summed in int32
 * (|sum| < 3 * 2^29: cannot overflow for any input); N.L after sides clamped
 * to 2^29 and rounded to Q15 (0 .. 2^15); per channel, uint32:
 * KaC (Q23) + KdC (Q8) * N.L (Q15) <= 2^31 + 2^31, clamped to colour (Q23),
 * rounded to 8 bits.  6 multiplications per voxel, each through VSH_MUL;
 * every memory access through VSH_LD / VSH_ST.
 */
#include "volshade/trad.h"
#include "internal.h"

static inline void run_trad(const vsh_trad_shader *s, const vsh_trad_voxel *in, uint32_t *out, size_t n,
                            int two_sided)
{
    const int32_t lx = s->l[0], ly = s->l[1], lz = s->l[2];
    const vsh_trad_material *materials = s->materials;
    const uint32_t mask = s->material_mask;
    size_t i;
    for (i = 0; i < n; ++i) {
        const vsh_trad_voxel *v = &in[i];
        const vsh_trad_material *m = &materials[VSH_LD(&v->material) & mask];
        int32_t d = VSH_MUL((int32_t)VSH_LD(&v->n[0]), lx) + VSH_MUL((int32_t)VSH_LD(&v->n[1]), ly)
                  + VSH_MUL((int32_t)VSH_LD(&v->n[2]), lz);
        uint32_t nl, word = VSH_LD(&m->alpha);
        int c;
        if (d < 0)
            d = two_sided ? -d : 0;
        if (d > (1 << 29))
            d = 1 << 29;
        nl = ((uint32_t)d + (1u << 13)) >> 14; /* Q15 */
        for (c = 0; c < 3; ++c) {
            uint32_t ch = VSH_LD(&m->ka_col[c]) + VSH_MUL(VSH_LD(&m->kd_col[c]), nl);
            uint32_t limit = VSH_LD(&m->limit[c]);
            if (ch > limit)
                ch = limit;
            word |= ((ch + (1u << 22)) >> 23) << (c << 3);
        }
        VSH_ST(&out[i], word);
    }
}

vsh_status VSH_VARIANT(vsh_shade_trad_fixed)(const vsh_trad_shader *s, const vsh_trad_voxel *voxels,
                                             uint32_t *rgba, size_t n)
{
    if (s == NULL || voxels == NULL || rgba == NULL)
        return VSH_ERR_NULL;
    if (s->sides == VSH_TWO_SIDED)
        run_trad(s, voxels, rgba, n, 1);
    else
        run_trad(s, voxels, rgba, n, 0);
    return VSH_OK;
}
