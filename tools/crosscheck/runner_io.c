/* runner_io.c - files, big-endian fields, job decoding and report lines for the MIPS trace runners (no libc). */
#include "runner_io.h"

#include "sys.h"

size_t xc_read_file(const char *path, uint8_t *buf, size_t cap)
{
    long fd = sys_open(path, 0), n;
    size_t total = 0;
    if (fd < 0)
        xc_fail("cannot open", path);
    while ((n = sys_read((int)fd, buf + total, cap - total)) > 0) {
        total += (size_t)n;
        if (total == cap) {
            uint8_t extra;
            if (sys_read((int)fd, &extra, 1) > 0)
                xc_fail("file larger than the runner's buffer", path);
            break;
        }
    }
    (void)sys_close((int)fd);
    if (n < 0)
        xc_fail("cannot read", path);
    return total;
}

int xc_same(const char *a, const char *b)
{
    while (*a != '\0' && *a == *b) {
        ++a;
        ++b;
    }
    return *a == *b;
}

uint32_t xc_be32(const uint8_t *p)
{
    return ((uint32_t)p[0] << 24) | ((uint32_t)p[1] << 16) | ((uint32_t)p[2] << 8) | (uint32_t)p[3];
}

uint32_t xc_be16(const uint8_t *p) { return ((uint32_t)p[0] << 8) | (uint32_t)p[1]; }

uint32_t xc_parse_u32(const char *text)
{
    uint32_t v = 0;
    const char *p = text;
    if (*p == '\0')
        xc_fail("not a number:", text);
    for (; *p != '\0'; ++p) {
        if (*p < '0' || *p > '9' || v > 429496728u)
            xc_fail("not a number below 2^32:", text);
        v = v * 10u + (uint32_t)(*p - '0');
    }
    return v;
}

uint32_t xc_fnv_words(uint32_t hash, const uint32_t *words, size_t n)
{
    size_t i;
    int b;
    for (i = 0; i < n; ++i)
        for (b = 24; b >= 0; b -= 8) {
            hash ^= (words[i] >> b) & 0xFFu;
            hash *= 16777619u;
        }
    return hash;
}

static uint32_t rows_for(uint32_t n)
{
    uint32_t rows = 1;
    while (rows < n)
        rows <<= 1;
    return rows;
}

void xc_job_parse(const uint8_t *buf, size_t bytes, xc_job *job)
{
    size_t need;
    const char *magic = XC_JOB_MAGIC;
    int i;
    if (bytes < XC_JOB_HEADER_BYTES)
        xc_fail("job file too short", "");
    for (i = 0; i < 4; ++i)
        if (buf[i] != (uint8_t)magic[i])
            xc_fail("job file: bad magic (want " XC_JOB_MAGIC ")", "");
    job->light_phi = xc_be32(buf + 4);
    job->light_theta = xc_be32(buf + 8);
    job->sides = xc_be32(buf + 12);
    job->n_materials = xc_be32(buf + 16);
    job->n_voxels = xc_be32(buf + 20);
    if (job->light_phi > 255u || job->light_theta > 255u || job->sides > 1u)
        xc_fail("job file: light codes or sides out of range", "");
    if (job->n_materials == 0u || job->n_materials > 256u)
        xc_fail("job file: n_materials must be 1 .. 256", "");
    if (job->n_voxels == 0u || job->n_voxels > XC_MAX_VOXELS)
        xc_fail("job file: n_voxels must be 1 .. XC_MAX_VOXELS", "");
    job->material_rows = rows_for(job->n_materials);
    job->float_light = buf + 24;
    job->materials = buf + XC_JOB_HEADER_BYTES;
    job->float_materials = job->materials + XC_JOB_MATERIAL_BYTES * job->n_materials;
    job->trad_voxels = job->float_materials + XC_JOB_FLOAT_MATERIAL_BYTES * job->material_rows;
    job->float_voxels = job->trad_voxels + (size_t)XC_JOB_TRAD_VOXEL_BYTES * job->n_voxels;
    need = (size_t)(job->float_voxels + (size_t)XC_JOB_FLOAT_VOXEL_BYTES * job->n_voxels - buf);
    if (bytes != need)
        xc_fail("job file: size does not match its counts", "");
}

