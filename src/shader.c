/* shader.c - binding tables, light and materials; kernel dispatch; the LUT build. */
#include "volshade/material.h"
#include "volshade/shade.h"
#include "internal.h"
#include "shade_word.h"
#include "table_index.h"

static vsh_layout kernel_layout(vsh_kernel kernel)
{
    switch (kernel) {
    case VSH_KERNEL_PAPER768: return VSH_LAYOUT_PAPER768;
    case VSH_KERNEL_PAPER128: return VSH_LAYOUT_PAPER128;
    case VSH_KERNEL_QUARTER: return VSH_LAYOUT_QUARTER;
    case VSH_KERNEL_LUT: break;
    }
    return (vsh_layout)0;
}

vsh_status vsh_shader_init(vsh_shader *shader, const vsh_shader_config *c)
{
    size_t table_need;
    uint32_t rows;
    if (shader == NULL || c == NULL || c->tables == NULL || c->materials == NULL)
        return VSH_ERR_NULL;
    if (c->kernel < VSH_KERNEL_PAPER768 || c->kernel > VSH_KERNEL_LUT)
        return VSH_ERR_RANGE;
    if (c->sides != VSH_ONE_SIDED && c->sides != VSH_TWO_SIDED)
        return VSH_ERR_RANGE;
    if (vsh_material_table_rows(c->n_materials, &rows) != VSH_OK)
        return VSH_ERR_RANGE;
    if (vsh_tables_size(c->layout, &table_need) != VSH_OK)
        return VSH_ERR_LAYOUT;
    if (c->kernel != VSH_KERNEL_LUT && kernel_layout(c->kernel) != c->layout)
        return VSH_ERR_LAYOUT;
    if (c->table_bytes < table_need || c->material_bytes < vshi_material_table_bytes(rows))
        return VSH_ERR_SIZE;
    if (!VSH_IS_ALIGNED(c->tables, 2) || !VSH_IS_ALIGNED(c->materials, 4))
        return VSH_ERR_ALIGN;
    if (c->kernel == VSH_KERNEL_LUT) {
        if (c->lut == NULL)
            return VSH_ERR_NULL;
        if (c->lut_bytes < VSH_LUT_BYTES)
            return VSH_ERR_SIZE;
        if (!VSH_IS_ALIGNED(c->lut, 2))
            return VSH_ERR_ALIGN;
    }
    shader->kernel = c->kernel;
    shader->layout = c->layout;
    shader->sides = c->sides;
    shader->tables = c->tables;
    shader->lut = c->kernel == VSH_KERNEL_LUT ? c->lut : NULL;
    shader->lut_levels = NULL;
    shader->materials = c->materials;
    shader->material_mask = rows - 1u;
    shader->light.phi = 0;
    shader->light.theta = 0;
    shader->light_set = 0;
    return VSH_OK;
}

/* Raw F + G from the bound tables, whatever the kernel. */
static int32_t tables_nl(const vsh_shader *s, uint32_t code)
{
    uint32_t p = (code >> 8) & 255u;
    uint32_t t = code & 255u;
    switch (s->layout) {
    case VSH_LAYOUT_PAPER768: return vshi_nl_paper768(s->tables, s->light.phi, s->light.theta, p, t);
    case VSH_LAYOUT_PAPER128: return vshi_nl_paper128(s->tables, s->light.phi, s->light.theta, p, t);
    case VSH_LAYOUT_QUARTER: return vshi_nl_quarter(s->tables, s->light.phi, s->light.theta, p, t);
    }
    return 0;
}

static int32_t clamp_q14(int32_t v)
{
    if (v > VSH_Q14_ONE)
        return VSH_Q14_ONE;
    if (v < -VSH_Q14_ONE)
        return -VSH_Q14_ONE;
    return v;
}

/* The level table from the LUT: the reference tail's sides and rounding, as
 * the level's byte offset in a material row (4 * level).  VSH_OPT_ZERO_CODE = 1:
 * code 0 is the zero gradient's alone (options.h), so its entry is level 0 and
 * the tuned loop needs no zero-gradient mask. */
static void build_lut_levels(vsh_shader *s)
{
    const int two = s->sides == VSH_TWO_SIDED;
    uint32_t code;
    for (code = 0; code < VSH_LUT_ENTRIES; ++code) {
        uint32_t nl = (uint32_t)vshi_sided_nl(s->lut[code], two);
        s->lut_levels[code] = (uint16_t)(((nl + (1u << (13 - VSH_OPT_NL_BITS))) >> (14 - VSH_OPT_NL_BITS)) << 2);
    }
    if (VSH_OPT_ZERO_CODE)
        s->lut_levels[0] = 0u;
}

vsh_status vsh_shader_set_light(vsh_shader *shader, vsh_light light)
{
    if (shader == NULL)
        return VSH_ERR_NULL;
    shader->light = light;
    shader->light_set = 1;
    if (shader->kernel == VSH_KERNEL_LUT) {
        uint32_t code;
        for (code = 0; code < VSH_LUT_ENTRIES; ++code)
            shader->lut[code] = (vsh_q14)clamp_q14(tables_nl(shader, code));
        if (shader->lut_levels != NULL)
            build_lut_levels(shader);
    }
    return VSH_OK;
}

