/* variant_runner.c - the freestanding MIPS I program `vsh tradeoff` traces under qemu: one variant kernel (or the octahedral LUT) per run.
 *
 *   variant_runner kernel CONFIG LAYOUT SAMPLE.vshn JOB PHI THETA
 *       CONFIG a6e8 .. a10e16 (tools/variant/), LAYOUT paper768 paper128 quarter lut;
 *       the sample holds that configuration's voxel words, PHI THETA its light codes
 *   variant_runner octa SAMPLE.vshn JOB
 *       vsh_kernel_lut over octahedral codes (volshade/octa.h), light from the job
 *
 * The job file (tools/crosscheck/job_format.h) gives the materials, the
 * sides and the voxel count.  The tables (and the LUT) are built here, on the
 * target, before xc_mark_begin; only the kernel runs between the markers.
 * Reports "xc voxels N" and "xc rgba_fnv HASH", which the host compares with
 * its own output of the same configuration on the same voxels.
 */
#include "runner_io.h"
#include "sys.h"
#include "variant.h"
#include "volshade.h"
#include "volshade/octa.h"

void xc_mark_begin(void);
void xc_mark_end(void);

VSHV_DECLARE_OPS(a6e8);
VSHV_DECLARE_OPS(a6e16);
VSHV_DECLARE_OPS(a7e8);
VSHV_DECLARE_OPS(a7e16);
VSHV_DECLARE_OPS(a8e8);
VSHV_DECLARE_OPS(a8e16);
VSHV_DECLARE_OPS(a9e8);
VSHV_DECLARE_OPS(a9e16);
VSHV_DECLARE_OPS(a10e8);
VSHV_DECLARE_OPS(a10e16);

static const vshv_ops *const configs[] = {&vshv_a6e8_ops, &vshv_a6e16_ops, &vshv_a7e8_ops, &vshv_a7e16_ops,
                                          &vshv_a8e8_ops, &vshv_a8e16_ops, &vshv_a9e8_ops, &vshv_a9e16_ops,
                                          &vshv_a10e8_ops, &vshv_a10e16_ops};

#define FILE_CAP (XC_JOB_HEADER_BYTES + 256u * (XC_JOB_MATERIAL_BYTES + XC_JOB_FLOAT_MATERIAL_BYTES) \
                  + XC_MAX_VOXELS * (XC_JOB_TRAD_VOXEL_BYTES + XC_JOB_FLOAT_VOXEL_BYTES))
#define TABLE_CAP (2u * 3u * 1024u * 1024u * 2u) /* paper768 at A = 10, 16-bit entries */
#define LUT_CAP (1024u * 1024u * 2u)             /* the LUT at A = 10, 16-bit entries */

static uint8_t file_buf[FILE_CAP];
static uint32_t words[XC_MAX_VOXELS];
static uint32_t rgba[XC_MAX_VOXELS];
static vsh_material materials[256];
static uint32_t material_table[256u * VSH_MATERIAL_ROW_WORDS];
static int16_t table_buf[TABLE_CAP / 2u];
static int16_t lut_buf[LUT_CAP / 2u];
static vsh_q14 quarter_tables[VSH_QUARTER_ENTRIES];

static void require(vsh_status st, const char *call)
{
    if (st != VSH_OK)
        xc_fail(call, vsh_status_name(st));
}

static uint32_t load(const char *sample, const char *job_path, xc_job *job)
{
    vsh_nvol_info info;
    size_t bytes = xc_read_file(sample, file_buf, sizeof file_buf);
    require(vsh_nvol_parse_header(file_buf, bytes, &info), "vsh_nvol_parse_header");
    if (info.voxels > XC_MAX_VOXELS)
        xc_fail("sample has more voxels than XC_MAX_VOXELS:", sample);
    require(vsh_nvol_decode(&info, file_buf + VSH_NVOL_HEADER_BYTES, bytes - VSH_NVOL_HEADER_BYTES, 0, info.voxels,
                            words, sizeof words),
            "vsh_nvol_decode");
    bytes = xc_read_file(job_path, file_buf, sizeof file_buf);
    xc_job_parse(file_buf, bytes, job);
    if (job->n_voxels != info.voxels)
        xc_fail("job and sample disagree on the voxel count", job_path);
    xc_job_materials(job, materials);
    require(vsh_material_table_build(materials, job->n_materials, material_table, sizeof material_table),
            "vsh_material_table_build");
    return (uint32_t)info.voxels;
}

