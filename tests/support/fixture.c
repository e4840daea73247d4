/* fixture.c - test fixtures built through volshade's public API. */
#include "support/fixture.h"

#include <math.h>
#include <stdlib.h>

#include "support/oracle.h"
#include "support/testutil.h"

/* The byte count (or length) a size query wrote; asserts the query succeeded. */
#define FX_SIZE(call)                                                                                             \
    do {                                                                                                      \
        size_t fx_bytes_ = 0;                                                                                 \
        assert_int_equal(call, VSH_OK);                                                                       \
        return fx_bytes_;                                                                                     \
    } while (0)

size_t fx_tables_size(vsh_layout layout) { FX_SIZE(vsh_tables_size(layout, &fx_bytes_)); }
size_t fx_material_table_size(uint32_t n_materials) { FX_SIZE(vsh_material_table_size(n_materials, &fx_bytes_)); }
size_t fx_trad_materials_size(uint32_t n_materials) { FX_SIZE(vsh_trad_materials_size(n_materials, &fx_bytes_)); }
size_t fx_trad_float_materials_size(uint32_t n_materials)
{
    FX_SIZE(vsh_trad_float_materials_size(n_materials, &fx_bytes_));
}
size_t fx_tf_opacity_table_size(uint32_t n_materials) { FX_SIZE(vsh_tf_opacity_table_size(n_materials, &fx_bytes_)); }
size_t fx_plan_workspace_size(const vsh_scene *scene) { FX_SIZE(vsh_plan_workspace_size(scene, &fx_bytes_)); }
size_t fx_classify_map_length(vsh_scalar type, uint32_t classify_shift)
{
    FX_SIZE(vsh_classify_map_length(type, classify_shift, &fx_bytes_));
}

vsh_q14 *fx_tables(vsh_layout layout, size_t *bytes)
{
    size_t n = fx_tables_size(layout);
    assert_true(n > 0);
    vsh_q14 *t = tu_alloc(n);
    assert_int_equal(vsh_tables_build(layout, t, n), VSH_OK);
    if (bytes) *bytes = n;
    return t;
}

uint32_t *fx_material_table(const vsh_material *materials, uint32_t n, size_t *bytes)
{
    size_t sz = fx_material_table_size(n);
    assert_true(sz > 0);
    uint32_t *t = tu_alloc(sz);
    assert_int_equal(vsh_material_table_build(materials, n, t, sz), VSH_OK);
    if (bytes) *bytes = sz;
    return t;
}

void fx_shader(vsh_shader *sh, vsh_kernel kernel, vsh_layout layout, const vsh_q14 *tables, size_t table_bytes,
               vsh_q14 *lut, const uint32_t *materials, size_t material_bytes, uint32_t n_materials,
               vsh_sides sides)
{
    vsh_shader_config c;
    c.kernel = kernel;
    c.layout = layout;
    c.tables = tables;
    c.table_bytes = table_bytes;
    c.lut = lut;
    c.lut_bytes = lut ? VSH_LUT_BYTES : 0;
    c.materials = materials;
    c.material_bytes = material_bytes;
    c.n_materials = n_materials;
    c.sides = sides;
    assert_int_equal(vsh_shader_init(sh, &c), VSH_OK);
}

vsh_light fx_light(uint32_t phi, uint32_t theta)
{
    vsh_light l;
    assert_int_equal(vsh_light_from_codes(phi, theta, &l), VSH_OK);
    assert_int_equal(l.phi, phi);
    assert_int_equal(l.theta, theta);
    return l;
}

unsigned fx_lights(vsh_light *out, unsigned max, unsigned n_random, uint64_t seed)
{
    static const uint8_t phis[] = {0, 1, 127, 128, 254, 255};
    static const uint8_t thetas[] = {0, 1, 64, 128, 254, 255};
    unsigned n = 0;
    for (unsigned i = 0; i < sizeof phis && n < max; i++)
        for (unsigned j = 0; j < sizeof thetas && n < max; j++) out[n++] = fx_light(phis[i], thetas[j]);
    tu_rng r;
    tu_seed(&r, seed);
    for (unsigned i = 0; i < n_random && n < max; i++) out[n++] = fx_light(tu_below(&r, 256), tu_below(&r, 256));
    return n;
}

double fx_cos_q30_worst(void)
{
    double worst = 0.0;
    for (int32_t k = 0; k < 1024; k++) {
        double e = fabs((double)vsh_cos_q30(k) - or_cos_q30(k));
        if (e > worst) worst = e;
    }
    return worst;
}

