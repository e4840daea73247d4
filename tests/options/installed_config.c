/* installed_config.c - compiled against an installed volshade (make install-check): the installed
 * headers must describe the archive.  The library's own idea of a material table's size, and of the
 * top N.L level, must match what the headers' VSH_NL_LEVELS says; WANT_LEVELS is what the archive
 * was built with. */
#include <stdio.h>

#include <volshade.h>

int main(void)
{
    const vsh_material m = {VSH_UQ15_ONE / 4u, VSH_UQ15_ONE - VSH_UQ15_ONE / 4u, 255, 255, 255, 255};
    size_t library_bytes = 0, header_bytes;
    uint32_t rows = 0;
    (void)vsh_material_table_rows(1, &rows); /* an error leaves 0, which fails below */
    header_bytes = (size_t)rows * VSH_MATERIAL_ROW_WORDS * sizeof(uint32_t);
    /* The last level is full intensity: white; one level below is not. */
    const uint32_t top = vsh_material_shade_level(&m, VSH_NL_LEVELS - 1u);
    const uint32_t below = vsh_material_shade_level(&m, VSH_NL_LEVELS - 2u);
    (void)vsh_material_table_size(1, &library_bytes); /* an error leaves 0, which fails below */
    printf("installed volshade: VSH_OPT_NL_BITS %d, VSH_NL_LEVELS %u; material table %zu B by the library, %zu B by "
           "the headers\n", VSH_OPT_NL_BITS, (unsigned)VSH_NL_LEVELS, library_bytes, header_bytes);
    if (VSH_NL_LEVELS != WANT_LEVELS || library_bytes != header_bytes || vsh_rgba_r(top) != 255 ||
        vsh_rgba_r(below) == 255) {
        printf("install-check: the installed headers do not describe the archive\n");
        return 1;
    }
    return 0;
}
