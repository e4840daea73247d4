/* gen_golden.c - computes the golden vectors on the host (golden.h) and writes them as C.
 *
 * Usage: gen_golden -o FILE.c [--nvol FILE.vshn]
 * (each written to a .tmp name, renamed when complete).  --nvol also writes
 * the normalized test volume in the file format of nvol.h, big-endian, for
 * the target to read back.
 * Inputs are pseudo-random from a fixed seed, with the hard cases (poles, the
 * theta seam, zero gradients, masked materials, extreme gradients) forced in;
 * and the hard-case set of golden.h (tests/test_hardcases*.c's cases), which
 * the generator refuses to write if it breaks one of the suite's invariants;
 * and four small renders (render.h) of a 24^3 volume, whose images must not
 * be nearly black.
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
static uint32_t mtab[8 * VSH_MATERIAL_ROW_WORDS];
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
        size_t bytes = 0;
        if ((st = vsh_tables_size((vsh_layout)l, &bytes)) != VSH_OK)
            die("vsh_tables_size", st);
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
            if (vsh_tables_size(c.layout, &c.table_bytes) != VSH_OK)
                die("vsh_tables_size", VSH_ERR_LAYOUT);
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
    p.weight_q8[0] = 2u * VSH_WEIGHT_ONE;
    p.weight_q8[1] = 2u * VSH_WEIGHT_ONE;
    p.weight_q8[2] = 1u * VSH_WEIGHT_ONE;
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


/* ---- the hard-case set (golden.h; the properties are tests/test_hardcases*.c's) ---- */

static const vsh_material hard_materials[GOLDEN_HARD_MATERIALS] = {
    { 0, 32768, 255, 255, 255, 255 },     /* Ka 0, Kd 1, white */
    { 32768, 0, 10, 20, 30, 0 },          /* Ka 1, Kd 0, alpha 0 */
    { 0, 0, 255, 255, 255, 255 },         /* Ka = Kd = 0 */
    { 16384, 16384, 255, 255, 255, 255 }, /* Ka + Kd = 1, white */
    { 32768, 32768, 255, 0, 128, 128 },   /* Ka + Kd = 2: clamps */
    { 16384, 16384, 0, 0, 0, 0 },         /* black, alpha 0 */
    { 1, 32767, 255, 255, 255, 255 },     /* Ka + Kd = 1, lopsided */
    { 6554, 19661, 200, 100, 50, 77 },    /* Ka 0.2, Kd 0.6 */
};

static uint32_t hard_mtab[GOLDEN_HARD_MATERIALS * VSH_MATERIAL_ROW_WORDS];
static vsh_trad_material hard_ttab[GOLDEN_HARD_MATERIALS];
static uint32_t hard_material_fnv;
static golden_light hard_lights[GOLDEN_HARD_LIGHTS];
static uint32_t hard_voxels[GOLDEN_HARD_VOXELS];
static int16_t hard_nl[GOLDEN_HARD_CASES];
static uint32_t hard_rgba[GOLDEN_HARD_SHADERS][GOLDEN_HARD_CASES];
static int16_t hard_sat_nl[GOLDEN_HARD_CASES];
static uint32_t hard_sat_rgba[GOLDEN_HARD_CASES];
static golden_trad_case hard_trad[GOLDEN_HARD_TRAD_CASES];
static int16_t hard_trad_nl[GOLDEN_HARD_TRAD_CASES];
static golden_encode_case hard_enc[GOLDEN_HARD_ENCODES];
static golden_hard_volume hard_vols[GOLDEN_HARD_VOLUMES];
static int32_t hard_samples[GOLDEN_HARD_SAMPLES];
static uint8_t hard_classify[256];
static uint32_t hard_words[GOLDEN_HARD_SAMPLES];
static golden_shape hard_shapes[GOLDEN_HARD_SHAPES];
static int32_t hard_light_in[GOLDEN_HARD_LIGHT_VECTORS][3];
static uint32_t hard_light_out[GOLDEN_HARD_LIGHT_VECTORS];
static int16_t hard_light_q14[GOLDEN_HARD_LIGHT_VECTORS][3];

static void hard_setup(void)
{
    static const uint8_t lp[6] = { 0, 1, 127, 128, 254, 255 }, lt[5] = { 0, 1, 128, 254, 255 };
    static const uint8_t np[8] = { 0, 1, 2, 127, 128, 253, 254, 255 }, nt[8] = { 0, 1, 64, 127, 128, 192, 254, 255 };
    vsh_status st;
    int i;
    if ((st = vsh_material_table_build(hard_materials, GOLDEN_HARD_MATERIALS, hard_mtab, sizeof hard_mtab)) != VSH_OK)
        die("hard material table", st);
    if ((st = vsh_trad_materials_build(hard_materials, GOLDEN_HARD_MATERIALS, hard_ttab, sizeof hard_ttab)) != VSH_OK)
        die("hard trad materials", st);
    hard_material_fnv = vsh_fnv1a_words(VSH_FNV_OFFSET, hard_mtab, GOLDEN_HARD_MATERIALS * VSH_MATERIAL_ROW_WORDS);
    for (i = 0; i < GOLDEN_HARD_LIGHTS; ++i) {
        hard_lights[i].phi = lp[i / 5];
        hard_lights[i].theta = lt[i % 5];
        hard_lights[i].sides = 0;
        hard_lights[i].pad = 0;
    }
    for (i = 0; i < 64; ++i) /* pole, seam and equator codes, the index extremes */
        hard_voxels[i] = vsh_voxel_pack((uint32_t)i & 7u, 1u + (uint32_t)(i * 37) % 255u, np[i / 8], nt[i % 8]);
    for (i = 64; i < 72; ++i) /* zero gradients, canonical */
        hard_voxels[i] = vsh_voxel_pack((uint32_t)i & 7u, 0, 0, 0);
    for (i = 72; i < 80; ++i) /* magnitude 0 with any phi and theta: still ambient only */
        hard_voxels[i] = vsh_voxel_pack((uint32_t)i & 7u, 0, next() & 255u, next() & 255u);
    for (i = 80; i < GOLDEN_HARD_VOXELS; ++i) { /* random, materials past 7 masked */
        uint32_t w = next();
        if (((w >> 16) & 255u) == 0u)
            w |= 1u << 16;
        hard_voxels[i] = w;
    }
}