static vshv_layout layout_named(const char *name)
{
    if (xc_same(name, "paper768"))
        return VSHV_LAYOUT_PAPER768;
    if (xc_same(name, "paper128"))
        return VSHV_LAYOUT_PAPER128;
    if (xc_same(name, "quarter"))
        return VSHV_LAYOUT_QUARTER;
    if (xc_same(name, "lut"))
        return VSHV_LAYOUT_LUT;
    xc_fail("unknown layout:", name);
    return VSHV_LAYOUT_LUT;
}

static void run_variant(const char *config, const char *layout_name, const char *sample, const char *job_path,
                        uint32_t pl, uint32_t tl)
{
    const vshv_ops *ops = 0;
    xc_job job;
    vshv_shader s;
    size_t i;
    const vshv_layout layout = layout_named(layout_name);
    const vshv_layout tables_layout = layout == VSHV_LAYOUT_LUT ? VSHV_LAYOUT_QUARTER : layout;
    const void *bound = table_buf;
    uint32_t n;
    for (i = 0; i < sizeof configs / sizeof configs[0]; ++i)
        if (xc_same(config, configs[i]->name))
            ops = configs[i];
    if (ops == 0)
        xc_fail("unknown configuration:", config);
    n = load(sample, job_path, &job);
    require(ops->tables_build(tables_layout, table_buf, sizeof table_buf), "tables_build");
    if (layout == VSHV_LAYOUT_LUT) {
        require(ops->lut_build(tables_layout, table_buf, pl, tl, lut_buf, sizeof lut_buf), "lut_build");
        bound = lut_buf;
    }
    require(ops->shader_init(&s, layout, bound, layout == VSHV_LAYOUT_LUT ? sizeof lut_buf : sizeof table_buf,
                             material_table, sizeof material_table, job.n_materials,
                             job.sides ? VSH_TWO_SIDED : VSH_ONE_SIDED, pl, tl),
            "shader_init");
    xc_mark_begin();
    ops->kernels->kernel[layout - 1](&s, words, rgba, n);
    xc_mark_end();
    xc_report_u32("voxels", n);
    xc_report_hex("rgba_fnv", xc_fnv_words(VSH_FNV_OFFSET, rgba, n));
}

static void run_octa(const char *sample, const char *job_path)
{
    xc_job job;
    vsh_shader s;
    vsh_shader_config c = { 0 };
    vsh_light light;
    const uint32_t n = load(sample, job_path, &job);
    require(vsh_tables_build(VSH_LAYOUT_QUARTER, quarter_tables, sizeof quarter_tables), "vsh_tables_build");
    c.kernel = VSH_KERNEL_LUT;
    c.layout = VSH_LAYOUT_QUARTER;
    c.tables = quarter_tables;
    c.table_bytes = sizeof quarter_tables;
    c.lut = (vsh_q14 *)lut_buf;
    c.lut_bytes = VSH_LUT_BYTES;
    c.materials = material_table;
    c.material_bytes = sizeof material_table;
    c.n_materials = job.n_materials;
    c.sides = job.sides ? VSH_TWO_SIDED : VSH_ONE_SIDED;
    require(vsh_shader_init(&s, &c), "vsh_shader_init");
    require(vsh_light_from_codes(job.light_phi, job.light_theta, &light), "vsh_light_from_codes");
    require(vsh_octa_shader_set_light(&s, light), "vsh_octa_shader_set_light");
    xc_mark_begin();
    vsh_kernel_lut(&s, words, rgba, n);
    xc_mark_end();
    xc_report_u32("voxels", n);
    xc_report_hex("rgba_fnv", xc_fnv_words(VSH_FNV_OFFSET, rgba, n));
}

int vsh_selftest_main(long *sp);

int vsh_selftest_main(long *sp)
{
    long argc = sp[0];
    char **argv = (char **)(sp + 1);
    if (argc == 8 && xc_same(argv[1], "kernel")) {
        run_variant(argv[2], argv[3], argv[4], argv[5], xc_parse_u32(argv[6]), xc_parse_u32(argv[7]));
        return 0;
    }
    if (argc == 4 && xc_same(argv[1], "octa")) {
        run_octa(argv[2], argv[3]);
        return 0;
    }
    xc_fail("usage: variant_runner kernel CONFIG LAYOUT SAMPLE.vshn JOB PHI THETA | octa SAMPLE.vshn JOB", "");
    return 2;
}
