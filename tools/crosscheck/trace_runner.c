/* trace_runner.c - the freestanding MIPS I program the cross-check traces under qemu: one measured call per run.
 *
 *   trace_runner kernel NAME SAMPLE.vshn JOB   NAME: paper768 paper128 quarter lut lut_levels trad_fixed
 *                                              (lut_levels: lut with its level table attached)
 *   trace_runner light NAME SAMPLE.vshn JOB    one light move of kernel NAME
 *   trace_runner materials NAME SAMPLE.vshn JOB  the material table kernel NAME shades from
 *   trace_runner tables LAYOUT                 vsh_tables_build of paper768, paper128 or quarter
 *   trace_runner probe N                       the known-count probe over N elements
 *   trace_runner plan SAMPLE.vshn PLANJOB      vsh_plan_shade of the job's scene (plan.h)
 *   trace_runner plain SAMPLE.vshn PLANJOB     the plain table kernel of the scene's layout,
 *                                              its first light and its materials' Ka, Kd
 *
 * Everything the measured call needs is set up first - ROM tables, the
 * material table, the light (and for lut its rebuild) - then the call runs
 * between xc_mark_begin() and xc_mark_end(), which the trace analyzer scopes
 * its counts by.  The runner prints "xc KEY VALUE" lines: the checksum of
 * what the call produced, which the host compares with its own.  Linked like
 * tests/target/selftest (no libc; entry vsh_selftest_start calls
 * vsh_selftest_main).
 */
#include "probe_kernel.h"
#include "runner_io.h"
#include "sys.h"
#include "volshade.h"

void xc_mark_begin(void);
void xc_mark_end(void);
void xc_probe_kernel(const uint32_t *a, const uint32_t *b, uint32_t *out, size_t n);

#define FILE_CAP (XC_JOB_HEADER_BYTES + 256u * (XC_JOB_MATERIAL_BYTES + XC_JOB_FLOAT_MATERIAL_BYTES) \
                  + XC_MAX_VOXELS * (XC_JOB_TRAD_VOXEL_BYTES + XC_JOB_FLOAT_VOXEL_BYTES))

static uint8_t file_buf[FILE_CAP];
static uint32_t words[XC_MAX_VOXELS];
static uint32_t rgba[XC_MAX_VOXELS];
static vsh_trad_voxel trad_voxels[XC_MAX_VOXELS];
static vsh_material materials[256];
static uint32_t material_table[256u * VSH_MATERIAL_ROW_WORDS];
static vsh_trad_material trad_materials[256];
static vsh_q14 lut[VSH_LUT_ENTRIES];
static uint16_t lut_levels[VSH_LUT_ENTRIES]; /* the tuned LUT kernel's level table (shade.h) */
static vsh_q14 ram_tables[VSH_PAPER768_ENTRIES];
static uint32_t probe_a[XC_PROBE_MAX], probe_b[XC_PROBE_MAX], probe_out[XC_PROBE_MAX];
static uint32_t plan_workspace[XC_PLAN_WORKSPACE_BYTES / 4u];
static vsh_scene_light plan_lights[VSH_PLAN_MAX_LIGHTS];
static vsh_scene_material plan_materials[256];

static void require(vsh_status st, const char *call)
{
    if (st != VSH_OK)
        xc_fail(call, vsh_status_name(st));
}

static vsh_layout layout_named(const char *name)
{
    if (xc_same(name, "paper768"))
        return VSH_LAYOUT_PAPER768;
    if (xc_same(name, "paper128"))
        return VSH_LAYOUT_PAPER128;
    if (xc_same(name, "quarter"))
        return VSH_LAYOUT_QUARTER;
    return (vsh_layout)0;
}

/* Table kernels by name; lut reads its LUT built from quarter tables, as the host tool's does;
 * lut_levels is the same kernel with its level table attached (see init_table_shader). */
static int table_kernel_named(const char *name, vsh_kernel *kernel, vsh_layout *layout)
{
    if (xc_same(name, "lut") || xc_same(name, "lut_levels")) {
        *kernel = VSH_KERNEL_LUT;
        *layout = VSH_LAYOUT_QUARTER;
        return 1;
    }
    *layout = layout_named(name);
    switch (*layout) {
    case VSH_LAYOUT_PAPER768: *kernel = VSH_KERNEL_PAPER768; return 1;
    case VSH_LAYOUT_PAPER128: *kernel = VSH_KERNEL_PAPER128; return 1;
    case VSH_LAYOUT_QUARTER: *kernel = VSH_KERNEL_QUARTER; return 1;
    }
    return 0;
}

static uint32_t fnv_q14(const vsh_q14 *v, size_t n)
{
    uint32_t h = VSH_FNV_OFFSET;
    size_t i;
    for (i = 0; i < n; ++i) {
        uint32_t w = (uint32_t)(uint16_t)v[i];
        h = xc_fnv_words(h, &w, 1);
    }
    return h;
}

