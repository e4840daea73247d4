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

#ifndef FW_DEMO_ROM_TABLES
#define FW_DEMO_ROM_TABLES 1
#endif
#ifndef FW_DEMO_BAD_POINTER
#define FW_DEMO_BAD_POINTER 0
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
static uint32_t workspace[FW_WORKSPACE_BYTES / 4u + 1u]; /* one spare word for the unaligned case */
static uint32_t material_table[XC_FRAME_MATERIALS * VSH_NL_LEVELS];
static uint8_t image[FW_DEMO_IMAGE_BYTES];
#if !FW_DEMO_ROM_TABLES
static vsh_q14 ram_tables[VSH_QUARTER_ENTRIES];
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
    *st = vsh_tables_build(VSH_LAYOUT_QUARTER, ram_tables, sizeof ram_tables);
    return ram_tables;
#endif
}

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
    const fw_demo_memory m = { samples, words, opacity, rle_memory, sizeof rle_memory, material_table,
                               sizeof material_table };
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
        st = fw_demo_frame(f, &shader, &view, &rle, workspace, need, image, &stats);
        if (st != VSH_OK)
            return fail("a frame", st);
        report_frame(f, bm_cycle_counter() - start);
    }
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