/* Each entry E(k, d) is within 1/2 LSB (rounding) + w of 2^14 cos(ku) cos^2(du),
 * w = (3 E + 1) 2^-16 the window of test_tables.c (three integer cosines,
 * each off by E Q30 LSB, and two intermediate Q30 roundings), so F + G is
 * within 1 + 2 w of the exact N.L of the code directions; the clamp to
 * [-2^14, 2^14] cannot add to that, the exact value lying inside. */
double fx_table_nl_bound(void)
{
    static double bound;
    if (bound == 0.0) bound = 1.0 + 2.0 * (3.0 * fx_cos_q30_worst() + 1.0) * ldexp(1.0, -16);
    return bound;
}

const vsh_q14 *fx_entries(void)
{
    static vsh_q14 *e;
    if (e == NULL) {
        e = tu_alloc(512u * 256u * sizeof *e);
        for (int32_t k = 0; k < 512; k++)
            for (int32_t d = 0; d < 256; d++) e[k * 256 + d] = vsh_table_entry(k, d);
    }
    return e;
}

int32_t fx_formula_raw(uint32_t pl, uint32_t tl, uint32_t p, uint32_t t)
{
    const vsh_q14 *e = fx_entries();
    uint32_t d = (tl - t) & 255u;
    uint32_t kf = (pl + 512u - p) & 511u, kg = (pl + p + 1u) & 511u;
    return (int32_t)e[kf * 256u + d] + (int32_t)e[kg * 256u + ((d + 128u) & 255u)];
}

int32_t fx_clamp_q14(int32_t raw)
{
    return raw > 16384 ? 16384 : raw < -16384 ? -16384 : raw;
}

int32_t fx_sided(int32_t nl, vsh_sides sides)
{
    if (nl >= 0) return nl;
    return sides == VSH_TWO_SIDED ? -nl : 0;
}

uint32_t fx_level(int32_t nl)
{
    return ((uint32_t)nl + (1u << (13 - VSH_OPT_NL_BITS))) >> (14 - VSH_OPT_NL_BITS);
}

const char *const fx_shader_names[FX_NSH] = {"paper768", "paper128", "quarter", "lut/paper768", "lut/paper128",
                                             "lut/quarter"};
const vsh_layout fx_layouts[3] = {VSH_LAYOUT_PAPER768, VSH_LAYOUT_PAPER128, VSH_LAYOUT_QUARTER};

void fx_shaders_rebind(fx_shaders *s, const uint32_t *materials, size_t material_bytes, uint32_t n_materials,
                       vsh_sides sides)
{
    static const vsh_kernel tk[3] = {VSH_KERNEL_PAPER768, VSH_KERNEL_PAPER128, VSH_KERNEL_QUARTER};
    for (unsigned i = 0; i < 3; i++) {
        fx_shader(&s->sh[i], tk[i], fx_layouts[i], s->tab[i], s->tbytes[i], NULL, materials, material_bytes,
                  n_materials, sides);
        fx_shader(&s->sh[3 + i], VSH_KERNEL_LUT, fx_layouts[i], s->tab[i], s->tbytes[i], s->lut[i], materials,
                  material_bytes, n_materials, sides);
    }
}

void fx_shaders_init(fx_shaders *s, vsh_q14 *const tables[3], const uint32_t *materials, size_t material_bytes,
                     uint32_t n_materials, vsh_sides sides)
{
    s->own_tables = tables == NULL;
    for (unsigned i = 0; i < 3; i++) {
        if (tables == NULL) {
            s->tab[i] = fx_tables(fx_layouts[i], &s->tbytes[i]);
        } else {
            s->tab[i] = tables[i];
            s->tbytes[i] = fx_tables_size(fx_layouts[i]);
        }
        s->lut[i] = tu_alloc(VSH_LUT_BYTES);
    }
    fx_shaders_rebind(s, materials, material_bytes, n_materials, sides);
}

void fx_shaders_set_light(fx_shaders *s, vsh_light light)
{
    for (unsigned i = 0; i < FX_NSH; i++) assert_int_equal(vsh_shader_set_light(&s->sh[i], light), VSH_OK);
}

void fx_shaders_free(fx_shaders *s)
{
    for (unsigned i = 0; i < 3; i++) {
        if (s->own_tables) free(s->tab[i]);
        free(s->lut[i]);
        s->tab[i] = s->lut[i] = NULL;
    }
}

int32_t fx_sign_entry(int32_t k)
{
    uint32_t r = (uint32_t)k & 511u;
    if (r == 128u || r == 384u) return 0;
    return (r < 128u || r > 384u) ? 16384 : -16384;
}

