/* transfer.c - piecewise-linear ramps -> classification map, materials and opacity table (transfer.h).
 *
 * Integer-only, uint32 arithmetic throughout; the bounds that keep every
 * product in range are stated where it is formed.
 */
#include "volshade/transfer.h"
#include "volshade/material.h"
#include "internal.h"

/* The rounding of transfer.h: |dy| <= 2^15, 0 <= dv < dx <= 98303. */
VSH_STATIC_ASSERT(32768ull * 98302ull + 98303ull / 2ull <= 0xFFFFFFFFull, ramp_product_fits_uint32);

/* A level interpolated between y0 (at distance 0) and y1 (at distance dx). */
static uint32_t lerp(uint32_t y0, uint32_t y1, uint32_t dv, uint32_t dx)
{
    if (y1 >= y0)
        return y0 + ((y1 - y0) * dv + dx / 2u) / dx;
    return y0 - ((y0 - y1) * dv + dx / 2u) / dx;
}

static int value_ok(int32_t v)
{
    return v >= VSH_TF_VALUE_MIN && v <= VSH_TF_VALUE_MAX;
}

/* The values of a ramp's points, stride bytes apart: in range and sorted. */
#define VALUE_AT(values, stride, k) (*(const int32_t *)(const void *)((const char *)(values) + (size_t)(k) * (stride)))

static vsh_status check_values(const int32_t *values, size_t stride, uint32_t n)
{
    uint32_t i;
    if (n == 0u || n > VSH_TF_MAX_POINTS)
        return VSH_ERR_RANGE;
    for (i = 0; i < n; ++i)
        if (!value_ok(VALUE_AT(values, stride, i)) || (i > 0u && VALUE_AT(values, stride, i) < VALUE_AT(values, stride, i - 1u)))
            return VSH_ERR_RANGE;
    return VSH_OK;
}

static vsh_status check_ramp(const vsh_tf_point *p, uint32_t n)
{
    uint32_t i;
    if (p == NULL)
        return VSH_ERR_NULL;
    if (n == 0u || n > VSH_TF_MAX_POINTS) /* before any point is read */
        return VSH_ERR_RANGE;
    for (i = 0; i < n; ++i)
        if (p[i].level > VSH_UQ15_ONE)
            return VSH_ERR_RANGE;
    return check_values(&p[0].value, sizeof *p, n);
}

static vsh_status check_colour(const vsh_tf_colour_point *p, uint32_t n)
{
    return p == NULL ? VSH_ERR_NULL : check_values(&p[0].value, sizeof *p, n);
}

/* The segment of a checked ramp that holds v: *seg = i with x_i <= v < x_{i+1};
 * returns 0 when v is below the first point (*seg = 0) or at or above the
 * last one (*seg = n - 1), i.e. when the level is a point's own. */
static int find_segment(const int32_t *values, size_t stride, uint32_t n, int32_t v, uint32_t *seg)
{
    uint32_t i;
    if (v < VALUE_AT(values, stride, 0)) {
        *seg = 0;
        return 0;
    }
    for (i = n - 1u; i > 0u && VALUE_AT(values, stride, i) > v; --i)
        ;
    *seg = i;
    return i + 1u < n;
}

/* Level of a checked ramp at a value in range. */
static uint32_t ramp_at(const vsh_tf_point *p, uint32_t n, int32_t v)
{
    uint32_t i;
    if (!find_segment(&p[0].value, sizeof *p, n, v, &i))
        return p[i].level;
    return lerp(p[i].level, p[i + 1u].level, (uint32_t)(v - p[i].value), (uint32_t)(p[i + 1u].value - p[i].value));
}

static void colour_at(const vsh_tf_colour_point *p, uint32_t n, int32_t v, uint8_t rgb[3])
{
    uint32_t i, dv, dx;
    if (!find_segment(&p[0].value, sizeof *p, n, v, &i)) {
        rgb[0] = p[i].r;
        rgb[1] = p[i].g;
        rgb[2] = p[i].b;
        return;
    }
    dv = (uint32_t)(v - p[i].value);
    dx = (uint32_t)(p[i + 1u].value - p[i].value);
    rgb[0] = (uint8_t)lerp(p[i].r, p[i + 1u].r, dv, dx);
    rgb[1] = (uint8_t)lerp(p[i].g, p[i + 1u].g, dv, dx);
    rgb[2] = (uint8_t)lerp(p[i].b, p[i + 1u].b, dv, dx);
}

vsh_status vsh_tf_eval(const vsh_tf_point *points, uint32_t n, int32_t value, vsh_uq15 *level)
{
    vsh_status st;
    if (level == NULL)
        return VSH_ERR_NULL;
    if ((st = check_ramp(points, n)) != VSH_OK)
        return st;
    if (!value_ok(value))
        return VSH_ERR_RANGE;
    *level = (vsh_uq15)ramp_at(points, n, value);
    return VSH_OK;
}

vsh_status vsh_tf_colour_eval(const vsh_tf_colour_point *points, uint32_t n, int32_t value, uint8_t rgb[3])
{
    vsh_status st;
    if (rgb == NULL)
        return VSH_ERR_NULL;
    if ((st = check_colour(points, n)) != VSH_OK)
        return st;
    if (!value_ok(value))
        return VSH_ERR_RANGE;
    colour_at(points, n, value, rgb);
    return VSH_OK;
}

/* 8-bit alpha of a UQ1.15 level: 1.0 -> 255. */
static uint8_t alpha8(uint32_t level)
{
    return (uint8_t)((level * 255u + (1u << 14)) >> 15);
}

