/* demo_main.c - the bare-metal demo firmware: the sphere scene rendered frame by frame on the board, checked by the host.
 *
 * Built per machine with port/baremetal's runtime (firmware.mk), in two
 * variants: FW_DEMO_ROM_TABLES=1 shades from the const tables of
 * volshade/rom.h (in the ROM region), =0 builds them into RAM with
 * vsh_tables_build.  FW_DEMO_BAD_POINTER=1 (a test build) then hands the
 * library a pointer into unmapped kuseg, which must end in the exception
 * handler.
 *
 * Console protocol, one item per line (build/host/fwcheck reads it):
 *   demo <machine> tables=<rom|ram>
 *   volume N^3 kept=K rle_bytes=B workspace=W
 *   placement way=W tables=0xT+TB materials=0xM+MB streams=0xS+SB calls=N
 *                                      (FW_DEMO_PLACED: every address and the bytes the
 *                                      frames used of it - streams: from the lowest to past
 *                                      the furthest byte N shade calls read or wrote;
 *                                      fwcheck --placement checks the rule)
 *   fault <what>: <status name> expected <status name>
 *   frame K WxH crc32=XXXXXXXX        (K = 0 .. FW_DEMO_FRAMES - 1)
 *   count K N                          (boards with a CP0 Count: Count ticks of frame K)
 *   calibration I instructions N ticks (those boards: a loop of exactly I instructions)
 *   image K WxH, then H lines "row Y <W x 3 bytes in hex>"
 *   stack used N of M
 *   demo ok                            (then "halt 0"; any failure: a "demo failed" line, halt 1)
 */
#include "../../port/baremetal/bm_runtime.h"
#include "demo_scene.h"
#include "volshade.h"
#include "vsh_placement.h"
#include "vsh_port.h"

#ifndef FW_DEMO_ROM_TABLES
#define FW_DEMO_ROM_TABLES 1
#endif
#ifndef FW_DEMO_BAD_POINTER
#define FW_DEMO_BAD_POINTER 0
#endif
#ifndef FW_DEMO_PLACED
#define FW_DEMO_PLACED 0
#endif

/* The sphere's runs and the view's workspace, with room: 64^3 needs 595,912 and 112,148
 * bytes, 128^3 4,332,208 and 446,996 (the volume line prints them). */
#define FW_RLE_BYTES (FW_DEMO_N > 64u ? 6u << 20 : 1u << 20)
#define FW_WORKSPACE_BYTES (FW_DEMO_N > 64u ? 1u << 20 : 256u << 10)
#define FW_UNMAPPED_ADDRESS 0x00400000u /* kuseg, and no TLB entry maps it */

/* The work buffers: .bss, in the RAM region. */
static uint8_t samples[FW_DEMO_VOXELS];
static uint32_t words[FW_DEMO_VOXELS];
static uint8_t opacity[XC_FRAME_MATERIALS * 256u];
static uint32_t rle_memory[FW_RLE_BYTES / 4u];
static uint8_t image[FW_DEMO_IMAGE_BYTES];
#define FW_MATERIAL_BYTES (XC_FRAME_MATERIALS * VSH_MATERIAL_ROW_WORDS * 4u)
#if FW_DEMO_PLACED
/* Placed by place_buffers: the RAM tables at a way boundary (the RAM variant), the material table
 * just before the tables in set space, the workspace so that its shade streams fall in the sets
 * neither uses.  Each can take up to a way of slack. */
#define FW_WAY VSH_PORT_DCACHE_WAY_BYTES
static uint32_t arena[(4u * FW_WAY + FW_WORKSPACE_BYTES) / 4u + 1u];
#else
static uint32_t workspace_memory[FW_WORKSPACE_BYTES / 4u + 1u]; /* one spare word for the unaligned case */
static uint32_t material_memory[FW_MATERIAL_BYTES / 4u];
#if !FW_DEMO_ROM_TABLES
static vsh_q14 ram_table_memory[VSH_QUARTER_ENTRIES];
#endif
#endif
static uint32_t *workspace, *material_table;
#if !FW_DEMO_ROM_TABLES
static vsh_q14 *ram_tables;
#endif

static int fail(const char *call, vsh_status st)
{
    bm_puts("demo failed: ");
    bm_puts(call);
    bm_puts(": ");
    bm_puts(vsh_status_name(st));
    bm_puts("\n");
    return 1;
}

