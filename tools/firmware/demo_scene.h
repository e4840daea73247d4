/* demo_scene.h - the bare-metal demo's scene, one definition for the firmware image (demo_main.c) and the host checker (fwcheck.cpp).
 *
 * The scene is the R3000 frame's (tools/crosscheck/frame_scene.h) at half
 * the resolution: the soft sphere of frame_scene.h sampled at every other
 * voxel, FW_DEMO_N^3 = 64^3 (voxel (x, y, z) is the 128^3 sphere's
 * (2x, 2y, 2z): radius 22 voxels, centre 31.75), made by its integer code;
 * vsh_normalize, vsh_rle_build with frame_scene.h's value x gradient opacity
 * table (both run copies), its materials and the quarter table kernel; its
 * view (3, 2, 8), 128 x 128 pixels.  Half, because gxemul normalizes the
 * 128^3 volume in 45 s on a loaded machine, the boot's budget is 60 s.  The demo renders FW_DEMO_FRAMES frames
 * with the light going once round: frame f takes step f * FW_DEMO_ORBIT_STRIDE
 * of frame_scene.h's 36-step orbit (0, 90, 180, 270 degrees of azimuth).
 * The image sent in full is the last.
 *
 * The checksum is CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320,
 * initial and final XOR 0xFFFFFFFF; "123456789" gives 0xCBF43926) of the
 * frame's RGB bytes in order, bit by bit: no table, so no RAM or ROM for one.
 *
 * C99 and C++17 both: static inline functions, no libc.
 */
#ifndef FW_DEMO_SCENE_H
#define FW_DEMO_SCENE_H

#include <stddef.h>
#include <stdint.h>

#include "../crosscheck/frame_scene.h"
#include "volshade.h"

#ifndef FW_DEMO_N
#define FW_DEMO_N 64u /* 128 (the R3000 frame's own volume) or 64; -D for the instruction-count build */
#endif
#define FW_DEMO_STRIDE (XC_FRAME_N / FW_DEMO_N)
#define FW_DEMO_VOXELS (FW_DEMO_N * FW_DEMO_N * FW_DEMO_N)
#define FW_DEMO_FRAMES 4u
#define FW_DEMO_ORBIT_STRIDE (XC_FRAME_ORBIT_STEPS / FW_DEMO_FRAMES)
#define FW_DEMO_IMAGE_BYTES (XC_FRAME_WIDTH * XC_FRAME_WIDTH * 3u)
#define FW_DEMO_SHOWN_FRAME (FW_DEMO_FRAMES - 1u)

/* The caller's memory for the scene: every buffer sized by the macros above
 * or by the library's size functions. */
typedef struct fw_demo_memory {
    uint8_t *samples;          /* FW_DEMO_VOXELS bytes */
    uint32_t *words;           /* FW_DEMO_VOXELS words */
    uint8_t *opacity;          /* XC_FRAME_MATERIALS x 256 bytes */
    void *rle_memory;          /* rle_bytes, 4-byte aligned */
    size_t rle_bytes;
    uint32_t *material_table;  /* material_bytes */
    size_t material_bytes;
} fw_demo_memory;

