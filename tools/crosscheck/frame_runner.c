/* frame_runner.c - the R3000 frame under qemu: sphere, runs, then two shaded frames of the light orbit, one of them traced.
 *
 *   frame_runner TRACED     TRACED 0: the first frame, 1: the second (light moved)
 *
 * Builds the scene of frame_scene.h with the firmware library - the 128^3
 * sphere, vsh_normalize, vsh_rle_build with the value x gradient opacity
 * table, the quarter table kernel (ROM tables) - then renders frame 0 and
 * frame 1 at 128 x 128 with vsh_render_rle, each preceded by its
 * vsh_shader_set_light (a light move rebuilds nothing).  Only the frame named
 * TRACED runs between xc_mark_begin() and xc_mark_end(), so the trace
 * analyzer counts that one frame: its light move, compositing and warp.
 *
 * Reports ("xc KEY VALUE" lines, for `vsh framecost`): the FNV-1a of the
 * normalized words and of both images (bytes in order), the run-length
 * volume's bytes and kept voxels, and the traced frame's counts.  Linked like
 * tests/target/selftest (no libc; entry vsh_selftest_start calls
 * vsh_selftest_main).
 */
#include "frame_scene.h"
#include "runner_io.h"
#include "sys.h"
#include "volshade.h"

void xc_mark_begin(void);
void xc_mark_end(void);

#define RLE_CAP (16u << 20)      /* bytes for the run-length volume (the sphere needs about 5 MiB) */
#define WORKSPACE_CAP (1u << 20) /* bytes for the render workspace */
#define IMAGE_BYTES (XC_FRAME_WIDTH * XC_FRAME_WIDTH * 3u)

static uint8_t samples[XC_FRAME_VOXELS];
static uint32_t words[XC_FRAME_VOXELS];
static uint32_t rle_memory[RLE_CAP / 4u];
static uint32_t workspace[WORKSPACE_CAP / 4u];
static uint8_t image[IMAGE_BYTES];
static uint8_t opacity[XC_FRAME_MATERIALS * 256u];
static uint32_t material_table[XC_FRAME_MATERIALS * VSH_MATERIAL_ROW_WORDS];

static void require(vsh_status st, const char *call)
{
    if (st != VSH_OK)
        xc_fail(call, vsh_status_name(st));
}

static uint32_t fnv_bytes(const uint8_t *p, size_t n)
{
    uint32_t h = 2166136261u;
    size_t i;
    for (i = 0; i < n; ++i) {
        h ^= p[i];
        h *= 16777619u;
    }
    return h;
}

/* The normalized sphere and its runs. */
static void build_volume(vsh_rle_volume *rle)
{
    uint8_t map[256];
    vsh_volume vol;
    vsh_normalize_params np;
    size_t need = 0;
    xc_frame_sphere(samples);
    xc_frame_classify_map(map);
    vol.data = samples;
    vol.type = VSH_SCALAR_U8;
    vol.nx = vol.ny = vol.nz = XC_FRAME_N;
    np.classify = map;
    np.classify_shift = 0;
    np.weight_q8[0] = np.weight_q8[1] = np.weight_q8[2] = 256; /* 1.0 in UQ8.8 */
    np.mag_shift = 0;
    require(vsh_normalize(&vol, &np, words, XC_FRAME_VOXELS), "vsh_normalize");
    xc_report_hex("sphere_fnv", fnv_bytes(samples, XC_FRAME_VOXELS));
    xc_report_hex("words_fnv", xc_fnv_words(2166136261u, words, XC_FRAME_VOXELS));
    xc_frame_opacity(opacity);
    require(vsh_rle_measure(words, XC_FRAME_VOXELS, XC_FRAME_N, XC_FRAME_N, XC_FRAME_N, opacity, XC_FRAME_MATERIALS,
                            VSH_RLE_BOTH, &need),
            "vsh_rle_measure");
    if (need > sizeof rle_memory)
        xc_fail("run-length volume larger than the runner's buffer", "RLE_CAP");
    require(vsh_rle_build(rle, words, XC_FRAME_VOXELS, XC_FRAME_N, XC_FRAME_N, XC_FRAME_N, opacity,
                          XC_FRAME_MATERIALS, VSH_RLE_BOTH, rle_memory, sizeof rle_memory),
            "vsh_rle_build");
    xc_report_u32("rle_bytes", (uint32_t)rle->bytes);
    xc_report_u32("kept", rle->kept);
}