static void hard_shader(vsh_shader *s, int k, vsh_q14 *const *tabs, vsh_sides sides)
{
    vsh_shader_config c;
    vsh_status st;
    memset(&c, 0, sizeof c);
    c.kernel = k < 3 ? (vsh_kernel)(k + 1) : VSH_KERNEL_LUT;
    c.layout = (vsh_layout)(k % 3 + 1);
    c.tables = tabs[c.layout];
    if (vsh_tables_size(c.layout, &c.table_bytes) != VSH_OK)
        die("vsh_tables_size", VSH_ERR_LAYOUT);
    c.lut = lut;
    c.lut_bytes = sizeof lut;
    c.materials = hard_mtab;
    c.material_bytes = sizeof hard_mtab;
    c.n_materials = GOLDEN_HARD_MATERIALS;
    c.sides = sides;
    if ((st = vsh_shader_init(s, &c)) != VSH_OK)
        die("hard shader", st);
}

/* All six shaders on the real tables, then on the saturating tables; the
 * generator refuses vectors that break the suite's invariants. */
static void hard_table_cases(void)
{
    vsh_q14 *sign[VSH_LAYOUT_LAST + 1] = { NULL };
    int16_t nl[GOLDEN_HARD_VOXELS];
    int l, k, li, sides, i;
    for (l = VSH_LAYOUT_FIRST; l <= VSH_LAYOUT_LAST; ++l) {
        size_t bytes = 0;
        if (vsh_tables_size((vsh_layout)l, &bytes) != VSH_OK)
            die("vsh_tables_size", VSH_ERR_LAYOUT);
        sign[l] = malloc(bytes);
        if (sign[l] == NULL)
            die("malloc", VSH_ERR_NULL);
        golden_sign_tables((vsh_layout)l, sign[l]);
    }
    for (k = 0; k < GOLDEN_HARD_SHADERS; ++k)
        for (li = 0; li < GOLDEN_HARD_LIGHTS; ++li)
            for (sides = 0; sides < 2; ++sides) {
                const size_t at = ((size_t)li * 2 + (size_t)sides) * GOLDEN_HARD_VOXELS;
                vsh_shader s;
                vsh_light light;
                uint32_t sat[GOLDEN_HARD_VOXELS];
                (void)vsh_light_from_codes(hard_lights[li].phi, hard_lights[li].theta, &light);
                hard_shader(&s, k, tables, (vsh_sides)sides);
                (void)vsh_shader_set_light(&s, light);
                (void)vsh_shade(&s, hard_voxels, hard_rgba[k] + at, GOLDEN_HARD_VOXELS);
                (void)vsh_shade_nl(&s, hard_voxels, nl, GOLDEN_HARD_VOXELS);
                for (i = 0; i < GOLDEN_HARD_VOXELS; ++i) {
                    uint32_t w = hard_voxels[i], m = vsh_voxel_material(w) & (GOLDEN_HARD_MATERIALS - 1u);
                    if (k == 0)
                        hard_nl[at + (size_t)i] = nl[i];
                    else if (nl[i] != hard_nl[at + (size_t)i])
                        die("hard cases: the table shaders disagree on N.L", VSH_ERR_RANGE);
                    if (vsh_voxel_magnitude(w) == 0u
                        && (nl[i] != 0 || hard_rgba[k][at + (size_t)i] != vsh_material_shade_level(&hard_materials[m], 0)))
                        die("hard cases: a zero gradient is not ambient only", VSH_ERR_RANGE);
                }
                hard_shader(&s, k, sign, (vsh_sides)sides);
                (void)vsh_shader_set_light(&s, light);
                (void)vsh_shade(&s, hard_voxels, sat, GOLDEN_HARD_VOXELS);
                (void)vsh_shade_nl(&s, hard_voxels, nl, GOLDEN_HARD_VOXELS);
                for (i = 0; i < GOLDEN_HARD_VOXELS; ++i) {
                    uint32_t w = hard_voxels[i], p = vsh_voxel_phi(w);
                    int32_t sum = golden_sign_entry((int32_t)light.phi - (int32_t)p)
                                + golden_sign_entry((int32_t)(light.phi + p + 1u));
                    int32_t want = sum > 16384 ? 16384 : sum < -16384 ? -16384 : sum;
                    if (want < 0)
                        want = sides ? -want : 0;
                    if (vsh_voxel_magnitude(w) == 0u)
                        want = 0;
                    if (nl[i] != want)
                        die("hard cases: N.L on the saturating tables is not clamp(F + G)", VSH_ERR_RANGE);
                    if (k == 0) {
                        hard_sat_nl[at + (size_t)i] = nl[i];
                        hard_sat_rgba[at + (size_t)i] = sat[i];
                    } else if (sat[i] != hard_sat_rgba[at + (size_t)i]) {
                        die("hard cases: the shaders disagree on the saturating tables", VSH_ERR_RANGE);
                    }
                }
            }
    for (l = VSH_LAYOUT_FIRST; l <= VSH_LAYOUT_LAST; ++l)
        free(sign[l]);
}

static int16_t q15_of(double v)
{
    return (int16_t)(v < 0 ? -(int32_t)(-v * 32767.0 + 0.5) : (int32_t)(v * 32767.0 + 0.5));
}

static void hard_trad_cases(void)
{
    static const int16_t fixed[10][3] = {
        { 0, 0, 0 }, { 0, 0, 32767 }, { 0, 0, -32767 }, { 0, 0, -32768 }, { 32767, 0, 0 },
        { -32767, 0, 0 }, { 0, 32767, 0 }, { 0, -32768, 0 }, { 32767, 32767, 32767 }, { -32768, -32768, -32768 },
    };
    static const uint16_t codes[6] = { 0x0000, 0xFF80, 0x8000, 0x80FF, 0x01FF, 0xFE01 };
    vsh_trad_voxel n[GOLDEN_HARD_TRAD_NORMALS];
    int i, a, li, sides;
    for (i = 0; i < GOLDEN_HARD_TRAD_NORMALS; ++i) {
        if (i < 10) {
            for (a = 0; a < 3; ++a)
                n[i].n[a] = fixed[i][a];
        } else { /* the direction a pole or seam code stands for (voxel.h) */
            double pi = 3.14159265358979323846, p = ((codes[i - 10] >> 8) + 0.5) * pi / 256.0;
            double t = (codes[i - 10] & 255u) * 2.0 * pi / 256.0;
            n[i].n[0] = q15_of(__builtin_sin(p) * __builtin_cos(t));
            n[i].n[1] = q15_of(__builtin_sin(p) * __builtin_sin(t));
            n[i].n[2] = q15_of(__builtin_cos(p));
        }
        n[i].material = (uint8_t)(i & 7);
        n[i].magnitude = (uint8_t)(i == 0 ? 0 : 200);
    }
    for (li = 0; li < GOLDEN_HARD_LIGHTS; ++li)
        for (sides = 0; sides < 2; ++sides)
            for (i = 0; i < GOLDEN_HARD_TRAD_NORMALS; ++i) {
                size_t at = ((size_t)li * 2 + (size_t)sides) * GOLDEN_HARD_TRAD_NORMALS + (size_t)i;
                golden_trad_case *t = &hard_trad[at];
                vsh_trad_shader s;
                vsh_light light;
                vsh_status st;
                t->voxel = n[i];
                t->light = hard_lights[li];
                t->light.sides = (uint8_t)sides;
                (void)vsh_light_from_codes(t->light.phi, t->light.theta, &light);
                if ((st = vsh_trad_shader_init(&s, &light, (vsh_sides)sides, hard_ttab, sizeof hard_ttab,
                                               GOLDEN_HARD_MATERIALS)) != VSH_OK)
                    die("hard trad shader", st);
                (void)vsh_shade_trad_fixed(&s, &t->voxel, &t->rgba, 1);
                (void)vsh_shade_nl_trad_fixed(&s, &t->voxel, &hard_trad_nl[at], 1);
                if (i == 0 && t->rgba != vsh_material_shade_level(&hard_materials[0], 0))
                    die("hard cases: trad_fixed zero normal is not ambient only", VSH_ERR_RANGE);
            }
}

