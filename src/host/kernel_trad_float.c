/* kernel_trad_float.c - the traditional float shading kernel (host only, host.h).
 *
 * in: float unit normal; N.L = n . l (3 multiplications), sides, clamp to 1;
 * per channel min(colour, KaC + KdC * N.L) (3 multiplications), rounded to
 * 8 bits.  6 multiplications per voxel, each through VSH_MUL; every memory
 * access through VSH_LD / VSH_ST.
 */
#include "volshade/host.h"
#include "../internal.h"

static inline void run_trad_float(const vsh_trad_float_shader *s, const vsh_float_voxel *in, uint32_t *out,
                                  size_t n, int two_sided)
{
    const float lx = s->l[0], ly = s->l[1], lz = s->l[2];
    const vsh_trad_float_material *materials = s->materials;
    const uint32_t mask = s->material_mask;
    size_t i;
    for (i = 0; i < n; ++i) {
        const vsh_float_voxel *v = &in[i];
        const vsh_trad_float_material *m = &materials[VSH_LD(&v->material) & mask];
        float d = VSH_MUL(VSH_LD(&v->n[0]), lx) + VSH_MUL(VSH_LD(&v->n[1]), ly) + VSH_MUL(VSH_LD(&v->n[2]), lz);
        uint32_t word = VSH_LD(&m->alpha);
        int c;
        if (d < 0.0f)
            d = two_sided ? -d : 0.0f;
        if (d > 1.0f)
            d = 1.0f;
        for (c = 0; c < 3; ++c) {
            float ch = VSH_LD(&m->ka_col[c]) + VSH_MUL(VSH_LD(&m->kd_col[c]), d);
            float limit = VSH_LD(&m->limit[c]);
            if (ch > limit)
                ch = limit;
            word |= (uint32_t)(ch + 0.5f) << (c << 3);
        }
        VSH_ST(&out[i], word);
    }
}

vsh_status VSH_VARIANT(vsh_shade_trad_float)(const vsh_trad_float_shader *s, const vsh_float_voxel *voxels,
                                             uint32_t *rgba, size_t n)
{
    if (s == NULL || voxels == NULL || rgba == NULL)
        return VSH_ERR_NULL;
    if (s->sides == VSH_TWO_SIDED)
        run_trad_float(s, voxels, rgba, n, 1);
    else
        run_trad_float(s, voxels, rgba, n, 0);
    return VSH_OK;
}
