/* trace_runner_fp.c - the MIPS I + R3010 FPU program that traces trad_float (src/host/kernel_trad_float.c, hard-float).
 *
 *   trace_runner_fp kernel trad_float SAMPLE.vshn JOB
 *
 * The float kernel is host-only in the library; here the same source is
 * compiled for MIPS I with the R3010 coprocessor (-mhard-float), the
 * traditional method on the paper's kind of machine.  Its light and
 * per-material constants come from the host (vsh_trad_float_shader_init uses
 * double trigonometry, which a freestanding target does not have), its
 * normals from the job's float voxels; the sample file is not read.  Links
 * without libvolshade (soft-float) so no soft- and hard-float objects mix.
 */
#include "runner_io.h"
#include "sys.h"

void xc_mark_begin(void);
void xc_mark_end(void);

#define FILE_CAP (XC_JOB_HEADER_BYTES + 256u * (XC_JOB_MATERIAL_BYTES + XC_JOB_FLOAT_MATERIAL_BYTES) \
                  + XC_MAX_VOXELS * (XC_JOB_TRAD_VOXEL_BYTES + XC_JOB_FLOAT_VOXEL_BYTES))

static uint8_t file_buf[FILE_CAP];
static vsh_float_voxel voxels[XC_MAX_VOXELS];
static uint32_t rgba[XC_MAX_VOXELS];
static vsh_trad_float_material materials[256];

int vsh_selftest_main(long *sp);

int vsh_selftest_main(long *sp)
{
    long argc = sp[0];
    char **argv = (char **)(sp + 1);
    xc_job job;
    vsh_trad_float_shader shader;
    vsh_status st;
    size_t bytes;
    if (argc != 5 || !xc_same(argv[1], "kernel") || !xc_same(argv[2], "trad_float"))
        xc_fail("usage: trace_runner_fp kernel trad_float SAMPLE.vshn JOB", "");
    bytes = xc_read_file(argv[4], file_buf, sizeof file_buf);
    xc_job_parse(file_buf, bytes, &job);
    xc_job_float_shader(&job, materials, &shader);
    xc_job_float_voxels(&job, voxels);
    xc_mark_begin();
    st = vsh_shade_trad_float(&shader, voxels, rgba, job.n_voxels);
    xc_mark_end();
    if (st != VSH_OK)
        xc_fail("vsh_shade_trad_float failed", "");
    xc_report_u32("voxels", job.n_voxels);
    xc_report_hex("rgba_fnv", xc_fnv_words(2166136261u, rgba, job.n_voxels));
    return 0;
}