/* The sample's packed words into `words`; returns their count. */
static uint32_t load_sample(const char *sample)
{
    vsh_nvol_info info;
    size_t bytes = xc_read_file(sample, file_buf, sizeof file_buf);
    require(vsh_nvol_parse_header(file_buf, bytes, &info), "vsh_nvol_parse_header");
    if (info.voxels > XC_MAX_VOXELS)
        xc_fail("sample has more voxels than XC_MAX_VOXELS:", sample);
    require(vsh_nvol_decode(&info, file_buf + VSH_NVOL_HEADER_BYTES, bytes - VSH_NVOL_HEADER_BYTES, 0, info.voxels,
                            words, sizeof words),
            "vsh_nvol_decode");
    return (uint32_t)info.voxels;
}

/* The sample (.vshn) and the job beside it. */
static void load(const char *sample, const char *job_path, xc_job *job)
{
    uint32_t voxels = load_sample(sample);
    size_t bytes = xc_read_file(job_path, file_buf, sizeof file_buf);
    xc_job_parse(file_buf, bytes, job);
    if (job->n_voxels != voxels)
        xc_fail("job and sample disagree on the voxel count", job_path);
    xc_job_materials(job, materials);
    xc_job_trad_voxels(job, trad_voxels);
}

static vsh_light job_light(const xc_job *job)
{
    vsh_light light;
    require(vsh_light_from_codes(job->light_phi, job->light_theta, &light), "vsh_light_from_codes");
    return light;
}

static void init_table_shader(const xc_job *job, const char *name, vsh_kernel kernel, vsh_layout layout, vsh_shader *s)
{
    vsh_shader_config c = { 0 };
    c.kernel = kernel;
    c.layout = layout;
    c.tables = vsh_rom_tables(layout);
    if (c.tables == NULL)
        xc_fail("the library was built without ROM tables", "(VSH_OPT_ROM_TABLES=1)");
    require(vsh_tables_size(layout, &c.table_bytes), "vsh_tables_size");
    c.lut = lut;
    c.lut_bytes = sizeof lut;
    c.materials = material_table;
    c.material_bytes = sizeof material_table;
    c.n_materials = job->n_materials;
    c.sides = job->sides ? VSH_TWO_SIDED : VSH_ONE_SIDED;
    require(vsh_shader_init(s, &c), "vsh_shader_init");
    if (xc_same(name, "lut_levels"))
        require(vsh_shader_attach_lut_levels(s, lut_levels, sizeof lut_levels), "vsh_shader_attach_lut_levels");
}

static void build_materials(const xc_job *job)
{
    require(vsh_material_table_build(materials, job->n_materials, material_table, sizeof material_table),
            "vsh_material_table_build");
}

static void build_trad_materials(const xc_job *job)
{
    require(vsh_trad_materials_build(materials, job->n_materials, trad_materials, sizeof trad_materials),
            "vsh_trad_materials_build");
}

static void init_trad_shader(const xc_job *job, vsh_trad_shader *t)
{
    vsh_light light = job_light(job);
    require(vsh_trad_shader_init(t, &light, job->sides ? VSH_TWO_SIDED : VSH_ONE_SIDED, trad_materials,
                                 sizeof trad_materials, job->n_materials),
            "vsh_trad_shader_init");
}

static void run_kernel(const char *name, const xc_job *job)
{
    vsh_kernel kernel;
    vsh_layout layout;
    const size_t n = job->n_voxels;
    if (xc_same(name, "trad_fixed")) {
        vsh_trad_shader t;
        vsh_status st;
        build_trad_materials(job);
        init_trad_shader(job, &t);
        xc_mark_begin();
        st = vsh_shade_trad_fixed(&t, trad_voxels, rgba, n);
        xc_mark_end();
        require(st, "vsh_shade_trad_fixed");
    } else if (table_kernel_named(name, &kernel, &layout)) {
        vsh_shader s;
        build_materials(job);
        init_table_shader(job, name, kernel, layout, &s);
        require(vsh_shader_set_light(&s, job_light(job)), "vsh_shader_set_light");
        xc_mark_begin();
        switch (kernel) {
        case VSH_KERNEL_PAPER768: vsh_kernel_paper768(&s, words, rgba, n); break;
        case VSH_KERNEL_PAPER128: vsh_kernel_paper128(&s, words, rgba, n); break;
        case VSH_KERNEL_QUARTER: vsh_kernel_quarter(&s, words, rgba, n); break;
        case VSH_KERNEL_LUT: vsh_kernel_lut(&s, words, rgba, n); break;
        }
        xc_mark_end();
    } else {
        xc_fail("unknown kernel:", name);
    }
    xc_report_u32("voxels", (uint32_t)n);
    xc_report_hex("rgba_fnv", xc_fnv_words(VSH_FNV_OFFSET, rgba, n));
}

