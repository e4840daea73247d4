/* normalize.c - scalar volume -> normalized voxels, integer-only (normalize.h). */
#include "volshade/normalize.h"
#include "volshade/voxel.h"
#include "internal.h"
#include "normalize_internal.h"

static uint32_t type_bits(vsh_scalar type)
{
    switch (type) {
    case VSH_SCALAR_U8:
    case VSH_SCALAR_S8: return 8;
    case VSH_SCALAR_U16:
    case VSH_SCALAR_S16: return 16;
    }
    return 0;
}

vsh_status vsh_classify_map_length(vsh_scalar type, uint32_t classify_shift, size_t *length)
{
    uint32_t bits = type_bits(type);
    if (length == NULL)
        return VSH_ERR_NULL;
    if (bits == 0u || classify_shift > bits)
        return VSH_ERR_RANGE;
    *length = (size_t)1 << (bits - classify_shift);
    return VSH_OK;
}

vsh_status vsh_volume_voxels(const vsh_volume *volume, size_t *count)
{
    size_t n;
    if (volume == NULL || count == NULL)
        return VSH_ERR_NULL;
    if (type_bits(volume->type) == 0u || volume->nx == 0u || volume->ny == 0u || volume->nz == 0u)
        return VSH_ERR_RANGE;
    n = volume->nx;
    if (volume->ny > SIZE_MAX / n)
        return VSH_ERR_OVERFLOW;
    n *= volume->ny;
    if (volume->nz > SIZE_MAX / n)
        return VSH_ERR_OVERFLOW;
    n *= volume->nz;
    if (n > SIZE_MAX / sizeof(uint32_t)) /* the normalized words must be addressable */
        return VSH_ERR_OVERFLOW;
    *count = n;
    return VSH_OK;
}

int32_t vshi_sample(const vsh_volume *v, size_t i)
{
    switch (v->type) {
    case VSH_SCALAR_U8: return (int32_t)((const uint8_t *)v->data)[i];
    case VSH_SCALAR_S8: return (int32_t)((const int8_t *)v->data)[i] + 128;
    case VSH_SCALAR_U16: return (int32_t)((const uint16_t *)v->data)[i];
    case VSH_SCALAR_S16: return (int32_t)((const int16_t *)v->data)[i] + 32768;
    }
    return 0;
}

/* Doubled derivative along one axis at position a of size n, stride st. */
static int32_t axis_diff(const vsh_volume *v, size_t i, uint32_t a, uint32_t n, size_t st)
{
    if (n == 1u)
        return 0;
    if (a == 0u)
        return 2 * (vshi_sample(v, i + st) - vshi_sample(v, i));
    if (a == n - 1u)
        return 2 * (vshi_sample(v, i) - vshi_sample(v, i - st));
    return vshi_sample(v, i + st) - vshi_sample(v, i - st);
}

/* The samples must be aligned for their type (normalize.h). */
static int data_aligned(const vsh_volume *volume)
{
    return type_bits(volume->type) == 8u || VSH_IS_ALIGNED(volume->data, 2);
}

static int weights_ok(const uint16_t w[3])
{
    int a;
    for (a = 0; a < 3; ++a)
        if (w[a] < 1u || w[a] > VSH_WEIGHT_MAX)
            return 0;
    return 1;
}

/* w_a * difference: |w| <= 2^12, |difference| <= 2 * 65535 < 2^17, so < 2^29. */
void vshi_gradient_at(const vsh_volume *v, const uint16_t w[3], uint32_t x, uint32_t y, uint32_t z, int32_t g[3])
{
    size_t sy = v->nx;
    size_t sz = (size_t)v->nx * v->ny;
    size_t i = (size_t)z * sz + (size_t)y * sy + x;
    g[0] = (int32_t)w[0] * axis_diff(v, i, x, v->nx, 1);
    g[1] = (int32_t)w[1] * axis_diff(v, i, y, v->ny, sy);
    g[2] = (int32_t)w[2] * axis_diff(v, i, z, v->nz, sz);
}

static int filter_ok(vsh_gradient_filter filter)
{
    return filter == VSH_GRADIENT_CENTRAL || filter == VSH_GRADIENT_SOBEL;
}

static void filtered_gradient_at(const vsh_volume *v, const uint16_t w[3], vsh_gradient_filter filter, uint32_t x,
                                 uint32_t y, uint32_t z, int32_t g[3])
{
    if (filter == VSH_GRADIENT_SOBEL)
        vshi_sobel_gradient_at(v, w, x, y, z, g);
    else
        vshi_gradient_at(v, w, x, y, z, g);
}

