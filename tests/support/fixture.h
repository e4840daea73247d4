/* fixture.h - test fixtures built through volshade's public API (tables, material tables, shaders, lights). */
#ifndef FIXTURE_H
#define FIXTURE_H

#include "volshade.h"

/* Built tables of a layout in a fresh buffer (asserts success). */
vsh_q14 *fx_tables(vsh_layout layout, size_t *bytes);

/* Built material table for n materials (asserts success). */
uint32_t *fx_material_table(const vsh_material *materials, uint32_t n, size_t *bytes);

/* A shader bound to the given pieces (asserts success). lut may be NULL for
 * the three table kernels. */
void fx_shader(vsh_shader *sh, vsh_kernel kernel, vsh_layout layout, const vsh_q14 *tables, size_t table_bytes,
               vsh_q14 *lut, const uint32_t *materials, size_t material_bytes, uint32_t n_materials,
               vsh_sides sides);

vsh_light fx_light(uint32_t phi, uint32_t theta);

/* The test lights: both poles, both sides of the theta seam, the equator,
 * and pseudo-random codes.  Fills up to max, returns how many. */
unsigned fx_lights(vsh_light *out, unsigned max, unsigned n_random, uint64_t seed);

/* The library's cosine's worst error against libm over one period, in Q30
 * LSB (used to derive the table bounds). */
double fx_cos_q30_worst(void);

#endif /* FIXTURE_H */
