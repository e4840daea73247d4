/* fixture.c - test fixtures built through volshade's public API. */
#include "support/fixture.h"

#include <math.h>

#include "support/oracle.h"
#include "support/testutil.h"

vsh_q14 *fx_tables(vsh_layout layout, size_t *bytes)
{
    size_t n = vsh_tables_size(layout);
    assert_true(n > 0);
    vsh_q14 *t = tu_alloc(n);
    assert_int_equal(vsh_tables_build(layout, t, n), VSH_OK);
    if (bytes) *bytes = n;
    return t;
}

uint32_t *fx_material_table(const vsh_material *materials, uint32_t n, size_t *bytes)
{
    size_t sz = vsh_material_table_size(n);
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