vsh_status vsh_shader_attach_lut_levels(vsh_shader *shader, uint16_t *levels, size_t bytes)
{
    if (shader == NULL)
        return VSH_ERR_NULL;
    if (shader->kernel != VSH_KERNEL_LUT)
        return VSH_ERR_RANGE;
    if (levels != NULL) {
        if (bytes < VSH_LUT_LEVELS_BYTES)
            return VSH_ERR_SIZE;
        if (!VSH_IS_ALIGNED(levels, 2))
            return VSH_ERR_ALIGN;
    }
    shader->lut_levels = levels;
    if (levels != NULL && shader->light_set)
        build_lut_levels(shader);
    return VSH_OK;
}

vsh_q14 vsh_shader_code_nl(const vsh_shader *shader, uint32_t normal_code)
{
    if (shader == NULL || !shader->light_set)
        return 0;
    normal_code &= 0xFFFFu;
    if (shader->kernel == VSH_KERNEL_LUT)
        return shader->lut[normal_code];
    return (vsh_q14)clamp_q14(tables_nl(shader, normal_code));
}

/* The fields a kernel indexes with, as vsh_shader_init could have left them: a known kernel with
 * its layout, one or two sides, a material mask 2^k - 1 within the largest material table, the
 * tables bound, and (LUT kernel) its LUT.  Whether the mask still fits the caller's own table
 * cannot be known here (shade.h says not to change it). */
static int shader_fields_ok(const vsh_shader *s)
{
    size_t table_bytes;
    if (s->kernel < VSH_KERNEL_PAPER768 || s->kernel > VSH_KERNEL_LUT)
        return 0;
    if (vsh_tables_size(s->layout, &table_bytes) != VSH_OK
        || (s->kernel != VSH_KERNEL_LUT && kernel_layout(s->kernel) != s->layout))
        return 0;
    if (s->kernel == VSH_KERNEL_LUT && s->lut == NULL)
        return 0;
    if (s->sides != VSH_ONE_SIDED && s->sides != VSH_TWO_SIDED)
        return 0;
    if (s->tables == NULL || s->materials == NULL)
        return 0;
    if ((s->material_mask & (s->material_mask + 1u)) != 0u
        || s->material_mask >= VSH_MAX_MATERIALS) /* the rows of 256 materials: 256 */
        return 0;
    return 1;
}

/* Do the n-element spans at a (a_size bytes each) and b (b_size) share a byte? */
static int spans_overlap(const void *a, size_t a_size, const void *b, size_t b_size, size_t n)
{
    const uintptr_t pa = (uintptr_t)a, pb = (uintptr_t)b;
    if (n == 0u)
        return 0;
    return pa < pb + b_size * n && pb < pa + a_size * n;
}

vsh_status vsh_shade(const vsh_shader *shader, const uint32_t *voxels, uint32_t *rgba, size_t n)
{
    if (shader == NULL || voxels == NULL || rgba == NULL || !shader->light_set)
        return VSH_ERR_NULL;
    if (!VSH_IS_ALIGNED(voxels, 4) || !VSH_IS_ALIGNED(rgba, 4))
        return VSH_ERR_ALIGN;
    if (spans_overlap(voxels, sizeof *voxels, rgba, sizeof *rgba, n))
        return VSH_ERR_RANGE;
    if (!shader_fields_ok(shader))
        return VSH_ERR_RANGE;
    switch (shader->kernel) {
    case VSH_KERNEL_PAPER768: vsh_kernel_paper768(shader, voxels, rgba, n); return VSH_OK;
    case VSH_KERNEL_PAPER128: vsh_kernel_paper128(shader, voxels, rgba, n); return VSH_OK;
    case VSH_KERNEL_QUARTER: vsh_kernel_quarter(shader, voxels, rgba, n); return VSH_OK;
    case VSH_KERNEL_LUT: vsh_kernel_lut(shader, voxels, rgba, n); return VSH_OK;
    }
    return VSH_ERR_RANGE; /* a kernel no init would have accepted: nothing written */
}

vsh_status vsh_shade_nl(const vsh_shader *shader, const uint32_t *voxels, vsh_q14 *nl, size_t n)
{
    size_t i;
    int two = 0;
    if (shader == NULL || voxels == NULL || nl == NULL || !shader->light_set)
        return VSH_ERR_NULL;
    if (!VSH_IS_ALIGNED(voxels, 4) || !VSH_IS_ALIGNED(nl, 2))
        return VSH_ERR_ALIGN;
    if (spans_overlap(voxels, sizeof *voxels, nl, sizeof *nl, n))
        return VSH_ERR_RANGE;
    two = shader->sides == VSH_TWO_SIDED;
    for (i = 0; i < n; ++i) {
        uint32_t w = voxels[i];
        int32_t raw = vsh_shader_code_nl(shader, w);
        nl[i] = (vsh_q14)vshi_voxel_nl(raw, w, two);
    }
    return VSH_OK;
}
