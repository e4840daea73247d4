/* light.c - directional light: codes from a vector, and back to a Q1.14 vector. */
#include "volshade/light.h"
#include "volshade/normalize.h"
#include "volshade/tables.h"
#include "internal.h"

#define LIGHT_LIMIT (1L << 24)

vsh_status vsh_light_from_codes(uint32_t phi, uint32_t theta, vsh_light *light)
{
    if (light == NULL)
        return VSH_ERR_NULL;
    if (phi > 255u || theta > 255u)
        return VSH_ERR_RANGE;
    light->phi = (uint8_t)phi;
    light->theta = (uint8_t)theta;
    return VSH_OK;
}

vsh_status vsh_light_from_vector(int32_t x, int32_t y, int32_t z, vsh_light *light)
{
    int32_t g[3];
    uint32_t mag, phi, theta;
    vsh_status st;
    if (light == NULL)
        return VSH_ERR_NULL;
    if (x < -LIGHT_LIMIT || x > LIGHT_LIMIT || y < -LIGHT_LIMIT || y > LIGHT_LIMIT
        || z < -LIGHT_LIMIT || z > LIGHT_LIMIT)
        return VSH_ERR_RANGE;
    if (x == 0 && y == 0 && z == 0)
        return VSH_ERR_ZERO;
    g[0] = x;
    g[1] = y;
    g[2] = z;
    st = vshi_encode_direction(g, 0u, &mag, &phi, &theta, 0); /* the whole grid, code 0 too (VSH_OPT_ZERO_CODE) */
    if (st != VSH_OK)
        return st;
    return vsh_light_from_codes(phi, theta, light);
}

/* Q30 -> Q14, rounded half up. */
static vsh_q14 q30_to_q14(int32_t v)
{
    return (vsh_q14)((v + (1 << 15)) >> 16);
}

vsh_status vsh_light_vector_q14(const vsh_light *light, vsh_q14 v[3])
{
    int32_t phi2, theta4, sin_phi, cos_phi, sin_theta, cos_theta;
    if (light == NULL || v == NULL)
        return VSH_ERR_NULL;
    /* in units of pi/512: phi = 2p + 1 (the bin centre), theta = 4t */
    phi2 = 2 * (int32_t)light->phi + 1;
    theta4 = 4 * (int32_t)light->theta;
    cos_phi = vsh_cos_q30(phi2);
    sin_phi = vsh_cos_q30(256 - phi2);
    cos_theta = vsh_cos_q30(theta4);
    sin_theta = vsh_cos_q30(256 - theta4);
    v[0] = q30_to_q14(vshi_mul_q30(sin_phi, cos_theta));
    v[1] = q30_to_q14(vshi_mul_q30(sin_phi, sin_theta));
    v[2] = q30_to_q14(cos_phi);
    return VSH_OK;
}