static void run_light(const char *name, const xc_job *job)
{
    vsh_kernel kernel;
    vsh_layout layout;
    if (xc_same(name, "trad_fixed")) {
        vsh_trad_shader t;
        uint32_t l[3];
        build_trad_materials(job);
        xc_mark_begin();
        init_trad_shader(job, &t);
        xc_mark_end();
        l[0] = (uint32_t)(uint16_t)t.l[0];
        l[1] = (uint32_t)(uint16_t)t.l[1];
        l[2] = (uint32_t)(uint16_t)t.l[2];
        xc_report_hex("light_fnv", xc_fnv_words(VSH_FNV_OFFSET, l, 3));
    } else if (table_kernel_named(name, &kernel, &layout)) {
        vsh_shader s;
        vsh_light light = job_light(job);
        vsh_status st;
        build_materials(job);
        init_table_shader(job, name, kernel, layout, &s);
        xc_mark_begin();
        st = vsh_shader_set_light(&s, light);
        xc_mark_end();
        require(st, "vsh_shader_set_light");
        xc_report_hex("light_fnv", kernel == VSH_KERNEL_LUT ? fnv_q14(lut, VSH_LUT_ENTRIES) : 0u);
    } else {
        xc_fail("unknown kernel:", name);
    }
}

static void run_materials(const char *name, const xc_job *job)
{
    vsh_kernel kernel;
    vsh_layout layout;
    size_t bytes = 0;
    if (xc_same(name, "trad_fixed")) {
        xc_mark_begin();
        build_trad_materials(job);
        xc_mark_end();
        require(vsh_trad_materials_size(job->n_materials, &bytes), "vsh_trad_materials_size");
        xc_report_hex("materials_fnv", xc_fnv_words(VSH_FNV_OFFSET, (const uint32_t *)trad_materials, bytes / 4u));
    } else if (table_kernel_named(name, &kernel, &layout)) {
        xc_mark_begin();
        build_materials(job);
        xc_mark_end();
        require(vsh_material_table_size(job->n_materials, &bytes), "vsh_material_table_size");
        xc_report_hex("materials_fnv", xc_fnv_words(VSH_FNV_OFFSET, material_table, bytes / 4u));
    } else {
        xc_fail("unknown kernel:", name);
    }
}

static void run_tables(const char *name)
{
    vsh_layout layout = layout_named(name);
    size_t bytes = 0;
    vsh_status st;
    if (vsh_tables_size(layout, &bytes) != VSH_OK)
        xc_fail("unknown layout:", name);
    xc_mark_begin();
    st = vsh_tables_build(layout, ram_tables, sizeof ram_tables);
    xc_mark_end();
    require(st, "vsh_tables_build");
    xc_report_hex("tables_fnv", fnv_q14(ram_tables, bytes / 2u));
}

static void run_probe(uint32_t n)
{
    uint32_t state = XC_PROBE_SEED, i;
    if (n == 0u || n > XC_PROBE_MAX)
        xc_fail("probe: N must be 1 .. XC_PROBE_MAX", "");
    for (i = 0; i < n; ++i) {
        probe_a[i] = xc_probe_next(&state);
        probe_b[i] = xc_probe_next(&state);
    }
    xc_mark_begin();
    xc_probe_kernel(probe_a, probe_b, probe_out, n);
    xc_mark_end();
    xc_report_u32("elements", n);
    xc_report_hex("probe_fnv", xc_fnv_words(VSH_FNV_OFFSET, probe_out, n));
}

/* The sample and the plan job beside it: the scene, with the layout's ROM tables. */
static uint32_t load_plan(const char *sample, const char *job_path, vsh_scene *scene)
{
    xc_plan_job job;
    uint32_t voxels = load_sample(sample);
    size_t bytes = xc_read_file(job_path, file_buf, sizeof file_buf);
    xc_plan_job_parse(file_buf, bytes, &job);
    if (job.n_voxels != voxels)
        xc_fail("plan job and sample disagree on the voxel count", job_path);
    xc_plan_job_scene(&job, plan_lights, plan_materials, scene);
    scene->tables = vsh_rom_tables(scene->layout);
    if (scene->tables == NULL)
        xc_fail("no ROM tables for the job's layout", "(VSH_OPT_ROM_TABLES=1, layout 1 .. 3)");
    require(vsh_tables_size(scene->layout, &scene->table_bytes), "vsh_tables_size");
    return voxels;
}