/* One call that must be refused: prints what it returned and what was expected. */
static int expect_status(const char *what, vsh_status got, vsh_status expected)
{
    bm_puts("fault ");
    bm_puts(what);
    bm_puts(": ");
    bm_puts(vsh_status_name(got));
    bm_puts(" expected ");
    bm_puts(vsh_status_name(expected));
    bm_puts("\n");
    return got == expected ? 0 : 1;
}

static const vsh_q14 *demo_tables(vsh_status *st)
{
#if FW_DEMO_ROM_TABLES
    const vsh_q14 *t = vsh_rom_tables(VSH_LAYOUT_QUARTER);
    *st = t != NULL ? VSH_OK : VSH_ERR_NULL;
    return t;
#else
    *st = vsh_tables_build(VSH_LAYOUT_QUARTER, ram_tables, VSH_QUARTER_BYTES);
    return ram_tables;
#endif
}

/* The span function the frames shade through: vsh_rle_span_shader, after noting the bytes it
 * reads (voxel words) and writes (colours): the streams the placement rule colours.  The note is
 * one extent, from the lowest byte any call touched to one past the furthest, so it holds
 * wherever the library puts a slice's colours (src/render_rle.c: right after that slice's
 * voxels, so the extent is the gather buffer's start + 8 x the largest slice's voxels).  In probe
 * mode it only notes them and stops the render (VSH_ERR_RANGE): the first call names where the
 * library carved its gather buffer in the workspace. */
typedef struct fw_streams {
    int probe;
    uintptr_t begin, end;            /* [begin, end): every byte a call read or wrote (0, 0: no call yet) */
    uint32_t calls;
} fw_streams;

static fw_streams streams;

static void note_stream(uintptr_t a, size_t bytes)
{
    if (streams.end == 0u || a < streams.begin)
        streams.begin = a;
    if (a + bytes > streams.end)
        streams.end = a + bytes;
}

static vsh_status fw_span(void *ctx, uint32_t k, const uint32_t *voxels, uint32_t *rgba, size_t n)
{
    note_stream((uintptr_t)voxels, n * 4u);
    note_stream((uintptr_t)rgba, n * 4u);
    ++streams.calls;
    if (streams.probe)
        return VSH_ERR_RANGE;
    return vsh_rle_span_shader(ctx, k, voxels, rgba, n);
}

#if FW_DEMO_PLACED
static uintptr_t align_up(uintptr_t a, uint32_t to)
{
    return (a + (to - 1u)) & ~(uintptr_t)(to - 1u);
}
#endif

/* The tables and the material table (before the shader exists). */
static void place_resident(void)
{
#if FW_DEMO_PLACED
    uintptr_t at = (uintptr_t)arena, tables;
#if FW_DEMO_ROM_TABLES
    tables = (uintptr_t)vsh_rom_tables(VSH_LAYOUT_QUARTER); /* in ROM, wherever the link put it */
#else
    tables = align_up(at, FW_WAY);
    ram_tables = (vsh_q14 *)tables;
    at = tables + VSH_QUARTER_BYTES;
#endif
    material_table = (uint32_t *)vsh_place_materials(at, tables, FW_MATERIAL_BYTES, FW_WAY);
#else
    material_table = material_memory;
#if !FW_DEMO_ROM_TABLES
    ram_tables = ram_table_memory;
#endif
#endif
}

/* The workspace: a probe render finds the gather buffer's offset in it, then the workspace moves
 * so that the gather buffer (a slice's voxels, then their colours) starts at the stream window's
 * start. */
static vsh_status place_workspace(const vsh_render_view *view, const vsh_rle_volume *rle, vsh_shader *shader,
                                  const vsh_q14 *tables, size_t need)
{
#if FW_DEMO_PLACED
    uint32_t begin, length;
    vsh_status st;
    workspace = (uint32_t *)align_up((uintptr_t)material_table + FW_MATERIAL_BYTES, VSH_PLACE_ALIGN);
    streams.probe = 1;
    st = vsh_render_rle(view, rle, fw_span, shader, workspace, need, image, sizeof image, NULL);
    streams.probe = 0;
    if (st != VSH_ERR_RANGE || streams.calls == 0u)
        return st == VSH_OK ? VSH_ERR_RANGE : st;
    (void)vsh_place_window(FW_WAY, FW_MATERIAL_BYTES, VSH_QUARTER_BYTES, &begin, &length);
    workspace = (uint32_t *)vsh_place_stream_base((uintptr_t)workspace, (uintptr_t)tables,
                                                  (uint32_t)(streams.begin - (uintptr_t)workspace), begin, FW_WAY);
    streams.begin = streams.end = 0u;
    streams.calls = 0u;
    return VSH_OK;
#else
    (void)view, (void)rle, (void)shader, (void)tables, (void)need;
    workspace = workspace_memory;
    return VSH_OK;
#endif
}

