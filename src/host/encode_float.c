/* encode_float.c - the float gradient encoder and float normalization (host only). */
#include <math.h>

#include "volshade/host.h"
#include "volshade/voxel.h"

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
        *theta = 0u;
        return VSH_OK;
    }
    {
        double p = floor(atan2(rho, gz) * 256.0 / PI);
        double t = floor(atan2(gy, gx) * 128.0 / PI + 0.5);
        *phi = p < 0.0 ? 0u : p > 255.0 ? 255u : (uint32_t)p;
        *theta = (uint32_t)((int32_t)t & 255);
    }
    return VSH_OK;
}

/* The scalar at linear index i, offset so the type's minimum is 0. */
static int32_t sample(const vsh_volume *v, size_t i)
{
    switch (v->type) {
    case VSH_SCALAR_U8: return (int32_t)((const uint8_t *)v->data)[i];
    case VSH_SCALAR_S8: return (int32_t)((const int8_t *)v->data)[i] + 128;
    case VSH_SCALAR_U16: return (int32_t)((const uint16_t *)v->data)[i];
    case VSH_SCALAR_S16: return (int32_t)((const int16_t *)v->data)[i] + 32768;
    }
    return 0;
}

/* Walks every voxel of a checked volume: gradient, material, then visit(). */
typedef void (*voxel_visit)(void *ctx, size_t i, const int32_t g[3], uint32_t material);

static vsh_status walk(const vsh_volume *volume, const vsh_normalize_params *params, size_t out_count,
                       voxel_visit visit, void *ctx)
{
    size_t n, i = 0;
    uint32_t x, y, z;
    vsh_status st;
    if (volume == NULL || params == NULL || params->classify == NULL || volume->data == NULL)
        return VSH_ERR_NULL;
    st = vsh_volume_voxels(volume, &n);
    if (st != VSH_OK)
        return st;
    if (vsh_classify_map_length(volume->type, params->classify_shift) == 0u || params->mag_shift > VSH_MAG_SHIFT_MAX)
        return VSH_ERR_RANGE;
    if (out_count < n)
        return VSH_ERR_SIZE;
    for (z = 0; z < volume->nz; ++z)
        for (y = 0; y < volume->ny; ++y)
            for (x = 0; x < volume->nx; ++x, ++i) {
                int32_t g[3];
                st = vsh_gradient(volume, params->weight, x, y, z, g);
                if (st != VSH_OK)
                    return st;
                visit(ctx, i, g, params->classify[(uint32_t)sample(volume, i) >> params->classify_shift]);
            }
    return VSH_OK;
}

struct pack_ctx { uint32_t *out; uint32_t mag_shift; };

static void visit_pack(void *ctx, size_t i, const int32_t g[3], uint32_t material)
{
    struct pack_ctx *c = ctx;
    uint32_t mag, phi, theta;
    (void)vsh_encode_gradient_float(g, c->mag_shift, &mag, &phi, &theta);
    c->out[i] = vsh_voxel_pack(material, mag, phi, theta);
}

vsh_status vsh_normalize_float(const vsh_volume *volume, const vsh_normalize_params *params,
                               uint32_t *out, size_t out_count)
{
    struct pack_ctx c;
    if (out == NULL || params == NULL)
        return VSH_ERR_NULL;
    c.out = out;
    c.mag_shift = params->mag_shift;
    return walk(volume, params, out_count, visit_pack, &c);
}

struct normal_ctx { vsh_float_voxel *f; vsh_trad_voxel *q; uint32_t mag_shift; };

static void visit_normal(void *ctx, size_t i, const int32_t g[3], uint32_t material)
{
    struct normal_ctx *c = ctx;
    double len = sqrt((double)g[0] * g[0] + (double)g[1] * g[1] + (double)g[2] * g[2]);
    uint32_t mag, phi, theta;
    int a;
    (void)vsh_encode_gradient_float(g, c->mag_shift, &mag, &phi, &theta);
    for (a = 0; a < 3; ++a) {
        double n = len > 0.0 ? g[a] / len : 0.0;
        if (c->f != NULL)
            c->f[i].n[a] = (float)n;
        if (c->q != NULL)
            c->q[i].n[a] = (vsh_q15)lround(n * 32767.0);
    }
    if (c->f != NULL) {
        c->f[i].material = (uint8_t)material;
        c->f[i].magnitude = (uint8_t)mag;
    }
    if (c->q != NULL) {
        c->q[i].material = (uint8_t)material;
        c->q[i].magnitude = (uint8_t)mag;
    }
}

vsh_status vsh_trad_voxels_float(const vsh_volume *volume, const vsh_normalize_params *params,
                                 vsh_float_voxel *out, size_t out_count)
{
    struct normal_ctx c;
    if (out == NULL || params == NULL)
        return VSH_ERR_NULL;
    c.f = out;
    c.q = NULL;
    c.mag_shift = params->mag_shift;
    return walk(volume, params, out_count, visit_normal, &c);
}

vsh_status vsh_trad_voxels_q15(const vsh_volume *volume, const vsh_normalize_params *params,
                               vsh_trad_voxel *out, size_t out_count)
{
    struct normal_ctx c;
    if (out == NULL || params == NULL)
        return VSH_ERR_NULL;
    c.f = NULL;
    c.q = out;
    c.mag_shift = params->mag_shift;
    return walk(volume, params, out_count, visit_normal, &c);
}