static void hard_encode_cases(void)
{
    static const int32_t lim[3] = { -(1 << 25), 0, 1 << 25 }, big[3] = { -2097120, 0, 2097120 };
    static const int32_t seam_x[6] = { 256, -256, 65535, -65535, 1 << 25, -(1 << 25) };
    static const uint32_t shifts[4] = { 0, 12, 13, 24 };
    int k = 0, i, a, b, c;
    for (i = 0; i < 343; ++i) /* [-3, 3]^3, zero included */
        for (a = 0; a < 2; ++a, ++k) {
            hard_enc[k].g[0] = i / 49 - 3;
            hard_enc[k].g[1] = (i / 7) % 7 - 3;
            hard_enc[k].g[2] = i % 7 - 3;
            hard_enc[k].mag_shift = a ? 24u : 0u;
        }
    for (i = 0; i < 4; ++i, ++k) { /* the poles */
        hard_enc[k].g[0] = hard_enc[k].g[1] = 0;
        hard_enc[k].g[2] = (i & 1 ? -1 : 1) * (i & 2 ? 1 << 25 : 1);
        hard_enc[k].mag_shift = 0;
    }
    for (i = 0; i < 18; ++i, ++k) { /* either side of the theta seam, and of theta = pi */
        hard_enc[k].g[0] = seam_x[i / 3];
        hard_enc[k].g[1] = i % 3 - 1;
        hard_enc[k].g[2] = 7;
        hard_enc[k].mag_shift = 0;
    }
    for (a = 0; a < 3; ++a)
        for (b = 0; b < 3; ++b)
            for (c = 0; c < 3; ++c) {
                if (a == 1 && b == 1 && c == 1)
                    continue;
                hard_enc[k].g[0] = lim[a]; /* the encoder's limit */
                hard_enc[k].g[1] = lim[b];
                hard_enc[k].g[2] = lim[c];
                hard_enc[k].mag_shift = shifts[k & 3];
                ++k;
                hard_enc[k].g[0] = big[a]; /* the largest gradient normalization forms */
                hard_enc[k].g[1] = big[b];
                hard_enc[k].g[2] = big[c];
                hard_enc[k].mag_shift = shifts[k & 3];
                ++k;
            }
    while (k < GOLDEN_HARD_ENCODES) {
        for (a = 0; a < 3; ++a)
            hard_enc[k].g[a] = (int32_t)(next() % 33u) - 16;
        hard_enc[k].mag_shift = next() % 25u;
        ++k;
    }
    if (k != GOLDEN_HARD_ENCODES)
        die("hard encode cases: count", VSH_ERR_SIZE);
    for (k = 0; k < GOLDEN_HARD_ENCODES; ++k) {
        uint32_t mag, phi, theta;
        vsh_status st = vsh_encode_gradient(hard_enc[k].g, hard_enc[k].mag_shift, &mag, &phi, &theta);
        if (st != VSH_OK)
            die("hard vsh_encode_gradient", st);
        hard_enc[k].expect = mag << 16 | phi << 8 | theta;
    }
}

static int32_t type_lo(int type)
{
    return type == VSH_SCALAR_S8 ? -128 : type == VSH_SCALAR_S16 ? -32768 : 0;
}

static int32_t type_hi(int type)
{
    return type == VSH_SCALAR_U8 ? 255 : type == VSH_SCALAR_S8 ? 127 : type == VSH_SCALAR_U16 ? 65535 : 32767;
}