void xc_job_materials(const xc_job *job, vsh_material *out)
{
    uint32_t m;
    for (m = 0; m < job->n_materials; ++m) {
        const uint8_t *p = job->materials + XC_JOB_MATERIAL_BYTES * m;
        out[m].ka = (vsh_uq15)xc_be16(p);
        out[m].kd = (vsh_uq15)xc_be16(p + 2);
        out[m].r = p[4];
        out[m].g = p[5];
        out[m].b = p[6];
        out[m].a = p[7];
    }
}

void xc_job_trad_voxels(const xc_job *job, vsh_trad_voxel *out)
{
    uint32_t i;
    int a;
    for (i = 0; i < job->n_voxels; ++i) {
        const uint8_t *p = job->trad_voxels + (size_t)XC_JOB_TRAD_VOXEL_BYTES * i;
        for (a = 0; a < 3; ++a) {
            int32_t v = (int32_t)xc_be16(p + 2 * a);
            out[i].n[a] = (vsh_q15)(v >= 32768 ? v - 65536 : v);
        }
        out[i].material = p[6];
        out[i].magnitude = p[7];
    }
}

/* A float from its bit pattern, without touching the FPU (also right in a soft-float build). */
static float float_bits(const uint8_t *p)
{
    union {
        uint32_t u;
        float f;
    } v;
    v.u = xc_be32(p);
    return v.f;
}

void xc_job_float_shader(const xc_job *job, vsh_trad_float_material *materials, vsh_trad_float_shader *shader)
{
    uint32_t m;
    int c;
    for (m = 0; m < job->material_rows; ++m) {
        const uint8_t *p = job->float_materials + XC_JOB_FLOAT_MATERIAL_BYTES * m;
        for (c = 0; c < 3; ++c) {
            materials[m].ka_col[c] = float_bits(p + 4 * c);
            materials[m].kd_col[c] = float_bits(p + 12 + 4 * c);
            materials[m].limit[c] = float_bits(p + 24 + 4 * c);
        }
        materials[m].alpha = xc_be32(p + 36);
    }
    for (c = 0; c < 3; ++c)
        shader->l[c] = float_bits(job->float_light + 4 * c);
    shader->sides = job->sides ? VSH_TWO_SIDED : VSH_ONE_SIDED;
    shader->materials = materials;
    shader->material_mask = job->material_rows - 1u;
}

void xc_job_float_voxels(const xc_job *job, vsh_float_voxel *out)
{
    uint32_t i;
    int a;
    for (i = 0; i < job->n_voxels; ++i) {
        const uint8_t *p = job->float_voxels + (size_t)XC_JOB_FLOAT_VOXEL_BYTES * i;
        for (a = 0; a < 3; ++a)
            out[i].n[a] = float_bits(p + 4 * a);
        out[i].material = p[12];
        out[i].magnitude = p[13];
    }
}

static int32_t be32_signed(const uint8_t *p)
{
    uint32_t v = xc_be32(p);
    return v >= 0x80000000u ? -(int32_t)(0xFFFFFFFFu - v) - 1 : (int32_t)v;
}