vsh_q14 *fx_sign_tables(vsh_layout layout, size_t *bytes)
{
    size_t n = fx_tables_size(layout);
    assert_true(n > 0);
    vsh_q14 *t = tu_alloc(n);
    size_t i = 0;
    switch (layout) {
    case VSH_LAYOUT_PAPER768: /* F then G: row r is k = r - 256; E' does not depend on d */
        for (int half = 0; half < 2; half++)
            for (int32_t k = -256; k < 512; k++)
                for (uint32_t d = 0; d < VSH_PAPER768_COLS; d++) t[i++] = (vsh_q14)fx_sign_entry(k);
        break;
    case VSH_LAYOUT_PAPER128:
        for (int32_t k = 0; k < (int32_t)VSH_PAPER128_ROWS; k++)
            for (uint32_t d = 0; d < VSH_PAPER128_COLS; d++) t[i++] = (vsh_q14)fx_sign_entry(k);
        break;
    case VSH_LAYOUT_QUARTER:
        for (int32_t k = 0; k < (int32_t)VSH_QUARTER_ROWS; k++)
            for (uint32_t d = 0; d < VSH_QUARTER_COLS; d++) t[i++] = (vsh_q14)fx_sign_entry(k);
        break;
    }
    assert_true(i * sizeof *t == n);
    if (bytes) *bytes = n;
    return t;
}

const vsh_material fx_hard_materials[FX_NHM] = {
    {0, 32768, 255, 255, 255, 255},     /* Ka 0, Kd 1, white */
    {32768, 0, 10, 20, 30, 0},          /* Ka 1, Kd 0, alpha 0 */
    {0, 0, 255, 255, 255, 255},         /* Ka = Kd = 0: black under any light */
    {16384, 16384, 255, 255, 255, 255}, /* Ka + Kd = 1, white */
    {32768, 32768, 255, 0, 128, 128},   /* Ka + Kd = 2: clamps */
    {16384, 16384, 0, 0, 0, 0},         /* black colour, alpha 0 */
    {1, 32767, 255, 255, 255, 255},     /* Ka + Kd = 1, lopsided */
    {6554, 19661, 200, 100, 50, 77},    /* ordinary: Ka 0.2, Kd 0.6 */
};

uint32_t fx_material_word(const vsh_material *m, uint32_t level)
{
    const unsigned bits = VSH_OPT_NL_BITS;
    return vsh_rgba_pack(or_channel_level(m->ka, m->kd, level, bits, m->r), or_channel_level(m->ka, m->kd, level, bits, m->g),
                         or_channel_level(m->ka, m->kd, level, bits, m->b), m->a);
}

int32_t fx_type_min(vsh_scalar type)
{
    return type == VSH_SCALAR_S8 ? -128 : type == VSH_SCALAR_S16 ? -32768 : 0;
}

int32_t fx_type_max(vsh_scalar type)
{
    return type == VSH_SCALAR_U8 ? 255 : type == VSH_SCALAR_S8 ? 127 : type == VSH_SCALAR_U16 ? 65535 : 32767;
}

uint32_t fx_classify_shift256(vsh_scalar type)
{
    return (type == VSH_SCALAR_U8 || type == VSH_SCALAR_S8) ? 0u : 8u;
}

void *fx_volume(vsh_scalar type, uint32_t nx, uint32_t ny, uint32_t nz, const int32_t *values, vsh_volume *v)
{
    size_t n = (size_t)nx * ny * nz;
    size_t width = (type == VSH_SCALAR_U8 || type == VSH_SCALAR_S8) ? 1u : 2u;
    void *d = tu_alloc(n * width);
    for (size_t i = 0; i < n; i++) {
        int32_t val = values[i];
        switch (type) {
        case VSH_SCALAR_U8: assert_true(val >= 0 && val <= 255); ((uint8_t *)d)[i] = (uint8_t)val; break;
        case VSH_SCALAR_S8: assert_true(val >= -128 && val <= 127); ((int8_t *)d)[i] = (int8_t)val; break;
        case VSH_SCALAR_U16: assert_true(val >= 0 && val <= 65535); ((uint16_t *)d)[i] = (uint16_t)val; break;
        case VSH_SCALAR_S16: assert_true(val >= -32768 && val <= 32767); ((int16_t *)d)[i] = (int16_t)val; break;
        }
    }
    v->data = d;
    v->type = type;
    v->nx = nx;
    v->ny = ny;
    v->nz = nz;
    return d;
}

uint8_t *fx_classify_map(vsh_scalar type, uint32_t shift, size_t *len)
{
    size_t n = fx_classify_map_length(type, shift);
    assert_true(n > 0);
    uint8_t *m = tu_alloc(n);
    for (size_t i = 0; i < n; i++) m[i] = (uint8_t)((i * 151u + 7u) ^ (i >> 8));
    if (len) *len = n;
    return m;
}
