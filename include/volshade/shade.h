/* shade.h - the table shading kernels: the paper's method, and the per-light LUT.
 *
 * A shader binds tables, a light, a material table and the sidedness.  Every
 * kernel takes n packed voxels (voxel.h) and writes n RGBA8 words, with no
 * multiplication per voxel.  Per voxel, in integers:
 *
 *   in     voxel word: material, magnitude, phi code pN, theta code tN
 *   N.L    Q1.14 entries F + G (or one LUT entry) summed in int32, clamped to
 *          [-2^14, 2^14]: a sum never wraps in 16 bits
 *   sides  one-sided: max(0, N.L); two-sided: |N.L|
 *   zero   magnitude code 0 (zero gradient) -> N.L = 0, ambient only
 *   level  (N.L + 2^(13 - NL_BITS)) >> (14 - NL_BITS), 0 .. 2^NL_BITS
 *          (round half up to the nearest material-table level)
 *   out    materials[(material & mask) * VSH_MATERIAL_ROW_WORDS + level] (material.h)
 *
 * The light only moves index offsets: vsh_shader_set_light writes no table.
 * The LUT kernel (the approach of VolPack and VTK) instead rebuilds a
 * 65,536-entry table of clamped N.L for each light, from the layout tables by
 * additions only, and then reads one entry per voxel.
 * VSH_OPT_TUNED (options.h) selects tuned loops for all four kernels, with
 * the same bits as the reference loops vsh_kernel_*_ref.
 */
#ifndef VSH_SHADE_H
#define VSH_SHADE_H

#include "volshade/light.h"
#include "volshade/tables.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum vsh_sides { VSH_ONE_SIDED = 0, VSH_TWO_SIDED = 1 } vsh_sides;

typedef enum vsh_kernel {
    VSH_KERNEL_PAPER768 = 1, /* tables of VSH_LAYOUT_PAPER768 */
    VSH_KERNEL_PAPER128 = 2, /* tables of VSH_LAYOUT_PAPER128 */
    VSH_KERNEL_QUARTER = 3,  /* tables of VSH_LAYOUT_QUARTER */
    VSH_KERNEL_LUT = 4       /* per-light LUT, built from tables of any layout */
} vsh_kernel;

#define VSH_LUT_ENTRIES 65536u
#define VSH_LUT_BYTES (VSH_LUT_ENTRIES * 2u) /* 131,072 */
/* The LUT kernel's optional level table (vsh_shader_attach_lut_levels). */
#define VSH_LUT_LEVELS_BYTES (VSH_LUT_ENTRIES * 2u) /* 131,072 */

typedef struct vsh_shader_config {
    vsh_kernel kernel;
    vsh_layout layout;        /* layout of `tables` */
    const vsh_q14 *tables;    /* vsh_tables_build output (or ROM), table_bytes long */
    size_t table_bytes;
    vsh_q14 *lut;             /* VSH_KERNEL_LUT only: VSH_LUT_BYTES, 2-byte aligned */
    size_t lut_bytes;
    const uint32_t *materials; /* vsh_material_table_build output */
    size_t material_bytes;
    uint32_t n_materials;
    vsh_sides sides;
} vsh_shader_config;

/* Treat as opaque; filled by vsh_shader_init and vsh_shader_set_light, never by the caller.
 * vsh_shade validates what it can (VSH_ERR_RANGE, nothing written): an unknown kernel, a
 * kernel/layout mismatch, bad sides, NULL tables, a material_mask that is not 2^k - 1 within
 * VSH_MAX_MATERIALS rows.  It cannot see the size of the caller's material table: a
 * material_mask made larger than vsh_shader_init set it reads beyond that table. */
typedef struct vsh_shader {
    vsh_kernel kernel;
    vsh_layout layout;
    vsh_sides sides;
    const vsh_q14 *tables;
    vsh_q14 *lut;
    uint16_t *lut_levels; /* NULL, or per code 4 * material level (attach_lut_levels) */
    const uint32_t *materials;
    uint32_t material_mask;
    vsh_light light;
    int light_set;
} vsh_shader;