void xc_plan_job_parse(const uint8_t *buf, size_t bytes, xc_plan_job *job)
{
    const char *magic = XC_PLAN_MAGIC;
    size_t need;
    int i;
    if (bytes < XC_PLAN_HEADER_BYTES)
        xc_fail("plan job file too short", "");
    for (i = 0; i < 4; ++i)
        if (buf[i] != (uint8_t)magic[i])
            xc_fail("plan job file: bad magic (want " XC_PLAN_MAGIC ")", "");
    job->layout = xc_be32(buf + 4);
    job->sides = xc_be32(buf + 8);
    job->effects = xc_be32(buf + 12);
    job->ambient = xc_be32(buf + 16);
    job->depth_front = xc_be32(buf + 20);
    job->depth_back = xc_be32(buf + 24);
    for (i = 0; i < 3; ++i)
        job->view[i] = be32_signed(buf + 28 + 4 * i);
    job->n_lights = xc_be32(buf + 40);
    job->n_materials = xc_be32(buf + 44);
    job->n_voxels = xc_be32(buf + 48);
    if (job->sides > 1u || job->ambient > VSH_UQ15_ONE || job->depth_front > VSH_UQ15_ONE
        || job->depth_back > VSH_UQ15_ONE)
        xc_fail("plan job file: sides, ambient or depth cue out of range", "");
    if (job->n_lights > VSH_PLAN_MAX_LIGHTS)
        xc_fail("plan job file: n_lights must be 0 .. VSH_PLAN_MAX_LIGHTS", "");
    if (job->n_materials == 0u || job->n_materials > 256u)
        xc_fail("plan job file: n_materials must be 1 .. 256", "");
    if (job->n_voxels == 0u || job->n_voxels > XC_MAX_VOXELS)
        xc_fail("plan job file: n_voxels must be 1 .. XC_MAX_VOXELS", "");
    job->lights = buf + XC_PLAN_HEADER_BYTES;
    job->materials = job->lights + XC_PLAN_LIGHT_BYTES * job->n_lights;
    need = XC_PLAN_HEADER_BYTES + XC_PLAN_LIGHT_BYTES * job->n_lights + XC_PLAN_MATERIAL_BYTES * job->n_materials;
    if (bytes != need)
        xc_fail("plan job file: size does not match its counts", "");
}

/* Field by field: a struct assignment from {0} would make GCC call memset (no libc here). */
void xc_plan_job_scene(const xc_plan_job *job, vsh_scene_light *lights, vsh_scene_material *materials,
                       vsh_scene *scene)
{
    uint32_t i;
    int c;
    for (i = 0; i < job->n_lights; ++i) {
        const uint8_t *p = job->lights + XC_PLAN_LIGHT_BYTES * i;
        for (c = 0; c < 3; ++c) {
            lights[i].dir[c] = be32_signed(p + 4 * c);
            lights[i].colour[c] = (vsh_uq15)xc_be16(p + 12 + 2 * c);
        }
        lights[i].intensity = (vsh_uq15)xc_be16(p + 18);
    }
    for (i = 0; i < job->n_materials; ++i) {
        const uint8_t *p = job->materials + XC_PLAN_MATERIAL_BYTES * i;
        materials[i].ka = (vsh_uq15)xc_be16(p);
        materials[i].kd = (vsh_uq15)xc_be16(p + 2);
        materials[i].ks = (vsh_uq15)xc_be16(p + 4);
        materials[i].shininess = p[6];
        materials[i].r = p[7];
        materials[i].g = p[8];
        materials[i].b = p[9];
        materials[i].a = p[10];
        materials[i].mag_lo = p[11];
        materials[i].mag_hi = p[12];
    }
    scene->layout = (vsh_layout)job->layout;
    scene->tables = 0;
    scene->table_bytes = 0;
    scene->lights = lights;
    scene->n_lights = job->n_lights;
    scene->materials = materials;
    scene->n_materials = job->n_materials;
    for (c = 0; c < 3; ++c)
        scene->view[c] = job->view[c];
    scene->ambient = (vsh_uq15)job->ambient;
    scene->sides = job->sides ? VSH_TWO_SIDED : VSH_ONE_SIDED;
    scene->effects = job->effects;
    scene->depth_front = (vsh_uq15)job->depth_front;
    scene->depth_back = (vsh_uq15)job->depth_back;
}

void xc_report_u32(const char *key, uint32_t value)
{
    out_str("xc ");
    out_str(key);
    out_str(" ");
    out_u32(value);
    out_str("\n");
}

void xc_report_hex(const char *key, uint32_t value)
{
    out_str("xc ");
    out_str(key);
    out_str(" ");
    out_hex(value);
    out_str("\n");
}

void xc_fail(const char *message, const char *detail)
{
    out_str("xc error ");
    out_str(message);
    out_str(" ");
    out_str(detail);
    out_str("\n");
    sys_exit(2);
}
