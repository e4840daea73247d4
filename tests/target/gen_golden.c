/* gen_golden.c - computes the golden vectors on the host (golden.h) and writes them as C.
 *
 * Usage: gen_golden -o FILE.c [--nvol FILE.vshn]
 * (each written to a .tmp name, renamed when complete).  --nvol also writes
 * the normalized test volume in the file format of nvol.h, big-endian, for
 * the target to read back.
 * Inputs are pseudo-random from a fixed seed, with the hard cases (poles, the
 * theta seam, zero gradients, masked materials, extreme gradients) forced in.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "golden.h"
#include "volshade.h"

static uint32_t rng = 0x9E3779B9u;
static uint32_t next(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 17;
    rng ^= rng << 5;
    return rng;
}

static const vsh_material materials[GOLDEN_MATERIALS] = {
    { 3277, 29491, 255, 255, 255, 255 },  /* white, Ka 0.1 Kd 0.9 */
    { 0, 32768, 230, 160, 120, 128 },     /* Ka 0, Kd 1 */
    { 32768, 0, 40, 90, 250, 200 },       /* Ka 1, Kd 0 */
    { 16384, 32768, 255, 255, 255, 255 }, /* Ka + Kd = 1.5: clamps */
    { 8192, 24576, 0, 0, 0, 0 },          /* black, alpha 0 */
};

static golden_light lights[GOLDEN_LIGHTS];
static uint32_t voxels[GOLDEN_TABLE_CASES];
static uint32_t rgba[GOLDEN_TABLE_KERNELS][GOLDEN_TABLE_CASES];
static int16_t nl[GOLDEN_TABLE_CASES];
static golden_trad_case trad[GOLDEN_TRAD_CASES];
static golden_encode_case enc[GOLDEN_ENCODE_CASES];
static int16_t norm_in[GOLDEN_NORM_VOXELS];
static uint8_t classify[4096];
static uint32_t norm_out[GOLDEN_NORM_VOXELS];
static int32_t light_in[GOLDEN_LIGHT_VECTORS][3];
static uint32_t light_out[GOLDEN_LIGHT_VECTORS];
static uint32_t light_q14_fnv;
static uint32_t table_fnv[VSH_LAYOUT_LAST + 1];

static vsh_q14 *tables[VSH_LAYOUT_LAST + 1];
static vsh_q14 lut[VSH_LUT_ENTRIES];
static uint32_t mtab[8 * VSH_NL_LEVELS];
static vsh_trad_material ttab[8];

static void die(const char *what, vsh_status st)
{
    fprintf(stderr, "gen_golden: %s: %s\n", what, vsh_status_name(st));
    exit(1);
}

static void make_tables(void)
{
    int l;
    vsh_status st;
    for (l = VSH_LAYOUT_FIRST; l <= VSH_LAYOUT_LAST; ++l) {
        size_t bytes = vsh_tables_size((vsh_layout)l);
        tables[l] = malloc(bytes);
        if (tables[l] == NULL)
            die("malloc", VSH_ERR_NULL);
        if ((st = vsh_tables_build((vsh_layout)l, tables[l], bytes)) != VSH_OK)
            die("vsh_tables_build", st);
        table_fnv[l] = golden_fnv_q14(tables[l], bytes / 2);
    }
    if ((st = vsh_material_table_build(materials, GOLDEN_MATERIALS, mtab, sizeof mtab)) != VSH_OK)
        die("vsh_material_table_build", st);
    if ((st = vsh_trad_materials_build(materials, GOLDEN_MATERIALS, ttab, sizeof ttab)) != VSH_OK)
        die("vsh_trad_materials_build", st);
}

static void table_cases(void)
{
    int li, k;
    for (li = 0; li < GOLDEN_LIGHTS; ++li) {
        golden_light *L = &lights[li];
        static const uint8_t seam[4] = { 0, 255, 1, 254 };
        L->phi = li < 8 ? (li & 1 ? 255 : 0) : li < 16 ? (uint8_t)(next() & 255u) : (uint8_t)(next() & 255u);
        L->theta = li < 8 ? seam[li & 3] : li < 16 ? seam[li & 3] : (uint8_t)(next() & 255u);
        L->sides = (uint8_t)(li % 3 == 2 ? VSH_TWO_SIDED : VSH_ONE_SIDED);
        L->pad = 0;
    }
    for (k = 0; k < GOLDEN_TABLE_CASES; ++k) {
        uint32_t w = next();
        if (k % 17 == 0)
            w &= 0xFF00FFFFu; /* zero magnitude: ambient only */
        if (k % 13 == 0)
            w = (w & 0x00FFFFFFu) | ((next() % 8u) << 24); /* materials 5..7: padding rows */
        if (k % 29 == 0)
            w = (w & 0xFFFF00FFu) | ((next() & 1u ? 255u : 0u) << 8); /* normal at a pole */
        voxels[k] = w;
    }
}

