/* octa_lut.c - the per-light LUT of N.L for all 65,536 octahedral codes, and binding it to a LUT shader (octa.h). */
#include "volshade/octa.h"
#include "volshade/tables.h"
#include "internal.h"
#include "octa_internal.h"

/* The light's unit vector in Q2.30, as light.c computes it in Q1.14: the
 * direction of its code centres, phi = (2p + 1) pi/512, theta = 4t pi/512. */
static void light_q30(const vsh_light *light, int32_t l[3])
{
    int32_t phi2 = 2 * (int32_t)light->phi + 1;
    int32_t theta4 = 4 * (int32_t)light->theta;
    int32_t sin_phi = vsh_cos_q30(256 - phi2);
    l[0] = vshi_mul_q30(sin_phi, vsh_cos_q30(theta4));
    l[1] = vshi_mul_q30(sin_phi, vsh_cos_q30(256 - theta4));
    l[2] = vsh_cos_q30(phi2);
}

/* Q60 dot product -> Q1.14, rounded half up, clamped to [-2^14, 2^14]. */
static vsh_q14 entry_of(int64_t dot)
{
    int64_t e = (dot + ((int64_t)1 << 45)) >> 46;
    if (e > VSH_Q14_ONE)
        e = VSH_Q14_ONE;
    if (e < -VSH_Q14_ONE)
        e = -VSH_Q14_ONE;
    return (vsh_q14)e;
}

static uint32_t code_of(int32_t su, int32_t sv)
{
    return ((uint32_t)(su + 128) << 8) | (uint32_t)(sv + 128);
}

vsh_status vsh_octa_lut_build(const vsh_light *light, vsh_q14 *lut, size_t bytes)
{
    int32_t l[3];
    int32_t a, b, k;
    if (light == NULL || lut == NULL)
        return VSH_ERR_NULL;
    if (bytes < VSH_LUT_BYTES)
        return VSH_ERR_SIZE;
    if (!VSH_IS_ALIGNED(lut, 2))
        return VSH_ERR_ALIGN;
    light_q30(light, l);
    /* Every code's vector is (+-a, +-b, +-z) with a + b + z = 127: one inverse
     * length per (a, b), then the four signs of (x, y) in the upper hemisphere
     * (code (+-a, +-b)) and, when z > 0, in the lower one (code
     * (+-(127 - b), +-(127 - a)); at z = 0 that is the same code). */
    for (a = 0; a <= VSH_OCTA_STEPS; ++a) {
        for (b = 0; a + b <= VSH_OCTA_STEPS; ++b) {
            int32_t z = VSH_OCTA_STEPS - a - b;
            uint32_t s2 = (uint32_t)(a * a + b * b + z * z);
            int32_t r = (int32_t)((vshi_octa_inv_len_q31(s2) + 1u) >> 1); /* round(2^30 / |c|) */
            int64_t x = (int64_t)(a * r) * l[0];                            /* Q60; a r <= 2^30 + 64 */
            int64_t y = (int64_t)(b * r) * l[1];
            int64_t zz = (int64_t)(z * r) * l[2];
            int sx, sy;
            for (sx = -1; sx <= 1; sx += 2) {
                for (sy = -1; sy <= 1; sy += 2) {
                    int64_t xy = (sx < 0 ? -x : x) + (sy < 0 ? -y : y);
                    lut[code_of(sx * a, sy * b)] = entry_of(xy + zz);
                    lut[code_of(sx * (VSH_OCTA_STEPS - b), sy * (VSH_OCTA_STEPS - a))] = entry_of(xy - zz);
                }
            }
        }
    }
    /* byte 0 is read as byte 1: the row u = 0 (from v = 1 on), then the column v = 0 */
    for (k = 1; k < 256; ++k)
        lut[(uint32_t)k] = lut[(1u << 8) | (uint32_t)k];
    for (k = 0; k < 256; ++k)
        lut[(uint32_t)k << 8] = lut[((uint32_t)k << 8) | 1u];
    return VSH_OK;
}

vsh_status vsh_octa_shader_set_light(vsh_shader *shader, vsh_light light)
{
    vsh_status st;
    if (shader == NULL)
        return VSH_ERR_NULL;
    if (shader->kernel != VSH_KERNEL_LUT)
        return VSH_ERR_LAYOUT;
    if (shader->lut == NULL)
        return VSH_ERR_NULL;
    st = vsh_octa_lut_build(&light, shader->lut, VSH_LUT_BYTES);
    if (st != VSH_OK)
        return st;
    shader->light = light;
    shader->light_set = 1;
    /* An attached level table is derived from the LUT: derive it again. */
    if (shader->lut_levels != NULL)
        return vsh_shader_attach_lut_levels(shader, shader->lut_levels, VSH_LUT_LEVELS_BYTES);
    return VSH_OK;
}
