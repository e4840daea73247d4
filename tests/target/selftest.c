/* selftest.c - the library on a MIPS target (under qemu-user) against the host's golden vectors.
 *
 * Usage: selftest [FILE.vshn]   Recomputes every golden result with the
 * target build and compares bits; with a file, also reads a normalized volume
 * that the host wrote and compares it with the target's own normalization.
 * Ends with "N passed, N failed"; exit status 1 on any failure.
 */
#include "golden.h"
#include "sys.h"
#include "volshade.h"
#include "vsh_port.h"

static uint32_t passed, failed;

static void check(int ok, const char *what, uint32_t index, uint32_t got, uint32_t want)
{
    if (ok) {
        ++passed;
        return;
    }
    if (++failed <= 20) {
        out_str("FAIL ");
        out_str(what);
        out_str(" #");
        out_u32(index);
        out_str(": got ");
        out_hex(got);
        out_str(", want ");
        out_hex(want);
        out_str("\n");
    }
}

static vsh_q14 t768[VSH_PAPER768_ENTRIES], t128[VSH_PAPER128_ENTRIES], tq[VSH_QUARTER_ENTRIES];
static vsh_q14 lut[VSH_LUT_ENTRIES];
static uint32_t mtab[8 * VSH_NL_LEVELS];
static vsh_trad_material ttab[8];
static uint32_t rgba[GOLDEN_VOXELS_PER_LIGHT];
static int16_t nl[GOLDEN_VOXELS_PER_LIGHT];
static uint32_t norm[GOLDEN_NORM_VOXELS];
static uint8_t file_buf[VSH_NVOL_HEADER_BYTES + 4 * GOLDEN_NORM_VOXELS + 1];

static vsh_q14 *layout_tables(int layout)
{
    return layout == VSH_LAYOUT_PAPER768 ? t768 : layout == VSH_LAYOUT_PAPER128 ? t128 : tq;
}

static void check_tables(void)
{
    int l;
    for (l = VSH_LAYOUT_FIRST; l <= VSH_LAYOUT_LAST; ++l) {
        size_t bytes = vsh_tables_size((vsh_layout)l);
        const vsh_q14 *rom = vsh_rom_tables((vsh_layout)l);
        uint32_t h;
        check(vsh_tables_build((vsh_layout)l, layout_tables(l), bytes) == VSH_OK, "tables_build", (uint32_t)l, 0, 0);
        h = golden_fnv_q14(layout_tables(l), bytes / 2);
        check(h == golden_table_fnv[l], "table checksum (run time)", (uint32_t)l, h, golden_table_fnv[l]);
        h = rom != NULL ? golden_fnv_q14(rom, bytes / 2) : 0u;
        check(h == golden_table_fnv[l], "table checksum (ROM)", (uint32_t)l, h, golden_table_fnv[l]);
    }
    check(vsh_material_table_build(golden_materials, GOLDEN_MATERIALS, mtab, sizeof mtab) == VSH_OK, "materials", 0, 0, 0);
    check(vsh_trad_materials_build(golden_materials, GOLDEN_MATERIALS, ttab, sizeof ttab) == VSH_OK, "trad materials", 0, 0, 0);
}

static void check_table_kernels(void)
{
    int kern, li, i;
    static const char *names[GOLDEN_TABLE_KERNELS] = { "paper768", "paper128", "quarter", "lut" };
    for (kern = 0; kern < GOLDEN_TABLE_KERNELS; ++kern) {
        for (li = 0; li < GOLDEN_LIGHTS; ++li) {
            vsh_shader s;
            vsh_shader_config c = { 0 };
            vsh_light light;
            const uint32_t at = (uint32_t)li * GOLDEN_VOXELS_PER_LIGHT;
            c.kernel = (vsh_kernel)(kern + 1);
            c.layout = kern < 3 ? (vsh_layout)(kern + 1) : VSH_LAYOUT_QUARTER;
            c.tables = layout_tables(c.layout);
            c.table_bytes = vsh_tables_size(c.layout);
            c.lut = lut;
            c.lut_bytes = sizeof lut;
            c.materials = mtab;
            c.material_bytes = sizeof mtab;
            c.n_materials = GOLDEN_MATERIALS;
            c.sides = (vsh_sides)golden_lights[li].sides;
            if (vsh_shader_init(&s, &c) != VSH_OK || vsh_light_from_codes(golden_lights[li].phi, golden_lights[li].theta, &light) != VSH_OK
                || vsh_shader_set_light(&s, light) != VSH_OK
                || vsh_shade(&s, golden_voxels + at, rgba, GOLDEN_VOXELS_PER_LIGHT) != VSH_OK) {
                check(0, names[kern], at, 0, 0);
                continue;
            }
            for (i = 0; i < GOLDEN_VOXELS_PER_LIGHT; ++i)
                check(rgba[i] == golden_rgba[kern][at + (uint32_t)i], names[kern], at + (uint32_t)i, rgba[i],
                      golden_rgba[kern][at + (uint32_t)i]);
            if (kern == 0 && vsh_shade_nl(&s, golden_voxels + at, nl, GOLDEN_VOXELS_PER_LIGHT) == VSH_OK)
                for (i = 0; i < GOLDEN_VOXELS_PER_LIGHT; ++i)
                    check(nl[i] == golden_nl[at + (uint32_t)i], "N.L", at + (uint32_t)i, (uint32_t)(uint16_t)nl[i],
                          (uint32_t)(uint16_t)golden_nl[at + (uint32_t)i]);
        }
    }
}