static void shade_table_cases(void)
{
    int kern, li;
    vsh_status st;
    for (kern = 0; kern < GOLDEN_TABLE_KERNELS; ++kern) {
        for (li = 0; li < GOLDEN_LIGHTS; ++li) {
            vsh_shader s;
            vsh_shader_config c;
            vsh_light light;
            const size_t at = (size_t)li * GOLDEN_VOXELS_PER_LIGHT;
            memset(&c, 0, sizeof c);
            c.kernel = (vsh_kernel)(kern + 1);
            c.layout = kern < 3 ? (vsh_layout)(kern + 1) : VSH_LAYOUT_QUARTER;
            c.tables = tables[c.layout];
            c.table_bytes = vsh_tables_size(c.layout);
            c.lut = lut;
            c.lut_bytes = sizeof lut;
            c.materials = mtab;
            c.material_bytes = sizeof mtab;
            c.n_materials = GOLDEN_MATERIALS;
            c.sides = (vsh_sides)lights[li].sides;
            if ((st = vsh_shader_init(&s, &c)) != VSH_OK)
                die("vsh_shader_init", st);
            (void)vsh_light_from_codes(lights[li].phi, lights[li].theta, &light);
            (void)vsh_shader_set_light(&s, light);
            if ((st = vsh_shade(&s, voxels + at, rgba[kern] + at, GOLDEN_VOXELS_PER_LIGHT)) != VSH_OK)
                die("vsh_shade", st);
            if (kern == 0 && (st = vsh_shade_nl(&s, voxels + at, nl + at, GOLDEN_VOXELS_PER_LIGHT)) != VSH_OK)
                die("vsh_shade_nl", st);
        }
    }
}

static int16_t rand_q15(void)
{
    return (int16_t)((int32_t)(next() % 65536u) - 32768);
}

static void trad_cases(void)
{
    int k, a;
    vsh_status st;
    for (k = 0; k < GOLDEN_TRAD_CASES; ++k) {
        golden_trad_case *t = &trad[k];
        vsh_trad_shader s;
        vsh_light light;
        for (a = 0; a < 3; ++a)
            t->voxel.n[a] = k % 11 == 0 ? 0 : k % 7 == 0 ? (int16_t)(a == 2 ? 32767 : 0) : rand_q15();
        if (k % 5 == 0) { /* a genuine unit normal, from a random direction */
            double v[3], len;
            for (a = 0; a < 3; ++a)
                v[a] = rand_q15();
            len = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
            if (len > 0.0)
                for (a = 0; a < 3; ++a) {
                    double n = v[a] / __builtin_sqrt(len);
                    t->voxel.n[a] = (int16_t)(n * 32767.0 + (n < 0 ? -0.5 : 0.5));
                }
        }
        t->voxel.material = (uint8_t)(next() & 7u);
        t->voxel.magnitude = (uint8_t)next();
        t->light.phi = (uint8_t)next();
        t->light.theta = (uint8_t)next();
        t->light.sides = (uint8_t)(next() & 1u);
        t->light.pad = 0;
        (void)vsh_light_from_codes(t->light.phi, t->light.theta, &light);
        if ((st = vsh_trad_shader_init(&s, &light, (vsh_sides)t->light.sides, ttab, sizeof ttab, GOLDEN_MATERIALS)) != VSH_OK)
            die("vsh_trad_shader_init", st);
        if ((st = vsh_shade_trad_fixed(&s, &t->voxel, &t->rgba, 1)) != VSH_OK)
            die("vsh_shade_trad_fixed", st);
    }
}

static void encode_cases(void)
{
    int k, a;
    for (k = 0; k < GOLDEN_ENCODE_CASES; ++k) {
        golden_encode_case *e = &enc[k];
        uint32_t mag, phi, theta;
        int scale = (int)(next() % 26u);
        vsh_status st;
        for (a = 0; a < 3; ++a) {
            int32_t v = (int32_t)(next() % (2u << scale)) - (int32_t)(1u << scale);
            e->g[a] = v;
        }
        if (k < 8) { /* axes, both signs, and the extremes */
            static const int32_t ext = 1 << 25;
            memset(e->g, 0, sizeof e->g);
            e->g[k % 3] = k & 4 ? -ext : (k & 1 ? 1 : ext);
        }
        if (k == 8)
            memset(e->g, 0, sizeof e->g);
        e->mag_shift = next() % 9u;
        if ((st = vsh_encode_gradient(e->g, e->mag_shift, &mag, &phi, &theta)) != VSH_OK)
            die("vsh_encode_gradient", st);
        e->expect = mag << 16 | phi << 8 | theta;
    }
}