/* vsh_plan_shade between the markers; the plan is built before them. */
static void run_plan(const char *sample, const char *job_path)
{
    vsh_scene scene;
    vsh_plan plan;
    vsh_status st;
    const uint32_t n = load_plan(sample, job_path, &scene);
    size_t need = 0;
    if (vsh_plan_workspace_size(&scene, &need) != VSH_OK)
        xc_fail("vsh_plan_workspace_size: the job's scene is invalid", job_path);
    if (need > sizeof plan_workspace)
        xc_fail("the plan needs more workspace than XC_PLAN_WORKSPACE_BYTES", job_path);
    require(vsh_plan_build(&plan, &scene, plan_workspace, sizeof plan_workspace), "vsh_plan_build");
    xc_mark_begin();
    st = vsh_plan_shade(&plan, words, rgba, n);
    xc_mark_end();
    require(st, "vsh_plan_shade");
    xc_report_u32("voxels", n);
    xc_report_u32("family", (uint32_t)plan.family);
    xc_report_u32("effects", plan.effects);
    xc_report_u32("lights", plan.n_lights);
    xc_report_u32("plan_table_bytes", (uint32_t)plan.table_bytes);
    xc_report_hex("rgba_fnv", xc_fnv_words(VSH_FNV_OFFSET, rgba, n));
}

/* The plain table kernel of the scene's layout over the same voxels: its
 * material table from the materials' Ka, Kd, colour and alpha, the first
 * light snapped by vsh_light_from_vector, the kernel called directly. */
static void run_plain(const char *sample, const char *job_path)
{
    vsh_scene scene;
    vsh_shader s;
    vsh_shader_config c = { 0 };
    vsh_light light;
    uint32_t m;
    const uint32_t n = load_plan(sample, job_path, &scene);
    if (scene.n_lights == 0u)
        xc_fail("plain: the scene has no light", job_path);
    for (m = 0; m < scene.n_materials; ++m) {
        materials[m].ka = plan_materials[m].ka;
        materials[m].kd = plan_materials[m].kd;
        materials[m].r = plan_materials[m].r;
        materials[m].g = plan_materials[m].g;
        materials[m].b = plan_materials[m].b;
        materials[m].a = plan_materials[m].a;
    }
    require(vsh_material_table_build(materials, scene.n_materials, material_table, sizeof material_table),
            "vsh_material_table_build");
    require(vsh_light_from_vector(plan_lights[0].dir[0], plan_lights[0].dir[1], plan_lights[0].dir[2], &light),
            "vsh_light_from_vector");
    c.kernel = (vsh_kernel)scene.layout; /* the table kernels share the layouts' numbers */
    c.layout = scene.layout;
    c.tables = scene.tables;
    c.table_bytes = scene.table_bytes;
    c.materials = material_table;
    c.material_bytes = sizeof material_table;
    c.n_materials = scene.n_materials;
    c.sides = scene.sides;
    require(vsh_shader_init(&s, &c), "vsh_shader_init");
    require(vsh_shader_set_light(&s, light), "vsh_shader_set_light");
    xc_mark_begin();
    switch (scene.layout) {
    case VSH_LAYOUT_PAPER768: vsh_kernel_paper768(&s, words, rgba, n); break;
    case VSH_LAYOUT_PAPER128: vsh_kernel_paper128(&s, words, rgba, n); break;
    case VSH_LAYOUT_QUARTER: vsh_kernel_quarter(&s, words, rgba, n); break;
    }
    xc_mark_end();
    xc_report_u32("voxels", n);
    xc_report_hex("rgba_fnv", xc_fnv_words(VSH_FNV_OFFSET, rgba, n));
}

int vsh_selftest_main(long *sp);

int vsh_selftest_main(long *sp)
{
    long argc = sp[0];
    char **argv = (char **)(sp + 1);
    xc_job job;
    if (argc == 3 && xc_same(argv[1], "tables")) {
        run_tables(argv[2]);
        return 0;
    }
    if (argc == 3 && xc_same(argv[1], "probe")) {
        run_probe(xc_parse_u32(argv[2]));
        return 0;
    }
    if (argc == 4 && xc_same(argv[1], "plan")) {
        run_plan(argv[2], argv[3]);
        return 0;
    }
    if (argc == 4 && xc_same(argv[1], "plain")) {
        run_plain(argv[2], argv[3]);
        return 0;
    }
    if (argc != 5)
        xc_fail("usage: trace_runner kernel|light|materials NAME SAMPLE.vshn JOB | tables LAYOUT | probe N"
                " | plan|plain SAMPLE.vshn PLANJOB", "");
    load(argv[3], argv[4], &job);
    if (xc_same(argv[1], "kernel"))
        run_kernel(argv[2], &job);
    else if (xc_same(argv[1], "light"))
        run_light(argv[2], &job);
    else if (xc_same(argv[1], "materials"))
        run_materials(argv[2], &job);
    else
        xc_fail("unknown mode:", argv[1]);
    return 0;
}