static void hard_volume_cases(void)
{
    static const struct {
        uint8_t type, mag_shift, w[3];
        uint32_t n[3];
    } spec[GOLDEN_HARD_VOLUMES] = {
        { VSH_SCALAR_U16, 0, { 16, 16, 16 }, { 2, 2, 2 } },  /* 0: 0 beside 65535, corner */
        { VSH_SCALAR_S16, 12, { 16, 16, 16 }, { 2, 2, 2 } }, /* 1: -32768 beside 32767, corner */
        { VSH_SCALAR_U16, 13, { 1, 16, 2 }, { 5, 4, 3 } },   /* 2: 0 / 65535 steps */
        { VSH_SCALAR_U8, 2, { 3, 1, 16 }, { 4, 3, 5 } },     /* 3: constant 255: zero gradients */
        { VSH_SCALAR_S8, 2, { 3, 1, 16 }, { 5, 5, 5 } },     /* 4: spike: zero gradient at the centre */
        { VSH_SCALAR_U16, 3, { 2, 2, 1 }, { 9, 7, 5 } },     /* 5: one-LSB noise */
        { VSH_SCALAR_S16, 24, { 16, 16, 16 }, { 9, 7, 5 } }, /* 6: one-LSB noise around -1 */
        { VSH_SCALAR_U8, 0, { 1, 1, 1 }, { 1, 1, 1 } },      /* 7: 1x1x1 */
        { VSH_SCALAR_S8, 5, { 7, 2, 9 }, { 1, 6, 5 } },      /* 8: 1xNxM */
        { VSH_SCALAR_U16, 1, { 4, 11, 16 }, { 17, 2, 3 } },  /* 9: odd, non-cubic, extremes */
    };
    uint32_t first = 0, v, i, x, y, z;
    vsh_status st;
    for (i = 0; i < 256u; ++i)
        hard_classify[i] = (uint8_t)((i * 151u + 7u) ^ (i >> 3));
    for (v = 0; v < GOLDEN_HARD_VOLUMES; ++v) {
        golden_hard_volume *h = &hard_vols[v];
        const int type = spec[v].type;
        const int32_t lo = type_lo(type), hi = type_hi(type);
        uint32_t n = spec[v].n[0] * spec[v].n[1] * spec[v].n[2];
        void *data;
        vsh_volume vol;
        vsh_normalize_params p;
        memset(h, 0, sizeof *h);
        h->type = spec[v].type;
        h->classify_shift = (uint8_t)(type == VSH_SCALAR_U8 || type == VSH_SCALAR_S8 ? 0 : 8);
        h->mag_shift = spec[v].mag_shift;
        memcpy(h->weight, spec[v].w, 3);
        h->nx = spec[v].n[0];
        h->ny = spec[v].n[1];
        h->nz = spec[v].n[2];
        h->first = first;
        if (first + n > GOLDEN_HARD_SAMPLES)
            die("hard volumes: too many samples", VSH_ERR_SIZE);
        for (z = 0, i = first; z < h->nz; ++z)
            for (y = 0; y < h->ny; ++y)
                for (x = 0; x < h->nx; ++x, ++i) {
                    int32_t s;
                    switch (v) {
                    case 0: case 1: s = x + y + z >= 1 ? hi : lo; break;
                    case 2: s = (x >= 2) != (y >= 2 && z != 1) ? hi : lo; break;
                    case 3: s = hi; break;
                    case 4: s = x == 2 && y == 2 && z == 2 ? lo : hi; break;
                    case 5: s = 40000 + (int32_t)(next() & 1u); break;
                    case 6: s = -1 + (int32_t)(next() & 1u); break;
                    case 7: s = 9; break;
                    default: s = i % 7u == 3u ? (i & 1u ? hi : lo) : lo + (int32_t)(next() % (uint32_t)(hi - lo + 1)); break;
                    }
                    hard_samples[i] = s;
                }
        data = malloc((size_t)n * 2u);
        if (data == NULL)
            die("malloc", VSH_ERR_NULL);
        for (i = 0; i < n; ++i) {
            int32_t s = hard_samples[first + i];
            switch (type) {
            case VSH_SCALAR_U8: ((uint8_t *)data)[i] = (uint8_t)s; break;
            case VSH_SCALAR_S8: ((int8_t *)data)[i] = (int8_t)s; break;
            case VSH_SCALAR_U16: ((uint16_t *)data)[i] = (uint16_t)s; break;
            default: ((int16_t *)data)[i] = (int16_t)s; break;
            }
        }
        vol.data = data;
        vol.type = (vsh_scalar)type;
        vol.nx = h->nx;
        vol.ny = h->ny;
        vol.nz = h->nz;
        p.classify = hard_classify;
        p.classify_shift = h->classify_shift;
        for (int a_ = 0; a_ < 3; a_++) p.weight_q8[a_] = (uint16_t)(h->weight[a_] * VSH_WEIGHT_ONE);
        p.mag_shift = h->mag_shift;
        if ((st = vsh_normalize(&vol, &p, hard_words + first, n)) != VSH_OK)
            die("hard vsh_normalize", st);
        free(data);
        first += n;
    }
    if (first != GOLDEN_HARD_SAMPLES)
        die("hard volumes: sample count", VSH_ERR_SIZE);
}

/* The statuses a 32-bit size_t must give, in 128-bit arithmetic. */
static void hard_shape_cases(void)
{
    static const uint32_t n[GOLDEN_HARD_SHAPES][3] = {
        { 1024, 1024, 1024 }, { 4, 268435456, 1 }, { 3, 357913941, 1 }, { 5, 214748363, 1 },
        { 8, 134217727, 1 }, { 2, 2, 268435455 }, { 65536, 65536, 1 }, { 65537, 65537, 1 },
        { 65535, 65537, 1 }, { 2048, 2048, 1024 }, { 1625, 1625, 1627 }, { 65536, 65536, 65536 },
        { 1, 1, 0xFFFFFFFFu }, { 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu },
    };
    __extension__ typedef unsigned __int128 u128;
    const u128 size_max32 = 0xFFFFFFFFu;
    int i;
    for (i = 0; i < GOLDEN_HARD_SHAPES; ++i) {
        u128 voxels = (u128)n[i][0] * n[i][1] * n[i][2];
        golden_shape *s = &hard_shapes[i];
        s->nx = n[i][0];
        s->ny = n[i][1];
        s->nz = n[i][2];
        s->volume_status = voxels * 4u <= size_max32 ? VSH_OK : VSH_ERR_OVERFLOW;
        s->nvol_status = voxels * 4u + VSH_NVOL_HEADER_BYTES <= size_max32 ? (voxels == 1u ? VSH_OK : VSH_ERR_SIZE)
                                                                           : VSH_ERR_OVERFLOW;
        s->voxels = s->volume_status == VSH_OK ? (uint32_t)voxels : 0u;
    }
}

static void hard_light_cases(void)
{
    static const int32_t in[GOLDEN_HARD_LIGHT_VECTORS][3] = {
        { 0, 0, 1 }, { 0, 0, -1 }, { 0, 0, 1 << 24 }, { 0, 0, -(1 << 24) },
        { 1 << 24, 0, 0 }, { 1 << 24, -1, 0 }, { 1 << 24, 1, 0 }, { -(1 << 24), 0, 0 },
        { -(1 << 24), -1, 0 }, { -(1 << 24), 1, 0 }, { 1 << 24, 1 << 24, 1 << 24 }, { -(1 << 24), -(1 << 24), -(1 << 24) },
        { 1, 0, 1 << 24 }, { 0, -1, -(1 << 24) }, { 1 << 24, -(1 << 24), 0 }, { 1, 1, 0 },
    };
    int k;
    for (k = 0; k < GOLDEN_HARD_LIGHT_VECTORS; ++k) {
        vsh_light light;
        vsh_status st;
        memcpy(hard_light_in[k], in[k], sizeof in[k]);
        if ((st = vsh_light_from_vector(in[k][0], in[k][1], in[k][2], &light)) != VSH_OK)
            die("hard vsh_light_from_vector", st);
        hard_light_out[k] = (uint32_t)light.phi << 8 | light.theta;
        (void)vsh_light_vector_q14(&light, hard_light_q14[k]);
    }
}