static void normalize_case(void)
{
    int x, y, z, i;
    vsh_volume v;
    vsh_normalize_params p;
    vsh_status st;
    for (z = 0, i = 0; z < GOLDEN_NORM_NZ; ++z)
        for (y = 0; y < GOLDEN_NORM_NY; ++y)
            for (x = 0; x < GOLDEN_NORM_NX; ++x, ++i) {
                int32_t r2 = (x - 6) * (x - 6) + (y - 5) * (y - 5) + 4 * (z - 3) * (z - 3);
                int32_t val = 3000 - 60 * r2 + (int32_t)(next() % 64u);
                if (x == 0 && y == 0)
                    val = z & 1 ? 32767 : -32768; /* 0 beside 65535 in offset terms */
                norm_in[i] = (int16_t)(val < -32768 ? -32768 : val > 32767 ? 32767 : val);
            }
    for (i = 0; i < 4096; ++i)
        classify[i] = (uint8_t)(i < 2048 ? 0 : i < 2100 ? 1 : i < 2200 ? 2 : 3);
    v.data = norm_in;
    v.type = VSH_SCALAR_S16;
    v.nx = GOLDEN_NORM_NX;
    v.ny = GOLDEN_NORM_NY;
    v.nz = GOLDEN_NORM_NZ;
    p.classify = classify;
    p.classify_shift = 4;
    p.weight[0] = 2;
    p.weight[1] = 2;
    p.weight[2] = 1;
    p.mag_shift = 3;
    if ((st = vsh_normalize(&v, &p, norm_out, GOLDEN_NORM_VOXELS)) != VSH_OK)
        die("vsh_normalize", st);
}

static void light_cases(void)
{
    int k, a;
    uint32_t h = VSH_FNV_OFFSET;
    for (k = 0; k < GOLDEN_LIGHT_VECTORS; ++k) {
        vsh_light light;
        int16_t q[3];
        vsh_status st;
        do {
            for (a = 0; a < 3; ++a)
                light_in[k][a] = (int32_t)(next() % (1u << 25)) - (1 << 24);
            if (k < 6) {
                memset(light_in[k], 0, sizeof light_in[k]);
                light_in[k][k % 3] = k < 3 ? 1000 : -1000;
            }
        } while (light_in[k][0] == 0 && light_in[k][1] == 0 && light_in[k][2] == 0);
        if ((st = vsh_light_from_vector(light_in[k][0], light_in[k][1], light_in[k][2], &light)) != VSH_OK)
            die("vsh_light_from_vector", st);
        light_out[k] = (uint32_t)light.phi << 8 | light.theta;
        (void)vsh_light_vector_q14(&light, q);
        for (a = 0; a < 3; ++a) {
            uint32_t w = (uint32_t)(uint16_t)q[a];
            h = vsh_fnv1a_words(h, &w, 1);
        }
    }
    light_q14_fnv = h;
}

#define EMIT_ARRAY(f, decl, n, fmt, ...)                                   \
    do {                                                                    \
        size_t i_;                                                          \
        fprintf(f, "%s = {", decl);                                         \
        for (i_ = 0; i_ < (size_t)(n); ++i_)                                \
            fprintf(f, "%s" fmt ",", i_ % 8 == 0 ? "\n    " : " ", __VA_ARGS__); \
        fprintf(f, "\n};\n");                                               \
    } while (0)