#if FW_DEMO_PLACED
static void put_extent(const char *name, uintptr_t a, uint32_t bytes)
{
    bm_puts(name);
    bm_puts("=0x");
    bm_put_hex32((uint32_t)a);
    bm_puts("+");
    bm_put_u32(bytes);
}

/* After the frames: where every placed buffer is, and how much of each the frames used. */
static void report_placement(const vsh_q14 *tables)
{
    bm_puts("placement way=");
    bm_put_u32(FW_WAY);
    put_extent(" tables", (uintptr_t)tables, VSH_QUARTER_BYTES);
    put_extent(" materials", (uintptr_t)material_table, FW_MATERIAL_BYTES);
    put_extent(" streams", streams.begin, (uint32_t)(streams.end - streams.begin));
    bm_puts(" calls=");
    bm_put_u32(streams.calls);
    bm_puts("\n");
}
#else
static void report_placement(const vsh_q14 *tables)
{
    (void)tables;
}
#endif

/* The three refusals the issue asks for, each on the real buffers. */
static int check_faults(const vsh_render_view *view, const vsh_rle_volume *rle, const vsh_shader *lit,
                        const vsh_q14 *tables, const fw_demo_memory *m, size_t need)
{
    vsh_shader unlit;
    vsh_status st;
    int bad = 0;
    uint8_t *const odd = (uint8_t *)workspace + 1;
    bad |= expect_status("unaligned workspace", vsh_render_rle(view, rle, vsh_rle_span_shader, (void *)lit, odd,
                                                               need, image, sizeof image, NULL),
                         VSH_ERR_ALIGN);
    bad |= expect_status("workspace 4 bytes short", vsh_render_rle(view, rle, vsh_rle_span_shader, (void *)lit,
                                                                   workspace, need - 4u, image, sizeof image, NULL),
                         VSH_ERR_SIZE);
    st = fw_demo_shader(m, tables, VSH_QUARTER_BYTES, &unlit);
    if (st != VSH_OK)
        return fail("vsh_shader_init", st);
    bad |= expect_status("light not set", vsh_render_rle(view, rle, vsh_rle_span_shader, &unlit, workspace, need,
                                                         image, sizeof image, NULL),
                         VSH_ERR_NULL);
    return bad;
}

#if FW_DEMO_BAD_POINTER
/* A pointer the library cannot check: its first read takes a TLB miss. */
static void touch_bad_pointer(void)
{
    vsh_volume vol;
    vsh_normalize_params np;
    uint8_t map[256];
    fw_demo_normalize_input((const void *)(uintptr_t)FW_UNMAPPED_ADDRESS, map, &vol, &np);
    bm_puts("bad pointer: vsh_normalize reads 0x");
    bm_put_hex32(FW_UNMAPPED_ADDRESS);
    bm_puts("\n");
    (void)vsh_normalize(&vol, &np, words, FW_DEMO_VOXELS);
    bm_puts("bad pointer: no exception\n");
}
#endif

static void send_image(uint32_t frame)
{
    uint32_t y, i;
    bm_puts("image ");
    bm_put_u32(frame);
    bm_puts(" ");
    bm_put_u32(XC_FRAME_WIDTH);
    bm_puts("x");
    bm_put_u32(XC_FRAME_WIDTH);
    bm_puts("\n");
    for (y = 0; y < XC_FRAME_WIDTH; ++y) {
        const uint8_t *row = image + (size_t)y * XC_FRAME_WIDTH * 3u;
        bm_puts("row ");
        bm_put_u32(y);
        bm_puts(" ");
        for (i = 0; i < XC_FRAME_WIDTH * 3u; ++i)
            bm_put_hex8(row[i]);
        bm_puts("\n");
    }
}