/* ---- renders (golden.h): the 24^3 volume under four views ---- */

static const golden_render_view render_views[GOLDEN_RENDER_VIEWS] = {
    { { 0, 0, 1 }, { 0, -1, 0 }, { 1, 1, 1 }, 0, 48, 48, VSH_RENDER_ERT_DEFAULT },        /* along +z: slices resampled exactly */
    { { -5, 0, 0 }, { 0, 0, 1 }, { 1, 1, 1 }, 0, 48, 40, VSH_RENDER_ERT_DEFAULT },        /* along -x: back to front in x */
    { { 2, -5, 3 }, { 0, 0, 1 }, { 1, 1, 1 }, 0, 48, 48, VSH_RENDER_ERT_DEFAULT },        /* oblique, principal axis y */
    { { -4, 3, -6 }, { 1, 1, 0 }, { 1, 1, 2 }, 1, 40, 48, VSH_RENDER_ERT_MAX },           /* oblique, spacing 1:1:2, plan */
};
static const vsh_scene_material render_materials[GOLDEN_RENDER_MATERIALS] = {
    { 0, 0, 0, 1, 0, 0, 0, 0, 0, 0 },                 /* air */
    { 6554, 26214, 0, 1, 250, 150, 60, 90, 2, 20 },  /* orange, alpha 90, ramp on magnitude 2 .. 20 */
    { 3277, 29491, 0, 1, 255, 255, 255, 255, 0, 0 }, /* white, opaque */
};
static uint8_t render_volume_u8[GOLDEN_RENDER_VOXELS];
static uint32_t render_words[GOLDEN_RENDER_VOXELS];
static uint32_t render_words_fnv;
static uint32_t render_view_words[GOLDEN_RENDER_VIEWS][GOLDEN_VIEW_WORDS];
static uint32_t render_stats[GOLDEN_RENDER_VIEWS][4];
static uint8_t render_rgb[GOLDEN_RENDER_VIEWS][GOLDEN_RENDER_IMAGE_BYTES];