static inline uint32_t fw_crc32(const uint8_t *bytes, size_t n)
{
    uint32_t crc = 0xffffffffu;
    size_t i;
    int bit;
    for (i = 0; i < n; ++i) {
        crc ^= bytes[i];
        for (bit = 0; bit < 8; ++bit)
            crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
    return crc ^ 0xffffffffu;
}

/* frame_scene.h's sphere at every FW_DEMO_STRIDE-th voxel. */
static inline void fw_demo_sphere(uint8_t *out)
{
    uint32_t x, y, z, i = 0;
    for (z = 0; z < FW_DEMO_N; ++z)
        for (y = 0; y < FW_DEMO_N; ++y)
            for (x = 0; x < FW_DEMO_N; ++x)
                out[i++] = xc_frame_sphere_value(FW_DEMO_STRIDE * x, FW_DEMO_STRIDE * y, FW_DEMO_STRIDE * z);
}

/* vsh_normalize's input for FW_DEMO_N^3 bytes at `data`: frame_scene.h's
 * classification (value >> 5, through map[256]), weights 1.0, mag_shift 0. */
static inline void fw_demo_normalize_input(const void *data, uint8_t map[256], vsh_volume *vol,
                                           vsh_normalize_params *np)
{
    xc_frame_classify_map(map);
    vol->data = data;
    vol->type = VSH_SCALAR_U8;
    vol->nx = vol->ny = vol->nz = FW_DEMO_N;
    np->classify = map;
    np->classify_shift = 0;
    np->weight_q8[0] = np->weight_q8[1] = np->weight_q8[2] = 256; /* 1.0 in UQ8.8 */
    np->mag_shift = 0;
}

/* The sphere, normalized and classified into runs.  *needed gets the bytes
 * the runs need (so a caller with too little memory can say how much). */
static inline vsh_status fw_demo_volume(const fw_demo_memory *m, vsh_rle_volume *rle, size_t *needed)
{
    uint8_t map[256];
    vsh_volume vol;
    vsh_normalize_params np;
    vsh_status st;
    fw_demo_sphere(m->samples);
    fw_demo_normalize_input(m->samples, map, &vol, &np);
    st = vsh_normalize(&vol, &np, m->words, FW_DEMO_VOXELS);
    if (st != VSH_OK)
        return st;
    xc_frame_opacity(m->opacity);
    st = vsh_rle_measure(m->words, FW_DEMO_VOXELS, FW_DEMO_N, FW_DEMO_N, FW_DEMO_N, m->opacity,
                         XC_FRAME_MATERIALS, VSH_RLE_BOTH, needed);
    if (st != VSH_OK)
        return st;
    if (*needed > m->rle_bytes)
        return VSH_ERR_SIZE;
    return vsh_rle_build(rle, m->words, FW_DEMO_VOXELS, FW_DEMO_N, FW_DEMO_N, FW_DEMO_N, m->opacity,
                         XC_FRAME_MATERIALS, VSH_RLE_BOTH, m->rle_memory, m->rle_bytes);
}

/* The quarter-kernel shader on `tables` (ROM or built), light not yet set. */
static inline vsh_status fw_demo_shader(const fw_demo_memory *m, const vsh_q14 *tables, size_t table_bytes,
                                        vsh_shader *shader)
{
    /* In shade.h's field order (C99 and C++17 both, so no designators): kernel, layout, its
     * tables, no LUT (a table kernel), the material table, one-sided. */
    const vsh_shader_config config = { VSH_KERNEL_QUARTER, VSH_LAYOUT_QUARTER, tables, table_bytes, NULL, 0,
                                       m->material_table, m->material_bytes, XC_FRAME_MATERIALS, VSH_ONE_SIDED };
    vsh_material materials[XC_FRAME_MATERIALS];
    vsh_status st;
    xc_frame_materials(materials);
    st = vsh_material_table_build(materials, XC_FRAME_MATERIALS, m->material_table, m->material_bytes);
    if (st != VSH_OK)
        return st;
    return vsh_shader_init(shader, &config);
}

static inline vsh_status fw_demo_view(vsh_render_view *view)
{
    vsh_render_params p;
    xc_frame_view_params(&p);
    p.nx = p.ny = p.nz = FW_DEMO_N;
    return vsh_render_view_init(view, &p);
}

/* Frame f: its light move, then the run-length render into image, each slice shaded by span (ctx:
 * the shader; vsh_rle_span_shader, or the firmware's wrapper that notes where the streams are). */
static inline vsh_status fw_demo_frame(uint32_t frame, vsh_rle_span_fn span, vsh_shader *shader,
                                       const vsh_render_view *view, const vsh_rle_volume *rle, void *workspace,
                                       size_t workspace_bytes, uint8_t *image, vsh_rle_stats *stats)
{
    vsh_light light;
    vsh_status st = xc_frame_light(frame * FW_DEMO_ORBIT_STRIDE, &light);
    if (st == VSH_OK)
        st = vsh_shader_set_light(shader, light);
    if (st == VSH_OK)
        st = vsh_render_rle(view, rle, span, shader, workspace, workspace_bytes, image,
                            FW_DEMO_IMAGE_BYTES, stats);
    return st;
}

#endif /* FW_DEMO_SCENE_H */