static void build_shader(vsh_shader *shader)
{
    vsh_material m[XC_FRAME_MATERIALS];
    vsh_shader_config c = { 0 };
    xc_frame_materials(m);
    require(vsh_material_table_build(m, XC_FRAME_MATERIALS, material_table, sizeof material_table),
            "vsh_material_table_build");
    c.kernel = VSH_KERNEL_QUARTER;
    c.layout = VSH_LAYOUT_QUARTER;
    c.tables = vsh_rom_tables(VSH_LAYOUT_QUARTER);
    c.table_bytes = VSH_QUARTER_BYTES;
    c.materials = material_table;
    c.material_bytes = sizeof material_table;
    c.n_materials = XC_FRAME_MATERIALS;
    c.sides = VSH_ONE_SIDED;
    if (c.tables == NULL)
        xc_fail("no ROM tables in this build", "VSH_OPT_ROM_TABLES");
    require(vsh_shader_init(shader, &c), "vsh_shader_init");
}

/* One frame of the light orbit: the light move, then the render; measured when traced. */
static void render_frame(uint32_t frame, int traced, vsh_shader *shader, const vsh_render_view *view,
                         const vsh_rle_volume *rle, size_t workspace_bytes)
{
    static const char *const image_keys[2] = { "image_fnv_0", "image_fnv_1" };
    vsh_light light;
    vsh_rle_stats stats;
    vsh_status set, drawn;
    require(xc_frame_light(frame, &light), "vsh_light_from_codes");
    if (traced)
        xc_mark_begin();
    set = vsh_shader_set_light(shader, light);
    drawn = vsh_render_rle(view, rle, vsh_rle_span_shader, shader, workspace, workspace_bytes, image, sizeof image,
                           &stats);
    if (traced)
        xc_mark_end();
    require(set, "vsh_shader_set_light");
    require(drawn, "vsh_render_rle");
    xc_report_hex(image_keys[frame], fnv_bytes(image, sizeof image));
    if (traced) {
        xc_report_u32("slices", stats.slices);
        xc_report_u32("visited", (uint32_t)stats.visited);
        xc_report_u32("shaded", (uint32_t)stats.shaded);
        xc_report_u32("samples", (uint32_t)stats.samples);
        xc_report_u32("skipped", (uint32_t)stats.skipped);
    }
}

int vsh_selftest_main(long *sp);

int vsh_selftest_main(long *sp)
{
    long argc = sp[0];
    char **argv = (char **)(sp + 1);
    vsh_rle_volume rle;
    vsh_shader shader;
    vsh_render_params rp;
    vsh_render_view view;
    size_t workspace_bytes = 0;
    uint32_t traced, f;
    if (argc != 2)
        xc_fail("usage: frame_runner TRACED", "(0 or 1)");
    traced = xc_parse_u32(argv[1]);
    if (traced > 1u)
        xc_fail("TRACED must be 0 or 1", argv[1]);
    build_volume(&rle);
    build_shader(&shader);
    xc_frame_view_params(&rp);
    require(vsh_render_view_init(&view, &rp), "vsh_render_view_init");
    require(vsh_render_rle_workspace_size(&view, &workspace_bytes), "vsh_render_rle_workspace_size");
    if (workspace_bytes > sizeof workspace)
        xc_fail("render workspace larger than the runner's buffer", "WORKSPACE_CAP");
    xc_report_u32("inter_w", view.inter_w);
    xc_report_u32("inter_h", view.inter_h);
    for (f = 0; f < 2u; ++f)
        render_frame(f, f == traced, &shader, &view, &rle, workspace_bytes);
    return 0;
}