static void render_cases(void)
{
    static uint8_t cls[256];
    static uint32_t rtab[4 * VSH_MATERIAL_ROW_WORDS];
    static uint32_t ws[GOLDEN_RENDER_WORKSPACE / 4], plan_ws[GOLDEN_PLAN_WORKSPACE / 4];
    vsh_material m[GOLDEN_RENDER_MATERIALS];
    vsh_volume vol;
    vsh_normalize_params p;
    vsh_shader_config c;
    vsh_shader shader;
    vsh_light light;
    vsh_status st;
    size_t bound;
    uint32_t x, y, z, i;
    int k;
    for (z = 0, i = 0; z < GOLDEN_RENDER_N; ++z)
        for (y = 0; y < GOLDEN_RENDER_N; ++y)
            for (x = 0; x < GOLDEN_RENDER_N; ++x, ++i)
                render_volume_u8[i] = golden_render_sample(x, y, z);
    for (i = 0; i < 256u; ++i)
        cls[i] = golden_render_class(i);
    vol.data = render_volume_u8;
    vol.type = VSH_SCALAR_U8;
    vol.nx = vol.ny = vol.nz = GOLDEN_RENDER_N;
    p.classify = cls;
    p.classify_shift = 0;
    p.weight_q8[0] = p.weight_q8[1] = p.weight_q8[2] = VSH_WEIGHT_ONE;
    p.mag_shift = 0;
    if ((st = vsh_normalize(&vol, &p, render_words, GOLDEN_RENDER_VOXELS)) != VSH_OK)
        die("render: vsh_normalize", st);
    render_words_fnv = vsh_fnv1a_words(VSH_FNV_OFFSET, render_words, GOLDEN_RENDER_VOXELS);
    if ((st = vsh_render_workspace_bound(GOLDEN_RENDER_N, GOLDEN_RENDER_N, GOLDEN_RENDER_N, &bound)) != VSH_OK)
        die("render: vsh_render_workspace_bound", st);
    if (bound > sizeof ws)
        die("render: GOLDEN_RENDER_WORKSPACE is too small", VSH_ERR_SIZE);

    for (k = 0; k < GOLDEN_RENDER_MATERIALS; ++k) {
        m[k].ka = render_materials[k].ka;
        m[k].kd = render_materials[k].kd;
        m[k].r = render_materials[k].r;
        m[k].g = render_materials[k].g;
        m[k].b = render_materials[k].b;
        m[k].a = render_materials[k].a;
    }
    if ((st = vsh_material_table_build(m, GOLDEN_RENDER_MATERIALS, rtab, sizeof rtab)) != VSH_OK)
        die("render: material table", st);
    memset(&c, 0, sizeof c);
    c.kernel = VSH_KERNEL_QUARTER;
    c.layout = VSH_LAYOUT_QUARTER;
    c.tables = tables[VSH_LAYOUT_QUARTER];
    if (vsh_tables_size(VSH_LAYOUT_QUARTER, &c.table_bytes) != VSH_OK)
        die("vsh_tables_size", VSH_ERR_LAYOUT);
    c.materials = rtab;
    c.material_bytes = sizeof rtab;
    c.n_materials = GOLDEN_RENDER_MATERIALS;
    c.sides = VSH_ONE_SIDED;
    if ((st = vsh_shader_init(&shader, &c)) != VSH_OK || (st = vsh_light_from_codes(GOLDEN_RENDER_LIGHT_PHI, GOLDEN_RENDER_LIGHT_THETA, &light)) != VSH_OK
        || (st = vsh_shader_set_light(&shader, light)) != VSH_OK)
        die("render: shader", st);

    for (k = 0; k < GOLDEN_RENDER_VIEWS; ++k) {
        const golden_render_view *g = &render_views[k];
        vsh_render_params rp;
        vsh_render_view view;
        vsh_render_stats stats;
        vsh_render_source src;
        vsh_plan plan;
        size_t wsb, ib, lit = 0, px;
        int a;
        memset(&rp, 0, sizeof rp);
        rp.nx = rp.ny = rp.nz = GOLDEN_RENDER_N;
        for (a = 0; a < 3; ++a) {
            rp.spacing[a] = g->spacing[a];
            rp.dir[a] = g->dir[a];
            rp.up[a] = g->up[a];
        }
        rp.width = g->width;
        rp.height = g->height;
        rp.ert_threshold = g->ert_threshold;
        if ((st = vsh_render_view_init(&view, &rp)) != VSH_OK || (st = vsh_render_workspace_size(&view, &wsb)) != VSH_OK
            || (st = vsh_render_image_size(&view, &ib)) != VSH_OK)
            die("render: view", st);
        if (wsb > sizeof ws || ib > GOLDEN_RENDER_IMAGE_BYTES)
            die("render: buffers too small", VSH_ERR_SIZE);
        golden_view_words(&view, render_view_words[k]);
        memset(&src, 0, sizeof src);
        src.voxels = render_words;
        src.nx = src.ny = src.nz = GOLDEN_RENDER_N;
        if (g->use_plan) {
            vsh_scene sc;
            vsh_scene_light sl;
            size_t need;
            memset(&sc, 0, sizeof sc);
            memset(&sl, 0, sizeof sl);
            { /* the plan snaps its light vector to codes itself: give it the Q1.14 vector of ours */
                int16_t q[3];
                (void)vsh_light_vector_q14(&light, q);
                sl.dir[0] = q[0];
                sl.dir[1] = q[1];
                sl.dir[2] = q[2];
            }
            sl.colour[0] = sl.colour[1] = sl.colour[2] = VSH_UQ15_ONE;
            sl.intensity = VSH_UQ15_ONE;
            sc.layout = VSH_LAYOUT_QUARTER;
            sc.tables = tables[VSH_LAYOUT_QUARTER];
            if (vsh_tables_size(VSH_LAYOUT_QUARTER, &sc.table_bytes) != VSH_OK)
                die("vsh_tables_size", VSH_ERR_LAYOUT);
            sc.lights = &sl;
            sc.n_lights = 1;
            sc.materials = render_materials;
            sc.n_materials = GOLDEN_RENDER_MATERIALS;
            sc.view[0] = g->dir[0];
            sc.view[1] = g->dir[1];
            sc.view[2] = g->dir[2];
            sc.ambient = VSH_UQ15_ONE;
            sc.sides = VSH_ONE_SIDED;
            sc.effects = VSH_EFFECT_DIFFUSE | VSH_EFFECT_OPACITY;
            sc.depth_front = sc.depth_back = VSH_UQ15_ONE;
            if ((st = vsh_plan_workspace_size(&sc, &need)) != VSH_OK)
                die("render: vsh_plan_workspace_size", st);
            if (need > sizeof plan_ws)
                die("render: plan workspace", VSH_ERR_SIZE);
            if ((st = vsh_plan_build(&plan, &sc, plan_ws, sizeof plan_ws)) != VSH_OK)
                die("render: vsh_plan_build", st);
            src.span = golden_plan_span;
            src.span_ctx = &plan;
        } else {
            src.shader = &shader;
        }
        memset(render_rgb[k], 0, sizeof render_rgb[k]);
        if ((st = vsh_render(&view, vsh_render_shade_voxels, &src, ws, wsb, render_rgb[k], ib, &stats)) != VSH_OK)
            die("render: vsh_render", st);
        render_stats[k][0] = stats.slices;
        render_stats[k][1] = (uint32_t)stats.samples;
        render_stats[k][2] = (uint32_t)stats.transparent;
        render_stats[k][3] = (uint32_t)stats.terminated;
        for (px = 0; px < ib; px += 3)
            lit += render_rgb[k][px] != 0 || render_rgb[k][px + 1] != 0 || render_rgb[k][px + 2] != 0;
        /* a view that misses the volume, or an image nearly all black, checks nothing */
        if (lit * 10u < ib / 3u || stats.samples == 0u)
            die("render: a golden image is nearly black", VSH_ERR_RANGE);
    }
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

    fprintf(f, "\n/* ---- the hard-case set ---- */\n");
    fprintf(f, "const vsh_material golden_hard_materials[GOLDEN_HARD_MATERIALS] = {\n");
    for (k = 0; k < GOLDEN_HARD_MATERIALS; ++k)
        fprintf(f, "    { %u, %u, %u, %u, %u, %u },\n", hard_materials[k].ka, hard_materials[k].kd, hard_materials[k].r,
                hard_materials[k].g, hard_materials[k].b, hard_materials[k].a);
    fprintf(f, "};\n");
    fprintf(f, "const uint32_t golden_hard_material_fnv = %uu;\n", hard_material_fnv);
    EMIT_ARRAY(f, "const golden_light golden_hard_lights[GOLDEN_HARD_LIGHTS]", GOLDEN_HARD_LIGHTS, "{ %u, %u, %u, 0 }",
               hard_lights[i_].phi, hard_lights[i_].theta, hard_lights[i_].sides);
    EMIT_ARRAY(f, "const uint32_t golden_hard_voxels[GOLDEN_HARD_VOXELS]", GOLDEN_HARD_VOXELS, "0x%08xu", hard_voxels[i_]);
    EMIT_ARRAY(f, "const int16_t golden_hard_nl[GOLDEN_HARD_CASES]", GOLDEN_HARD_CASES, "%d", hard_nl[i_]);
    fprintf(f, "const uint32_t golden_hard_rgba[GOLDEN_HARD_SHADERS][GOLDEN_HARD_CASES] = {");
    for (k = 0; k < GOLDEN_HARD_SHADERS; ++k) {
        size_t i;
        fprintf(f, "\n  {");
        for (i = 0; i < GOLDEN_HARD_CASES; ++i)
            fprintf(f, "%s0x%08xu,", i % 8 == 0 ? "\n    " : " ", hard_rgba[k][i]);
        fprintf(f, "\n  },");
    }
    fprintf(f, "\n};\n");
    EMIT_ARRAY(f, "const int16_t golden_hard_sat_nl[GOLDEN_HARD_CASES]", GOLDEN_HARD_CASES, "%d", hard_sat_nl[i_]);
    EMIT_ARRAY(f, "const uint32_t golden_hard_sat_rgba[GOLDEN_HARD_CASES]", GOLDEN_HARD_CASES, "0x%08xu", hard_sat_rgba[i_]);
    EMIT_ARRAY(f, "const golden_trad_case golden_hard_trad[GOLDEN_HARD_TRAD_CASES]", GOLDEN_HARD_TRAD_CASES,
               "{ { { %d, %d, %d }, %u, %u }, { %u, %u, %u, 0 }, 0x%08xu }", hard_trad[i_].voxel.n[0],
               hard_trad[i_].voxel.n[1], hard_trad[i_].voxel.n[2], hard_trad[i_].voxel.material,
               hard_trad[i_].voxel.magnitude, hard_trad[i_].light.phi, hard_trad[i_].light.theta,
               hard_trad[i_].light.sides, hard_trad[i_].rgba);
    EMIT_ARRAY(f, "const int16_t golden_hard_trad_nl[GOLDEN_HARD_TRAD_CASES]", GOLDEN_HARD_TRAD_CASES, "%d", hard_trad_nl[i_]);
    EMIT_ARRAY(f, "const golden_encode_case golden_hard_encode[GOLDEN_HARD_ENCODES]", GOLDEN_HARD_ENCODES,
               "{ { %d, %d, %d }, %u, 0x%06xu }", hard_enc[i_].g[0], hard_enc[i_].g[1], hard_enc[i_].g[2],
               hard_enc[i_].mag_shift, hard_enc[i_].expect);
    EMIT_ARRAY(f, "const golden_hard_volume golden_hard_volumes[GOLDEN_HARD_VOLUMES]", GOLDEN_HARD_VOLUMES,
               "{ %u, %u, %u, 0, { %u, %u, %u }, 0, %uu, %uu, %uu, %uu }", hard_vols[i_].type, hard_vols[i_].classify_shift,
               hard_vols[i_].mag_shift, hard_vols[i_].weight[0], hard_vols[i_].weight[1], hard_vols[i_].weight[2],
               hard_vols[i_].nx, hard_vols[i_].ny, hard_vols[i_].nz, hard_vols[i_].first);
    EMIT_ARRAY(f, "const int32_t golden_hard_samples[GOLDEN_HARD_SAMPLES]", GOLDEN_HARD_SAMPLES, "%d", hard_samples[i_]);
    EMIT_ARRAY(f, "const uint8_t golden_hard_classify[256]", 256, "%u", hard_classify[i_]);
    EMIT_ARRAY(f, "const uint32_t golden_hard_words[GOLDEN_HARD_SAMPLES]", GOLDEN_HARD_SAMPLES, "0x%08xu", hard_words[i_]);
    EMIT_ARRAY(f, "const golden_shape golden_hard_shapes[GOLDEN_HARD_SHAPES]", GOLDEN_HARD_SHAPES,
               "{ %uu, %uu, %uu, %d, %d, %uu }", hard_shapes[i_].nx, hard_shapes[i_].ny, hard_shapes[i_].nz,
               hard_shapes[i_].volume_status, hard_shapes[i_].nvol_status, hard_shapes[i_].voxels);
    EMIT_ARRAY(f, "const int32_t golden_hard_light_in[GOLDEN_HARD_LIGHT_VECTORS][3]", GOLDEN_HARD_LIGHT_VECTORS,
               "{ %d, %d, %d }", hard_light_in[i_][0], hard_light_in[i_][1], hard_light_in[i_][2]);
    EMIT_ARRAY(f, "const uint32_t golden_hard_light_out[GOLDEN_HARD_LIGHT_VECTORS]", GOLDEN_HARD_LIGHT_VECTORS, "0x%04xu",
               hard_light_out[i_]);
    EMIT_ARRAY(f, "const int16_t golden_hard_light_q14[GOLDEN_HARD_LIGHT_VECTORS][3]", GOLDEN_HARD_LIGHT_VECTORS,
               "{ %d, %d, %d }", hard_light_q14[i_][0], hard_light_q14[i_][1], hard_light_q14[i_][2]);

    fprintf(f, "\n/* ---- renders ---- */\n");
    EMIT_ARRAY(f, "const golden_render_view golden_render_views[GOLDEN_RENDER_VIEWS]", GOLDEN_RENDER_VIEWS,
               "{ { %d, %d, %d }, { %d, %d, %d }, { %u, %u, %u }, %u, %uu, %uu, %uu }", render_views[i_].dir[0],
               render_views[i_].dir[1], render_views[i_].dir[2], render_views[i_].up[0], render_views[i_].up[1],
               render_views[i_].up[2], render_views[i_].spacing[0], render_views[i_].spacing[1], render_views[i_].spacing[2],
               render_views[i_].use_plan, render_views[i_].width, render_views[i_].height, render_views[i_].ert_threshold);
    EMIT_ARRAY(f, "const vsh_scene_material golden_render_materials[GOLDEN_RENDER_MATERIALS]", GOLDEN_RENDER_MATERIALS,
               "{ %u, %u, %u, %u, %u, %u, %u, %u, %u, %u }", render_materials[i_].ka, render_materials[i_].kd,
               render_materials[i_].ks, render_materials[i_].shininess, render_materials[i_].r, render_materials[i_].g,
               render_materials[i_].b, render_materials[i_].a, render_materials[i_].mag_lo, render_materials[i_].mag_hi);
    fprintf(f, "const uint32_t golden_render_words_fnv = %uu;\n", render_words_fnv);
    fprintf(f, "const uint32_t golden_render_view_words[GOLDEN_RENDER_VIEWS][GOLDEN_VIEW_WORDS] = {");
    for (k = 0; k < GOLDEN_RENDER_VIEWS; ++k) {
        size_t i;
        fprintf(f, "\n  {");
        for (i = 0; i < GOLDEN_VIEW_WORDS; ++i)
            fprintf(f, "%s0x%08xu,", i % 8 == 0 ? "\n    " : " ", render_view_words[k][i]);
        fprintf(f, "\n  },");
    }
    fprintf(f, "\n};\n");
    EMIT_ARRAY(f, "const uint32_t golden_render_stats[GOLDEN_RENDER_VIEWS][4]", GOLDEN_RENDER_VIEWS, "{ %uu, %uu, %uu, %uu }",
               render_stats[i_][0], render_stats[i_][1], render_stats[i_][2], render_stats[i_][3]);
    fprintf(f, "const uint8_t golden_render_rgb[GOLDEN_RENDER_VIEWS][GOLDEN_RENDER_IMAGE_BYTES] = {");
    for (k = 0; k < GOLDEN_RENDER_VIEWS; ++k) {
        size_t i;
        fprintf(f, "\n  {");
        for (i = 0; i < GOLDEN_RENDER_IMAGE_BYTES; ++i)
            fprintf(f, "%s%u,", i % 24 == 0 ? "\n    " : "", render_rgb[k][i]);
        fprintf(f, "\n  },");
    }
    fprintf(f, "\n};\n");
}