/* Checks and binds the configuration; the light must be set before shading.
 * Errors: NULL, RANGE (kernel, sides, n_materials), LAYOUT (kernel and layout
 * disagree), SIZE, ALIGN. */
vsh_status vsh_shader_init(vsh_shader *shader, const vsh_shader_config *config);

/* Moves the light.  Table kernels: offsets only.  LUT kernel: rebuilds the
 * LUT (65,536 entries, additions only).  Errors: NULL. */
vsh_status vsh_shader_set_light(vsh_shader *shader, vsh_light light);

/* VSH_KERNEL_LUT only: attaches an optional caller-owned level table of
 * VSH_LUT_LEVELS_BYTES (2-byte aligned), or detaches it with levels NULL.
 * From then on vsh_shader_set_light (and this call, if the light is set)
 * derives it from the LUT: per normal code the byte offset in a material row
 * of the level, 4 * ((N.L after sides + 2^(13 - NL_BITS)) >> (14 - NL_BITS)),
 * so the tuned LUT
 * kernel (VSH_OPT_TUNED) reads one entry per voxel and applies only the
 * zero-gradient rule; same bits as without it.  The shader's LUT itself keeps
 * holding clamped Q1.14 N.L.  vsh_octa_shader_set_light (octa.h) refreshes
 * it too; any other code that writes the LUT must call this again after (or
 * the level table goes stale).  The table
 * costs a second 65,536-entry pass per light move.  Errors: NULL (shader),
 * RANGE (not a LUT shader), SIZE, ALIGN. */
vsh_status vsh_shader_attach_lut_levels(vsh_shader *shader, uint16_t *levels, size_t bytes);

/* Shades n voxels into n RGBA8 words with the shader's kernel.  Errors: NULL
 * (also: light not set), ALIGN (voxels or rgba not 4-byte aligned), RANGE
 * (voxels and rgba overlap). */
vsh_status vsh_shade(const vsh_shader *shader, const uint32_t *voxels, uint32_t *rgba, size_t n);

/* The N.L each voxel is shaded with (after clamp, sides and the zero-gradient
 * rule, before the level rounding), Q1.14.  For measurement and tests.
 * Errors: NULL (also: light not set), ALIGN (voxels not 4-byte or nl not
 * 2-byte aligned), RANGE (voxels and nl overlap). */
vsh_status vsh_shade_nl(const vsh_shader *shader, const uint32_t *voxels, vsh_q14 *nl, size_t n);

/* Signed clamped N.L for one normal code (low 16 bits of a voxel) with the
 * shader's light and tables, before sides.  Undefined light gives 0. */
vsh_q14 vsh_shader_code_nl(const vsh_shader *shader, uint32_t normal_code);

/* The kernels themselves, for callers that want no dispatch; each expects a
 * shader initialised for it (they do not re-check). */
void vsh_kernel_paper768(const vsh_shader *shader, const uint32_t *voxels, uint32_t *rgba, size_t n);
void vsh_kernel_paper128(const vsh_shader *shader, const uint32_t *voxels, uint32_t *rgba, size_t n);
void vsh_kernel_quarter(const vsh_shader *shader, const uint32_t *voxels, uint32_t *rgba, size_t n);
void vsh_kernel_lut(const vsh_shader *shader, const uint32_t *voxels, uint32_t *rgba, size_t n);

/* The reference loops, compiled whatever VSH_OPT_TUNED says: the kernels
 * above are the tuned loops when VSH_OPT_TUNED = 1 (options.h), and return
 * the same bits as these.  The LUT reference reads the LUT, never the level
 * table.  For tests and side-by-side measurement. */
void vsh_kernel_paper768_ref(const vsh_shader *shader, const uint32_t *voxels, uint32_t *rgba, size_t n);
void vsh_kernel_paper128_ref(const vsh_shader *shader, const uint32_t *voxels, uint32_t *rgba, size_t n);
void vsh_kernel_quarter_ref(const vsh_shader *shader, const uint32_t *voxels, uint32_t *rgba, size_t n);
void vsh_kernel_lut_ref(const vsh_shader *shader, const uint32_t *voxels, uint32_t *rgba, size_t n);

#ifdef __cplusplus
}
#endif

#endif /* VSH_SHADE_H */