vsh_status vsh_gradient(const vsh_volume *volume, const uint16_t weight[3],
                        uint32_t x, uint32_t y, uint32_t z, int32_t g[3])
{
    return vsh_gradient_filtered(volume, weight, VSH_GRADIENT_CENTRAL, x, y, z, g);
}

vsh_status vsh_gradient_filtered(const vsh_volume *volume, const uint16_t weight[3], vsh_gradient_filter filter,
                                 uint32_t x, uint32_t y, uint32_t z, int32_t g[3])
{
    size_t n;
    vsh_status st;
    if (volume == NULL || weight == NULL || g == NULL || volume->data == NULL)
        return VSH_ERR_NULL;
    if (!filter_ok(filter))
        return VSH_ERR_RANGE;
    st = vsh_volume_voxels(volume, &n);
    if (st != VSH_OK)
        return st;
    if (x >= volume->nx || y >= volume->ny || z >= volume->nz || !weights_ok(weight))
        return VSH_ERR_RANGE;
    if (!data_aligned(volume))
        return VSH_ERR_ALIGN;
    filtered_gradient_at(volume, weight, filter, x, y, z, g);
    return VSH_OK;
}

/* |v| / 2^e rounded, halves away from zero; e in 0..8. */
static int32_t shift_round(int32_t v, uint32_t e)
{
    uint32_t m = v < 0 ? 0u - (uint32_t)v : (uint32_t)v;
    if (e != 0u)
        m = (m + (1u << (e - 1u))) >> e;
    return v < 0 ? -(int32_t)m : (int32_t)m;
}

uint32_t vshi_encoder_input(const int32_t g_q8[3], uint32_t mag_shift, int32_t g[3])
{
    const int32_t limit = (int32_t)1 << 25;
    uint32_t e = mag_shift > 16u ? mag_shift - 16u : 0u;
    int a;
    for (;;) {
        int fits = 1;
        for (a = 0; a < 3; ++a) {
            g[a] = shift_round(g_q8[a], e);
            if (g[a] > limit || g[a] < -limit)
                fits = 0;
        }
        if (fits || e == 8u) /* |g_q8| < 2^30: e = 5 always fits */
            break;
        e++;
    }
    return mag_shift + 8u - e;
}

vsh_status vsh_gradient_encoder_input(const int32_t g_q8[3], uint32_t mag_shift, int32_t g[3],
                                      uint32_t *encoder_shift)
{
    const int32_t limit = (int32_t)1 << 30;
    int a;
    if (g_q8 == NULL || g == NULL || encoder_shift == NULL)
        return VSH_ERR_NULL;
    if (mag_shift > VSH_MAG_SHIFT_MAX)
        return VSH_ERR_RANGE;
    for (a = 0; a < 3; ++a)
        if (g_q8[a] >= limit || g_q8[a] <= -limit)
            return VSH_ERR_RANGE;
    *encoder_shift = vshi_encoder_input(g_q8, mag_shift, g);
    return VSH_OK;
}

uint32_t vshi_classify(const vsh_volume *volume, const vsh_normalize_params *params, size_t i)
{
    return params->classify[(uint32_t)vshi_sample(volume, i) >> params->classify_shift];
}

static vsh_status check_params(const vsh_volume *volume, const vsh_normalize_params *params, size_t *count)
{
    vsh_status st;
    if (volume == NULL || params == NULL || volume->data == NULL || params->classify == NULL)
        return VSH_ERR_NULL;
    st = vsh_volume_voxels(volume, count);
    if (st != VSH_OK)
        return st;
    if (type_bits(volume->type) < params->classify_shift || !weights_ok(params->weight_q8)
        || params->mag_shift > VSH_MAG_SHIFT_MAX)
        return VSH_ERR_RANGE;
    if (!data_aligned(volume))
        return VSH_ERR_ALIGN;
    return VSH_OK;
}

/* 1 when the words [out, out + words) share a byte with the volume's samples. */
static int out_overlaps_samples(const vsh_volume *volume, size_t voxels, const uint32_t *out, size_t words)
{
    const uintptr_t d0 = (uintptr_t)volume->data, o0 = (uintptr_t)out;
    const uintptr_t d1 = d0 + voxels * (type_bits(volume->type) / 8u), o1 = o0 + words * sizeof(uint32_t);
    return o0 < d1 && d0 < o1;
}