static void emit(FILE *f)
{
    int k;
    fprintf(f, "/* golden_vectors.c - generated by tests/target/gen_golden.c; do not edit. */\n"
               "#include \"golden.h\"\n\n");
    fprintf(f, "const vsh_material golden_materials[GOLDEN_MATERIALS] = {\n");
    for (k = 0; k < GOLDEN_MATERIALS; ++k)
        fprintf(f, "    { %u, %u, %u, %u, %u, %u },\n", materials[k].ka, materials[k].kd, materials[k].r,
                materials[k].g, materials[k].b, materials[k].a);
    fprintf(f, "};\n");
    EMIT_ARRAY(f, "const uint32_t golden_table_fnv[VSH_LAYOUT_LAST + 1]", VSH_LAYOUT_LAST + 1, "%uu", table_fnv[i_]);
    EMIT_ARRAY(f, "const golden_light golden_lights[GOLDEN_LIGHTS]", GOLDEN_LIGHTS, "{ %u, %u, %u, 0 }",
               lights[i_].phi, lights[i_].theta, lights[i_].sides);
    EMIT_ARRAY(f, "const uint32_t golden_voxels[GOLDEN_TABLE_CASES]", GOLDEN_TABLE_CASES, "0x%08xu", voxels[i_]);
    fprintf(f, "const uint32_t golden_rgba[GOLDEN_TABLE_KERNELS][GOLDEN_TABLE_CASES] = {");
    for (k = 0; k < GOLDEN_TABLE_KERNELS; ++k) {
        size_t i;
        fprintf(f, "\n  {");
        for (i = 0; i < GOLDEN_TABLE_CASES; ++i)
            fprintf(f, "%s0x%08xu,", i % 8 == 0 ? "\n    " : " ", rgba[k][i]);
        fprintf(f, "\n  },");
    }
    fprintf(f, "\n};\n");
    EMIT_ARRAY(f, "const int16_t golden_nl[GOLDEN_TABLE_CASES]", GOLDEN_TABLE_CASES, "%d", nl[i_]);
    EMIT_ARRAY(f, "const golden_trad_case golden_trad[GOLDEN_TRAD_CASES]", GOLDEN_TRAD_CASES,
               "{ { { %d, %d, %d }, %u, %u }, { %u, %u, %u, 0 }, 0x%08xu }", trad[i_].voxel.n[0], trad[i_].voxel.n[1],
               trad[i_].voxel.n[2], trad[i_].voxel.material, trad[i_].voxel.magnitude, trad[i_].light.phi,
               trad[i_].light.theta, trad[i_].light.sides, trad[i_].rgba);
    EMIT_ARRAY(f, "const golden_encode_case golden_encode[GOLDEN_ENCODE_CASES]", GOLDEN_ENCODE_CASES,
               "{ { %d, %d, %d }, %u, 0x%06xu }", enc[i_].g[0], enc[i_].g[1], enc[i_].g[2], enc[i_].mag_shift,
               enc[i_].expect);
    EMIT_ARRAY(f, "const int16_t golden_norm_in[GOLDEN_NORM_VOXELS]", GOLDEN_NORM_VOXELS, "%d", norm_in[i_]);
    EMIT_ARRAY(f, "const uint8_t golden_norm_classify[4096]", 4096, "%u", classify[i_]);
    EMIT_ARRAY(f, "const uint32_t golden_norm_out[GOLDEN_NORM_VOXELS]", GOLDEN_NORM_VOXELS, "0x%08xu", norm_out[i_]);
    EMIT_ARRAY(f, "const int32_t golden_light_in[GOLDEN_LIGHT_VECTORS][3]", GOLDEN_LIGHT_VECTORS, "{ %d, %d, %d }",
               light_in[i_][0], light_in[i_][1], light_in[i_][2]);
    EMIT_ARRAY(f, "const uint32_t golden_light_out[GOLDEN_LIGHT_VECTORS]", GOLDEN_LIGHT_VECTORS, "0x%04xu", light_out[i_]);
    fprintf(f, "const uint32_t golden_light_q14_fnv = %uu;\n", light_q14_fnv);
}

static int write_nvol(const char *path)
{
    char tmp[4096];
    static uint8_t bytes[VSH_NVOL_HEADER_BYTES + 4 * GOLDEN_NORM_VOXELS];
    FILE *f;
    if (vsh_nvol_make_header(GOLDEN_NORM_NX, GOLDEN_NORM_NY, GOLDEN_NORM_NZ, VSH_NVOL_BIG_ENDIAN, norm_out, bytes) != VSH_OK
        || vsh_nvol_encode(VSH_NVOL_BIG_ENDIAN, norm_out, GOLDEN_NORM_VOXELS, bytes + VSH_NVOL_HEADER_BYTES) != VSH_OK)
        return -1;
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    f = fopen(tmp, "wb");
    if (f == NULL)
        return -1;
    if (fwrite(bytes, 1, sizeof bytes, f) != sizeof bytes || fclose(f) != 0 || rename(tmp, path) != 0) {
        remove(tmp);
        return -1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    char tmp[4096];
    FILE *f;
    if ((argc != 3 && argc != 5) || strcmp(argv[1], "-o") != 0 || (argc == 5 && strcmp(argv[3], "--nvol") != 0)) {
        fprintf(stderr, "usage: gen_golden -o FILE.c [--nvol FILE.vshn]\n");
        return 2;
    }
    make_tables();
    table_cases();
    shade_table_cases();
    trad_cases();
    encode_cases();
    normalize_case();
    light_cases();
    snprintf(tmp, sizeof tmp, "%s.tmp", argv[2]);
    f = fopen(tmp, "w");
    if (f == NULL) {
        perror(tmp);
        return 1;
    }
    emit(f);
    if (fclose(f) != 0 || rename(tmp, argv[2]) != 0) {
        perror(argv[2]);
        remove(tmp);
        return 1;
    }
    if (argc == 5 && write_nvol(argv[4]) != 0) {
        perror(argv[4]);
        return 1;
    }
    return 0;
}