static void check_trad(void)
{
    uint32_t k;
    for (k = 0; k < GOLDEN_TRAD_CASES; ++k) {
        const golden_trad_case *t = &golden_trad[k];
        vsh_trad_shader s;
        vsh_light light;
        uint32_t out = 0;
        (void)vsh_light_from_codes(t->light.phi, t->light.theta, &light);
        (void)vsh_trad_shader_init(&s, &light, (vsh_sides)t->light.sides, ttab, sizeof ttab, GOLDEN_MATERIALS);
        (void)vsh_shade_trad_fixed(&s, &t->voxel, &out, 1);
        check(out == t->rgba, "trad_fixed", k, out, t->rgba);
    }
}

static void check_encode(void)
{
    uint32_t k;
    for (k = 0; k < GOLDEN_ENCODE_CASES; ++k) {
        const golden_encode_case *e = &golden_encode[k];
        uint32_t mag = 0, phi = 0, theta = 0, got;
        (void)vsh_encode_gradient(e->g, e->mag_shift, &mag, &phi, &theta);
        got = mag << 16 | phi << 8 | theta;
        check(got == e->expect, "encode_gradient", k, got, e->expect);
    }
}

static void check_normalize(void)
{
    vsh_volume v;
    vsh_normalize_params p;
    uint32_t i;
    v.data = golden_norm_in;
    v.type = VSH_SCALAR_S16;
    v.nx = GOLDEN_NORM_NX;
    v.ny = GOLDEN_NORM_NY;
    v.nz = GOLDEN_NORM_NZ;
    p.classify = golden_norm_classify;
    p.classify_shift = 4;
    p.weight[0] = 2;
    p.weight[1] = 2;
    p.weight[2] = 1;
    p.mag_shift = 3;
    check(vsh_normalize(&v, &p, norm, GOLDEN_NORM_VOXELS) == VSH_OK, "normalize", 0, 0, 0);
    for (i = 0; i < GOLDEN_NORM_VOXELS; ++i)
        check(norm[i] == golden_norm_out[i], "normalize", i, norm[i], golden_norm_out[i]);
}

static void check_lights(void)
{
    uint32_t k, h = VSH_FNV_OFFSET;
    for (k = 0; k < GOLDEN_LIGHT_VECTORS; ++k) {
        vsh_light light = { 0, 0 };
        int16_t q[3] = { 0, 0, 0 };
        uint32_t got;
        int a;
        (void)vsh_light_from_vector(golden_light_in[k][0], golden_light_in[k][1], golden_light_in[k][2], &light);
        got = (uint32_t)light.phi << 8 | light.theta;
        check(got == golden_light_out[k], "light_from_vector", k, got, golden_light_out[k]);
        (void)vsh_light_vector_q14(&light, q);
        for (a = 0; a < 3; ++a) {
            uint32_t w = (uint32_t)(uint16_t)q[a];
            h = vsh_fnv1a_words(h, &w, 1);
        }
    }
    check(h == golden_light_q14_fnv, "light_vector_q14 checksum", 0, h, golden_light_q14_fnv);
}

/* The normalized volume the host wrote (nvol.h), against our normalization. */
static void check_nvol_file(const char *path)
{
    long fd = sys_open(path, 0), n, total = 0;
    vsh_nvol_info info;
    uint32_t i, w;
    if (fd < 0) {
        out_str("cannot open ");
        out_str(path);
        out_str("\n");
        check(0, "nvol open", 0, (uint32_t)-fd, 0);
        return;
    }
    while ((n = sys_read((int)fd, file_buf + total, sizeof file_buf - (size_t)total)) > 0)
        total += n;
    (void)sys_close((int)fd);
    check(vsh_nvol_parse_header(file_buf, (size_t)total, &info) == VSH_OK, "nvol header", 0, (uint32_t)total, 0);
    check(info.nx == GOLDEN_NORM_NX && info.ny == GOLDEN_NORM_NY && info.nz == GOLDEN_NORM_NZ, "nvol dims", 0, info.nx, GOLDEN_NORM_NX);
    check(info.checksum == vsh_fnv1a_words(VSH_FNV_OFFSET, norm, GOLDEN_NORM_VOXELS), "nvol checksum", 0, info.checksum, 0);
    for (i = 0; i < GOLDEN_NORM_VOXELS && i < info.voxels; ++i) {
        (void)vsh_nvol_decode(&info, file_buf + VSH_NVOL_HEADER_BYTES, i, 1, &w);
        check(w == norm[i], "nvol voxel", i, w, norm[i]);
    }
}

int vsh_selftest_main(long *sp)
{
    long argc = sp[0];
    char **argv = (char **)(sp + 1);
    out_str("volshade self-test, port " VSH_PORT_NAME ", ");
    out_str(VSH_PORT_BIG_ENDIAN ? "big-endian\n" : "little-endian\n");
    check_tables();
    check_table_kernels();
    check_trad();
    check_encode();
    check_normalize();
    check_lights();
    if (argc > 1)
        check_nvol_file(argv[1]);
    out_u32(passed);
    out_str(" passed, ");
    out_u32(failed);
    out_str(" failed\n");
    return failed == 0u ? 0 : 1;
}