static void report_frame(uint32_t frame, uint32_t ticks)
{
    bm_puts("frame ");
    bm_put_u32(frame);
    bm_puts(" ");
    bm_put_u32(XC_FRAME_WIDTH);
    bm_puts("x");
    bm_put_u32(XC_FRAME_WIDTH);
    bm_puts(" crc32=");
    bm_put_hex32(fw_crc32(image, sizeof image));
    bm_puts("\n");
    if (bm_have_cycle_counter) {
        bm_puts("count ");
        bm_put_u32(frame);
        bm_puts(" ");
        bm_put_u32(ticks);
        bm_puts("\n");
    }
}

#define FW_CALIBRATION_PASSES 1000000u

/* The counter's ticks for a loop of known length: under qemu -icount the
 * ratio turns a frame's ticks into its instructions. */
static void report_calibration(void)
{
    const uint32_t start = bm_cycle_counter();
    bm_calibration_loop(FW_CALIBRATION_PASSES);
    const uint32_t ticks = bm_cycle_counter() - start;
    bm_puts("calibration ");
    bm_put_u32(3u * FW_CALIBRATION_PASSES + 2u);
    bm_puts(" instructions ");
    bm_put_u32(ticks);
    bm_puts(" ticks\n");
}

int bm_main(void)
{
    fw_demo_memory m;
    vsh_rle_volume rle;
    vsh_shader shader;
    vsh_render_view view;
    vsh_rle_stats stats;
    const vsh_q14 *tables;
    size_t need = 0;
    vsh_status st;
    uint32_t f;
    bm_puts("demo ");
    bm_puts(bm_machine_name);
    bm_puts(FW_DEMO_ROM_TABLES ? " tables=rom\n" : " tables=ram\n");
    place_resident();
    m.samples = samples;
    m.words = words;
    m.opacity = opacity;
    m.rle_memory = rle_memory;
    m.rle_bytes = sizeof rle_memory;
    m.material_table = material_table;
    m.material_bytes = FW_MATERIAL_BYTES;
    st = fw_demo_volume(&m, &rle, &need);
    if (st != VSH_OK)
        return fail(need > sizeof rle_memory ? "the runs (FW_RLE_BYTES too small)" : "the volume", st);
    tables = demo_tables(&st);
    if (st != VSH_OK)
        return fail("the tables", st);
    st = fw_demo_shader(&m, tables, VSH_QUARTER_BYTES, &shader);
    if (st != VSH_OK)
        return fail("vsh_shader_init", st);
    st = fw_demo_view(&view);
    if (st == VSH_OK)
        st = vsh_render_rle_workspace_size(&view, &need);
    if (st != VSH_OK)
        return fail("the view", st);
    if (need > FW_WORKSPACE_BYTES)
        return fail("the workspace (FW_WORKSPACE_BYTES too small)", VSH_ERR_SIZE);
    bm_puts("volume ");
    bm_put_u32(FW_DEMO_N);
    bm_puts("^3 kept=");
    bm_put_u32(rle.kept);
    bm_puts(" rle_bytes=");
    bm_put_u32((uint32_t)rle.bytes);
    bm_puts(" workspace=");
    bm_put_u32((uint32_t)need);
    bm_puts("\n");
    st = place_workspace(&view, &rle, &shader, tables, need);
    if (st != VSH_OK)
        return fail("the workspace's placement probe", st);
    st = vsh_shader_set_light(&shader, (vsh_light){ 0 });
    if (st != VSH_OK)
        return fail("vsh_shader_set_light", st);
    if (check_faults(&view, &rle, &shader, tables, &m, need) != 0)
        return fail("a fault returned another status", VSH_OK);
#if FW_DEMO_BAD_POINTER
    touch_bad_pointer();
    return 2;
#endif
    for (f = 0; f < FW_DEMO_FRAMES; ++f) {
        const uint32_t start = bm_cycle_counter();
        st = fw_demo_frame(f, fw_span, &shader, &view, &rle, workspace, need, image, &stats);
        if (st != VSH_OK)
            return fail("a frame", st);
        report_frame(f, bm_cycle_counter() - start);
    }
    report_placement(tables);
    if (bm_have_cycle_counter)
        report_calibration();
    send_image(FW_DEMO_SHOWN_FRAME);
    bm_puts("stack used ");
    bm_put_u32(bm_stack_used());
    bm_puts(" of ");
    bm_put_u32(bm_stack_size());
    bm_puts("\n");
    bm_puts("demo ok\n");
    return 0;
}