static int write_nvol(const char *path)
{
    char tmp[4096];
    static uint8_t bytes[VSH_NVOL_HEADER_BYTES + 4 * GOLDEN_NORM_VOXELS];
    FILE *f;
    if (vsh_nvol_make_header(GOLDEN_NORM_NX, GOLDEN_NORM_NY, GOLDEN_NORM_NZ, VSH_NVOL_BIG_ENDIAN, norm_out,
                             GOLDEN_NORM_VOXELS, bytes) != VSH_OK
        || vsh_nvol_encode(VSH_NVOL_BIG_ENDIAN, norm_out, GOLDEN_NORM_VOXELS, bytes + VSH_NVOL_HEADER_BYTES,
                           sizeof bytes - VSH_NVOL_HEADER_BYTES) != VSH_OK)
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

/* ---- the octahedral normal code (golden.h's octa block) ---- */
static uint32_t octa_encode_out[GOLDEN_ENCODE_CASES];
static uint32_t octa_hard_encode_out[GOLDEN_HARD_ENCODES];
static uint32_t octa_decode_fnv;
static const golden_light octa_lights[GOLDEN_OCTA_LIGHTS] = {
    { 0, 0, 0, 0 }, { 255, 128, 0, 0 }, { 128, 0, 0, 0 }, { 127, 255, 0, 0 }, { 64, 37, 0, 0 }, { 200, 201, 0, 0 },
};
static uint32_t octa_lut_fnv[GOLDEN_OCTA_LIGHTS];
static int16_t octa_lut_samples[GOLDEN_OCTA_LIGHTS][GOLDEN_OCTA_LUT_SAMPLES];
static uint32_t octa_norm_out[GOLDEN_NORM_VOXELS];

static uint32_t octa_word(const golden_encode_case *e)
{
    uint32_t mag, code;
    vsh_status st = vsh_octa_encode_gradient(e->g, e->mag_shift, &mag, &code);
    if (st != VSH_OK)
        die("vsh_octa_encode_gradient", st);
    return mag << 16 | code;
}

/* Runs after encode_cases, normalize_case and hard_encode_cases (their inputs). */
static void octa_cases(void)
{
    uint32_t k, i;
    vsh_volume v;
    vsh_normalize_params p;
    vsh_status st;
    for (k = 0; k < GOLDEN_ENCODE_CASES; ++k)
        octa_encode_out[k] = octa_word(&enc[k]);
    for (k = 0; k < GOLDEN_HARD_ENCODES; ++k)
        octa_hard_encode_out[k] = octa_word(&hard_enc[k]);
    octa_decode_fnv = VSH_FNV_OFFSET;
    for (k = 0; k < 65536u; ++k) {
        int32_t n[3];
        uint32_t w[3];
        vsh_octa_decode_q14(k, n);
        for (i = 0; i < 3; ++i)
            w[i] = (uint32_t)n[i];
        octa_decode_fnv = vsh_fnv1a_words(octa_decode_fnv, w, 3);
    }
    for (k = 0; k < GOLDEN_OCTA_LIGHTS; ++k) {
        vsh_light l;
        l.phi = octa_lights[k].phi;
        l.theta = octa_lights[k].theta;
        if ((st = vsh_octa_lut_build(&l, lut, sizeof lut)) != VSH_OK)
            die("vsh_octa_lut_build", st);
        octa_lut_fnv[k] = golden_fnv_q14(lut, VSH_LUT_ENTRIES);
        for (i = 0; i < GOLDEN_OCTA_LUT_SAMPLES; ++i)
            octa_lut_samples[k][i] = lut[i * 97u];
    }
    v.data = norm_in;
    v.type = VSH_SCALAR_S16;
    v.nx = GOLDEN_NORM_NX;
    v.ny = GOLDEN_NORM_NY;
    v.nz = GOLDEN_NORM_NZ;
    p.classify = classify;
    p.classify_shift = 4;
    p.weight_q8[0] = 2u * VSH_WEIGHT_ONE;
    p.weight_q8[1] = 2u * VSH_WEIGHT_ONE;
    p.weight_q8[2] = 1u * VSH_WEIGHT_ONE;
    p.mag_shift = 3;
    if ((st = vsh_octa_normalize(&v, &p, octa_norm_out, GOLDEN_NORM_VOXELS)) != VSH_OK)
        die("vsh_octa_normalize", st);
}

static void emit_octa(FILE *f)
{
    uint32_t k;
    fprintf(f, "\n/* ---- the octahedral normal code ---- */\n");
    EMIT_ARRAY(f, "const uint32_t golden_octa_encode[GOLDEN_ENCODE_CASES]", GOLDEN_ENCODE_CASES, "0x%08xu",
               octa_encode_out[i_]);
    EMIT_ARRAY(f, "const uint32_t golden_octa_hard_encode[GOLDEN_HARD_ENCODES]", GOLDEN_HARD_ENCODES, "0x%08xu",
               octa_hard_encode_out[i_]);
    fprintf(f, "const uint32_t golden_octa_decode_fnv = %uu;\n", octa_decode_fnv);
    EMIT_ARRAY(f, "const golden_light golden_octa_lights[GOLDEN_OCTA_LIGHTS]", GOLDEN_OCTA_LIGHTS, "{ %u, %u, 0, 0 }",
               octa_lights[i_].phi, octa_lights[i_].theta);
    EMIT_ARRAY(f, "const uint32_t golden_octa_lut_fnv[GOLDEN_OCTA_LIGHTS]", GOLDEN_OCTA_LIGHTS, "%uu", octa_lut_fnv[i_]);
    fprintf(f, "const int16_t golden_octa_lut_samples[GOLDEN_OCTA_LIGHTS][GOLDEN_OCTA_LUT_SAMPLES] = {");
    for (k = 0; k < GOLDEN_OCTA_LIGHTS; ++k) {
        fprintf(f, "\n  {");
        uint32_t i;
        for (i = 0; i < GOLDEN_OCTA_LUT_SAMPLES; ++i)
            fprintf(f, "%s%d,", i % 12 == 0 ? "\n    " : " ", octa_lut_samples[k][i]);
        fprintf(f, "\n  },");
    }
    fprintf(f, "\n};\n");
    EMIT_ARRAY(f, "const uint32_t golden_octa_norm_out[GOLDEN_NORM_VOXELS]", GOLDEN_NORM_VOXELS, "0x%08xu",
               octa_norm_out[i_]);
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
    hard_setup();
    hard_table_cases();
    hard_trad_cases();
    hard_encode_cases();
    hard_volume_cases();
    hard_shape_cases();
    hard_light_cases();
    render_cases();
    octa_cases();
    snprintf(tmp, sizeof tmp, "%s.tmp", argv[2]);
    f = fopen(tmp, "w");
    if (f == NULL) {
        perror(tmp);
        return 1;
    }
    emit(f);
    emit_octa(f);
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
