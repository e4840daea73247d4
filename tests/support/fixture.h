/* fixture.h - test fixtures built through volshade's public API (tables, material tables, shaders, lights). */
#ifndef FIXTURE_H
#define FIXTURE_H

#include "volshade.h"
#include "volshade/host.h"
#include "volshade/plan.h"
#include "volshade/transfer.h"

/* The answers of the size queries for valid arguments (each asserts VSH_OK);
 * their errors are tested by calling them directly. */
size_t fx_tables_size(vsh_layout layout);
size_t fx_material_table_size(uint32_t n_materials);
size_t fx_trad_materials_size(uint32_t n_materials);
size_t fx_trad_float_materials_size(uint32_t n_materials);
size_t fx_tf_opacity_table_size(uint32_t n_materials);
size_t fx_plan_workspace_size(const vsh_scene *scene);
size_t fx_classify_map_length(vsh_scalar type, uint32_t classify_shift);

/* Asserts that query(args..., &bytes) fails with `expected` and leaves bytes alone. */
#define FX_SIZE_FAILS(expected, query, ...)                                                                       \
    do {                                                                                                      \
        size_t fx_canary_ = 0xA5A5u;                                                                          \
        assert_int_equal(query(__VA_ARGS__, &fx_canary_), (expected));                                        \
        assert_int_equal(fx_canary_, 0xA5A5u);                                                                \
    } while (0)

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

/* The derived bound on |table N.L - 2^14 N.L(code directions)|, LSB Q1.14,
 * for every layout and the LUT (the derivation is in fixture.c). */
double fx_table_nl_bound(void);

/* E(k, d) = vsh_table_entry(k, d) for k in [0, 512), d in [0, 256), built
 * once: fx_entries()[k * 256 + d]. */
const vsh_q14 *fx_entries(void);

/* tables.h's N.L formula for a light (pl, tl) and a normal code (p, t),
 * before the clamp: E(pl - p, d) + E(pl + p + 1, d + 128), d = (tl - t) mod 256. */
int32_t fx_formula_raw(uint32_t pl, uint32_t tl, uint32_t p, uint32_t t);
int32_t fx_clamp_q14(int32_t raw);
/* max(0, nl) or |nl| (shade.h's sides). */
int32_t fx_sided(int32_t nl, vsh_sides sides);
/* (nl + 2^(13 - B)) >> (14 - B): shade.h's level of a sided N.L. */
uint32_t fx_level(int32_t nl);

/* The six table shaders: paper768, paper128 and quarter, and the LUT kernel
 * built from each of the three layouts.  Every table and LUT sits in its own
 * exactly-sized malloc'd buffer, so AddressSanitizer sees any read past one. */
#define FX_NSH 6
typedef struct fx_shaders {
    vsh_q14 *tab[3];
    size_t tbytes[3];
    int own_tables;
    vsh_q14 *lut[3];
    vsh_shader sh[FX_NSH];
} fx_shaders;
extern const char *const fx_shader_names[FX_NSH];
extern const vsh_layout fx_layouts[3];

/* Builds the real tables (tables NULL) or uses the caller's three layout
 * tables (paper768, paper128, quarter), then binds all six shaders. */
void fx_shaders_init(fx_shaders *s, vsh_q14 *const tables[3], const uint32_t *materials, size_t material_bytes,
                     uint32_t n_materials, vsh_sides sides);
/* Re-binds all six with another sidedness or material table (the light is unset). */
void fx_shaders_rebind(fx_shaders *s, const uint32_t *materials, size_t material_bytes, uint32_t n_materials,
                       vsh_sides sides);
void fx_shaders_set_light(fx_shaders *s, vsh_light light);
void fx_shaders_free(fx_shaders *s);

/* Saturating test tables: every layout filled, as tables.h lays it out, with
 * E'(k, d) = 2^14 sign(cos(k pi/256)) in place of E(k, d).  E' has every
 * symmetry the folds rely on (even and 512-periodic in k, odd about k = 256,
 * even and 256-periodic in d), so a correct kernel returns
 * clamp(E'(pl - p) + E'(pl + p + 1)), and the sum reaches +-2^15: it wraps if
 * it is ever formed in 16 bits. */
vsh_q14 *fx_sign_tables(vsh_layout layout, size_t *bytes);
int32_t fx_sign_entry(int32_t k);

/* The hard-case materials (tests/test_hardcases*.c): Ka 0 / Kd 1 white; Ka 1
 * / Kd 0 alpha 0; Ka = Kd = 0; Ka + Kd = 1 white; Ka + Kd = 2; black alpha
 * 0; Ka + Kd = 1 lopsided; an ordinary one (Ka 0.2, Kd 0.6). */
#define FX_NHM 8u
extern const vsh_material fx_hard_materials[FX_NHM];
/* material.h's word for a level, from the double oracle. */
uint32_t fx_material_word(const vsh_material *m, uint32_t level);

/* A type's smallest and largest sample, and the classification shift that
 * gives it a 256-entry map (0 for 8-bit types, 8 for 16-bit ones). */
int32_t fx_type_min(vsh_scalar type);
int32_t fx_type_max(vsh_scalar type);
uint32_t fx_classify_shift256(vsh_scalar type);

/* A scalar volume of the given type in an exactly-sized buffer, from int32
 * samples in the type's own range (x fastest).  Returns the buffer. */
void *fx_volume(vsh_scalar type, uint32_t nx, uint32_t ny, uint32_t nz, const int32_t *values, vsh_volume *v);
/* A classification map of the documented length, exactly sized. */
uint8_t *fx_classify_map(vsh_scalar type, uint32_t shift, size_t *len);

#endif /* FIXTURE_H */
