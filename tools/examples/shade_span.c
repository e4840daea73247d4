/* shade_span.c - the README's example: shade a span of normalized voxels (built and run by make check). */
#include <stdio.h>

/* README-BEGIN */
#include <volshade.h>

static vsh_q14 tables[VSH_QUARTER_ENTRIES];   /* 33,282 bytes, RAM or ROM */
static uint32_t materials[VSH_MATERIAL_ROW_WORDS]; /* one material row */

/* Shades n normalized voxels into RGBA8 words, light towards (1, 2, 3). */
int shade_span(const uint32_t *voxels, uint32_t *rgba, size_t n)
{
    const vsh_material bone = { 3277, 29491, 240, 230, 210, 255 }; /* Ka 0.1, Kd 0.9 */
    vsh_shader_config cfg = { 0 };
    vsh_shader shader;
    vsh_light light;

    if (vsh_tables_build(VSH_LAYOUT_QUARTER, tables, sizeof tables) != VSH_OK
        || vsh_material_table_build(&bone, 1, materials, sizeof materials) != VSH_OK)
        return -1;
    cfg.kernel = VSH_KERNEL_QUARTER;  cfg.layout = VSH_LAYOUT_QUARTER;
    cfg.tables = tables;              cfg.table_bytes = sizeof tables;
    cfg.materials = materials;        cfg.material_bytes = sizeof materials;
    cfg.n_materials = 1;              cfg.sides = VSH_ONE_SIDED;
    if (vsh_shader_init(&shader, &cfg) != VSH_OK
        || vsh_light_from_vector(1, 2, 3, &light) != VSH_OK
        || vsh_shader_set_light(&shader, light) != VSH_OK)
        return -1;
    return vsh_shade(&shader, voxels, rgba, n); /* no multiplication per voxel */
}
/* README-END */

int main(void)
{
    /* a normal facing the light, one facing away, and a zero gradient */
    int32_t toward[3] = { 1000, 2000, 3000 }, away[3] = { -1000, -2000, -3000 };
    uint32_t mag, phi, theta, voxels[3], rgba[3];
    vsh_encode_gradient(toward, 0, &mag, &phi, &theta);
    voxels[0] = vsh_voxel_pack(0, mag, phi, theta);
    vsh_encode_gradient(away, 0, &mag, &phi, &theta);
    voxels[1] = vsh_voxel_pack(0, mag, phi, theta);
    voxels[2] = vsh_voxel_pack(0, 0, 0, 0);
    if (shade_span(voxels, rgba, 3) != VSH_OK) {
        fprintf(stderr, "shade_span failed\n");
        return 1;
    }
    printf("facing the light: R %u (expect 240), facing away: R %u (expect 24 = Ka * 240), "
           "zero gradient: R %u (expect 24)\n", vsh_rgba_r(rgba[0]), vsh_rgba_r(rgba[1]), vsh_rgba_r(rgba[2]));
    return vsh_rgba_r(rgba[0]) == 240 && vsh_rgba_r(rgba[1]) == 24 && vsh_rgba_r(rgba[2]) == 24 ? 0 : 1;
}
