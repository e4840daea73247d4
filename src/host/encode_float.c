/* encode_float.c - the float gradient encoder, float normalization, and the
 * exact unit normals of the traditional kernels (host only). */
#include <math.h>

#include "volshade/host.h"
#include "volshade/voxel.h"
#include "../normalize_internal.h"

#define GRAD_LIMIT 33554432.0 /* 2^25, as the integer encoder */
#define PI 3.14159265358979323846

vsh_status vsh_encode_gradient_float(const int32_t g[3], uint32_t mag_shift,
                                     uint32_t *magnitude, uint32_t *phi, uint32_t *theta)
{
    double gx, gy, gz, rho, len, code;
    if (g == NULL || magnitude == NULL || phi == NULL || theta == NULL)
        return VSH_ERR_NULL;
    if (mag_shift > VSH_MAG_SHIFT_MAX)
        return VSH_ERR_RANGE;
    gx = g[0];
    gy = g[1];
    gz = g[2];
    if (fabs(gx) > GRAD_LIMIT || fabs(gy) > GRAD_LIMIT || fabs(gz) > GRAD_LIMIT)
        return VSH_ERR_RANGE;
    if (gx == 0.0 && gy == 0.0 && gz == 0.0) {
        *magnitude = *phi = *theta = 0u;
        return VSH_OK;
    }
    rho = sqrt(gx * gx + gy * gy);
    len = sqrt(gx * gx + gy * gy + gz * gz); /* exact squares: |g| < 2^26 */
    code = floor(len / ldexp(1.0, (int)mag_shift + 1) + 0.5);
    *magnitude = code < 1.0 ? 1u : code > 255.0 ? 255u : (uint32_t)code;
    if (rho == 0.0) { /* on the z axis: no azimuth to take */
        *phi = gz > 0.0 ? 0u : 255u;
        *theta = (VSH_OPT_ZERO_CODE && gz > 0.0) ? 1u : 0u; /* code 0 reserved (options.h) */
        return VSH_OK;
    }
    {
        double p = floor(atan2(rho, gz) * 256.0 / PI);
        double t = floor(atan2(gy, gx) * 128.0 / PI + 0.5);
        *phi = p < 0.0 ? 0u : p > 255.0 ? 255u : (uint32_t)p;
        /* phi exactly on a bin edge (pi/4, pi/2, 3pi/4): the upper bin, exactly */
        if (gz == 0.0)
            *phi = 128u;
        else if (gx * gx + gy * gy == gz * gz)
            *phi = gz > 0.0 ? 64u : 192u;
        *theta = (uint32_t)((int32_t)t & 255);
        if (VSH_OPT_ZERO_CODE && *phi == 0u && *theta == 0u) /* code 0 reserved: the side of the azimuth */
            *theta = gy >= 0.0 ? 1u : 255u;
    }
    return VSH_OK;
}

vsh_status vsh_normalize_float(const vsh_volume *volume, const vsh_normalize_params *params,
                               uint32_t *out, size_t out_count)
{
    if (volume == NULL)
        return VSH_ERR_NULL;
    if (volume->nz == 0u)
        return VSH_ERR_RANGE;
    return vshi_normalize_slab_with(volume, params, 0u, volume->nz, out, out_count, vsh_encode_gradient_float);
}

/* Exact unit normals into either output (the other NULL). */
static vsh_status trad_voxels(const vsh_volume *volume, const vsh_normalize_params *params, size_t out_count,
                              vsh_float_voxel *f, vsh_trad_voxel *q)
{
    size_t n, i = 0;
    uint32_t x, y, z;
    vsh_status st = vshi_check_normalize(volume, params, out_count, &n);
    if (st != VSH_OK)
        return st;
    for (z = 0; z < volume->nz; ++z)
        for (y = 0; y < volume->ny; ++y)
            for (x = 0; x < volume->nx; ++x, ++i) {
                int32_t g[3], g_enc[3];
                uint32_t mag, phi, theta, material = vshi_classify(volume, params, i);
                double len;
                int a;
                vshi_gradient_at(volume, params->weight_q8, x, y, z, g);
                (void)vsh_encode_gradient_float(g_enc, vshi_encoder_input(g, params->mag_shift, g_enc), &mag, &phi,
                                                &theta);
                len = sqrt((double)g[0] * g[0] + (double)g[1] * g[1] + (double)g[2] * g[2]);
                for (a = 0; a < 3; ++a) {
                    double c = len > 0.0 ? -g[a] / len : 0.0; /* the normal is -grad f */
                    if (f != NULL)
                        f[i].n[a] = (float)c;
                    else
                        q[i].n[a] = (vsh_q15)lround(c * 32767.0);
                }
                if (f != NULL) {
                    f[i].material = (uint8_t)material;
                    f[i].magnitude = (uint8_t)mag;
                } else {
                    q[i].material = (uint8_t)material;
                    q[i].magnitude = (uint8_t)mag;
                }
            }
    return VSH_OK;
}

vsh_status vsh_trad_voxels_float(const vsh_volume *volume, const vsh_normalize_params *params,
                                 vsh_float_voxel *out, size_t out_count)
{
    if (out == NULL)
        return VSH_ERR_NULL;
    return trad_voxels(volume, params, out_count, out, NULL);
}

vsh_status vsh_trad_voxels_q15(const vsh_volume *volume, const vsh_normalize_params *params,
                               vsh_trad_voxel *out, size_t out_count)
{
    if (out == NULL)
        return VSH_ERR_NULL;
    return trad_voxels(volume, params, out_count, NULL, out);
}