vsh_status vshi_check_normalize(const vsh_volume *volume, const vsh_normalize_params *params,
                                size_t out_count, size_t *count)
{
    vsh_status st = check_params(volume, params, count);
    if (st != VSH_OK)
        return st;
    return out_count < *count ? VSH_ERR_SIZE : VSH_OK;
}

vsh_status vshi_normalize_slab_with(const vsh_volume *volume, const vsh_normalize_params *params,
                                    uint32_t z_begin, uint32_t z_end, uint32_t *out, size_t out_count,
                                    vshi_encoder encode)
{
    return vshi_normalize_slab_filter(volume, params, VSH_GRADIENT_CENTRAL, z_begin, z_end, out, out_count, encode);
}

vsh_status vshi_normalize_slab_filter(const vsh_volume *volume, const vsh_normalize_params *params,
                                      vsh_gradient_filter filter, uint32_t z_begin, uint32_t z_end, uint32_t *out,
                                      size_t out_count, vshi_encoder encode)
{
    size_t n, slice;
    uint32_t x, y, z;
    vsh_status st;
    if (out == NULL)
        return VSH_ERR_NULL;
    st = check_params(volume, params, &n);
    if (st != VSH_OK)
        return st;
    if (z_begin >= z_end || z_end > volume->nz || !filter_ok(filter))
        return VSH_ERR_RANGE;
    slice = (size_t)volume->nx * volume->ny;
    if (out_count < slice * (z_end - z_begin))
        return VSH_ERR_SIZE;
    if (!VSH_IS_ALIGNED(out, 4))
        return VSH_ERR_ALIGN;
    if (out_overlaps_samples(volume, n, out, slice * (z_end - z_begin)))
        return VSH_ERR_RANGE;

    for (z = z_begin; z < z_end; ++z) {
        for (y = 0; y < volume->ny; ++y) {
            for (x = 0; x < volume->nx; ++x) {
                size_t i = (size_t)z * slice + (size_t)y * volume->nx + x;
                int32_t g_q8[3], g[3];
                uint32_t mag, phi, theta, material, shift;
                filtered_gradient_at(volume, params->weight_q8, filter, x, y, z, g_q8);
                g_q8[0] = -g_q8[0]; /* the normal is -grad f */
                g_q8[1] = -g_q8[1];
                g_q8[2] = -g_q8[2];
                shift = vshi_encoder_input(g_q8, params->mag_shift, g);
                st = encode(g, shift, &mag, &phi, &theta);
                VSH_ASSERT(st == VSH_OK); /* |g| <= 2^25, shift <= 24 by construction (either filter: |g_q8| < 2^30) */
                material = vshi_classify(volume, params, i);
                *out++ = vsh_voxel_pack(material, mag, phi, theta);
            }
        }
    }
    return VSH_OK;
}

vsh_status vsh_normalize_slab(const vsh_volume *volume, const vsh_normalize_params *params,
                              uint32_t z_begin, uint32_t z_end, uint32_t *out, size_t out_count)
{
    return vshi_normalize_slab_with(volume, params, z_begin, z_end, out, out_count, vsh_encode_gradient);
}

vsh_status vsh_normalize(const vsh_volume *volume, const vsh_normalize_params *params,
                         uint32_t *out, size_t out_count)
{
    if (volume == NULL)
        return VSH_ERR_NULL;
    if (volume->nz == 0u)
        return VSH_ERR_RANGE;
    return vsh_normalize_slab(volume, params, 0u, volume->nz, out, out_count);
}

vsh_status vsh_normalize_slab_filtered(const vsh_volume *volume, const vsh_normalize_params *params,
                                       vsh_gradient_filter filter, uint32_t z_begin, uint32_t z_end, uint32_t *out,
                                       size_t out_count)
{
    return vshi_normalize_slab_filter(volume, params, filter, z_begin, z_end, out, out_count, vsh_encode_gradient);
}

vsh_status vsh_normalize_filtered(const vsh_volume *volume, const vsh_normalize_params *params,
                                  vsh_gradient_filter filter, uint32_t *out, size_t out_count)
{
    if (volume == NULL)
        return VSH_ERR_NULL;
    if (volume->nz == 0u)
        return VSH_ERR_RANGE;
    return vsh_normalize_slab_filtered(volume, params, filter, 0u, volume->nz, out, out_count);
}