static int32_t type_min(vsh_scalar type)
{
    switch (type) {
    case VSH_SCALAR_S8:
        return -128;
    case VSH_SCALAR_S16:
        return -32768;
    default:
        return 0;
    }
}

/* The bins of transfer.h over lo .. hi (span values) for n_materials. */
typedef struct bins {
    int32_t lo, hi;
    uint32_t span, middle; /* values in lo .. hi; middle bins (n - 2, or span if fewer) */
} bins;

static uint32_t material_of(const bins *b, int32_t v)
{
    if (v < b->lo)
        return 0u;
    if (v > b->hi)
        return b->middle + 1u;
    /* (v - lo) < 2^17, middle <= 254: the product < 2^25 */
    return 1u + (uint32_t)(v - b->lo) * b->middle / b->span;
}

/* Lowest value of middle bin k (0 .. middle): lo + ceil(k span / middle). */
static int32_t bin_start(const bins *b, uint32_t k)
{
    return b->lo + (int32_t)((k * b->span + b->middle - 1u) / b->middle);
}

vsh_status vsh_tf_classify(const vsh_tf_point *opacity, uint32_t n_opacity, const vsh_tf_colour_point *colour,
                           uint32_t n_colour, vsh_scalar type, uint32_t classify_shift, uint8_t *map,
                           size_t map_length, vsh_tf_class *materials, uint32_t n_materials)
{
    vsh_status st;
    size_t need, e;
    bins b;
    uint32_t m;
    int32_t tmin;
    if (map == NULL || materials == NULL || (colour == NULL && n_colour > 0u))
        return VSH_ERR_NULL;
    if ((st = check_ramp(opacity, n_opacity)) != VSH_OK)
        return st;
    if (n_colour > 0u && (st = check_colour(colour, n_colour)) != VSH_OK)
        return st;
    if (n_materials < 2u || n_materials > VSH_MAX_MATERIALS)
        return VSH_ERR_RANGE;
    if (vsh_classify_map_length(type, classify_shift, &need) != VSH_OK)
        return VSH_ERR_RANGE;
    if (map_length < need)
        return VSH_ERR_SIZE;

    b.lo = opacity[0].value;
    b.hi = opacity[n_opacity - 1u].value;
    if (n_colour > 0u) {
        b.lo = colour[0].value < b.lo ? colour[0].value : b.lo;
        b.hi = colour[n_colour - 1u].value > b.hi ? colour[n_colour - 1u].value : b.hi;
    }
    b.span = (uint32_t)(b.hi - b.lo) + 1u; /* 1 .. 98304 */
    b.middle = b.span < n_materials - 2u ? b.span : n_materials - 2u;
    if (b.middle == 0u) { /* two materials: everything at or below hi is material 0 */
        b.lo = b.hi + 1;
        b.span = 1u;
    }

    for (m = 0; m < n_materials; ++m) {
        int32_t v;
        uint8_t rgb[3] = {255u, 255u, 255u};
        if (m == 0u)
            v = b.lo - 1;
        else if (m > b.middle)
            v = b.hi + 1;
        else /* midpoint of bin m - 1, rounded down (both ends within -32768 .. 65535) */
            v = (bin_start(&b, m - 1u) + bin_start(&b, m) - 1) >> 1;
        /* the outer representatives may lie one past the values' range: the ramps are constant there */
        v = v < VSH_TF_VALUE_MIN ? VSH_TF_VALUE_MIN : v > VSH_TF_VALUE_MAX ? VSH_TF_VALUE_MAX : v;
        if (n_colour > 0u)
            colour_at(colour, n_colour, v, rgb);
        materials[m].value = v;
        materials[m].r = rgb[0];
        materials[m].g = rgb[1];
        materials[m].b = rgb[2];
        materials[m].a = alpha8(ramp_at(opacity, n_opacity, v));
    }
    tmin = type_min(type);
    for (e = 0; e < need; ++e) {
        const int32_t v = tmin + (int32_t)(e << classify_shift) + (int32_t)((1u << classify_shift) >> 1);
        map[e] = (uint8_t)material_of(&b, v);
    }
    return VSH_OK;
}

vsh_status vsh_tf_opacity_table_size(uint32_t n_materials, size_t *bytes)
{
    return vshi_rows_size(n_materials, 256u, bytes);
}

vsh_status vsh_tf_opacity_table(const uint8_t *alpha, uint32_t n_materials, const vsh_tf_point *gradient,
                                uint32_t n_gradient, uint8_t *table, size_t bytes)
{
    vsh_status st;
    uint32_t rows, m, g;
    if (alpha == NULL || table == NULL || (gradient == NULL && n_gradient > 0u))
        return VSH_ERR_NULL;
    if (n_gradient > 0u && (st = check_ramp(gradient, n_gradient)) != VSH_OK)
        return st;
    if (vsh_material_table_rows(n_materials, &rows) != VSH_OK)
        return VSH_ERR_RANGE;
    if (bytes < (size_t)rows * 256u)
        return VSH_ERR_SIZE;
    for (g = 0; g < 256u; ++g) {
        const uint32_t factor = n_gradient > 0u ? ramp_at(gradient, n_gradient, (int32_t)g) : VSH_UQ15_ONE;
        for (m = 0; m < rows; ++m) /* alpha <= 255, factor <= 2^15: < 2^23 */
            table[(m << 8) | g] = m < n_materials ? (uint8_t)((alpha[m] * factor + (1u << 14)) >> 15) : 0u;
    }
    return VSH_OK;
}
