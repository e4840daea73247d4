/* render.h - a fixed-point shear-warp renderer (Lacroute-Levoy 1994): orthographic view, RGB8 image.
 *
 * Integer-only (firmware), no allocation: the caller owns the workspace and
 * the image.  Three jobs, three sources:
 *
 *   view set-up  (render_view.c)  vsh_render_view_init, once per view
 *   compositing  (render_composite.c)  slice by slice, front to back
 *   warp         (render_warp.c)  intermediate image -> final image
 *
 * Geometry.  Voxel (x, y, z) is the point (x sx, y sy, z sz) of the world, sx..sz
 * the voxel spacing (CT head: 1, 1, 2; a CT of 0.957 x 0.957 x 1.5 mm: just
 * that); a voxel's cell is the box of side one voxel around it, so the
 * volume is the box [-1/2, n - 1/2] on each axis in index units.  Only the
 * ratios of the spacings matter: the image is fitted to the output.  dir is
 * the view direction, from the eye into the volume; the camera's right
 * vector is dir x up, its up vector right x dir (both normalised), so up
 * need only not be parallel to dir.  Output pixel (px, py)
 * has its centre at (px + 1/2, py + 1/2); row 0 is the top of the image, px
 * grows to the right.  The projected bounding box of the volume is fitted
 * into width x height, centred, keeping the aspect ratio (one scale for both
 * axes); what lies outside the volume is black.
 *
 * Principal axis k: the axis of the largest |dir_a| / s_a (the direction in
 * voxel-index space; on a tie z, then y, then x).  The other two are i and j
 * in increasing order: k = x -> (i, j) = (y, z); k = y -> (x, z); k = z ->
 * (x, y).  A slice is the ni x nj plane of voxels with one k, i fastest.
 * Front to back: k ascending if dir_k > 0, else descending.  With v the
 * direction in index units, slice k is shifted into the intermediate image by
 *
 *   off_i(k) = t_i + s_i k,   s_i = -v_i / v_k,  |s_i| <= 1   (same for j)
 *
 * with t_i = max(0, -s_i) (nk - 1), so every offset is >= 0.  Voxel (i, j) of
 * slice k lands at intermediate position (i + off_i(k), j + off_j(k)), and the
 * intermediate pixel (u, v) is the ray through voxel-index point
 * (u - t_i, v - t_j, 0).  The intermediate image is
 * inter_w = ni + 1 + floor(max off_i), inter_h = nj + 1 + floor(max off_j)
 * pixels (at most ni + nk by nj + nk).
 *
 * Formats (Q<n>: value = raw / 2^n):
 *
 *   dir, up        integers, each component in [-VSH_RENDER_VEC_MAX, VSH_RENDER_VEC_MAX]
 *   spacing        UQ8.8 (uint16, VSH_RENDER_SPACING_ONE = 256 is 1.0), any
 *                  value 1 .. 65535 (1/256 .. 255.996) per axis; only the
 *                  ratios matter, so a caller keeps precision by scaling
 *                  the largest towards 2^15 (vsh does: round(32768 s_a /
 *                  s_max), a relative error below 2^-12 for ratios up to 16)
 *   camera         unit vectors Q30 (int32): forward and right within 1 LSB
 *                  of exact, up = right x forward within 4
 *   shear s_i, s_j Q16 (int32): round(2^16 (-v_i / v_k)) = round(-2^16 d_i s_k
 *                  / (d_k s_i)), one exact integer division (within 1/2 LSB;
 *                  numerator < 2^46, denominator < 2^30)
 *   offsets        off(k) = t + s k in Q16 (t = -s (nk - 1) if s < 0, else 0),
 *                  rounded to Q8 per slice: (off + 128) >> 8 = 256 o + f,
 *                  o whole pixels, f in 0..255 the per-slice fraction
 *   slice weights  1-D Q8: f on column u - o - 1, 256 - f on column u - o
 *                  (rows likewise); corner weights w = wi * wj, Q16, four of
 *                  them summing to exactly 65536
 *   voxel opacity  a9 = a + (a >> 7) for alpha a of the RGBA8 word: 0..256, Q8,
 *                  so 255 is exactly 1.0 (within 127/65280 < 1/510 of a / 255)
 *   sample         q_c = w_c a9_c per corner (Q24, <= 2^24);
 *                  opacity A_s = (sum q_c + 2^7) >> 8, Q16, 0..65536;
 *                  colour C_s = (sum q_c col_c + 2^15) >> 16, Q8 opacity-
 *                  weighted (associated), 0..65280 (sum <= 2^24 * 255 < 2^32)
 *   accumulators   per intermediate pixel, uint16: colour C Q8 (R, G, B) and
 *                  opacity A Q16; compositing over, front to back, T = 65536 - A:
 *                    C += (T C_s + 2^15) >> 16     (T C_s <= 2^16 * 65280)
 *                    A += A_s - ((A A_s + 2^15) >> 16)
 *                  A < threshold <= 65535 whenever a sample is composited, so
 *                  A A_s + 2^15 <= 65534 * 65536 + 2^15 < 2^32: every product
 *                  is proven to fit uint32, no 64-bit arithmetic per sample.
 *                  A saturates at 65535 and C at 65535 (16-bit store).
 *   termination    a pixel whose A >= ert_threshold (Q16, 1..65535; default
 *                  62259 = 0.95) takes no further samples.  65535 is the
 *                  least termination the format allows: it stops a ray only
 *                  when at most 2^-16 transparency is left.  Skipping changes a
 *                  channel by at most 255 (65536 - threshold) / 65536 levels
 *                  (12.75 at 0.95) plus rounding.
 *   view set-up    screen extent of the box in Q(30 - e) world units (a
 *                  world unit is one spacing LSB; e >= 0 the least shift
 *                  that brings every (2 n_a - 1) s_a to <= 2^17, so 0 for
 *                  spacings up to 16 LSB), pixel size Q(40 - e), inverse warp
 *                  coefficients Q46 index units per world unit (a 128 / 64-bit
 *                  division, once per view)
 *   warp           inverse affine, output pixel -> intermediate position, Q24
 *                  (int64 row starts; along a row a 32-bit pixel and Q24
 *                  fraction stepped by additions, the same integers);
 *                  bilinear weights Q15, separable with a rounding to Q8 after
 *                  each pass (every product < 2^31); out = min(255, (C + 128) >> 8)
 *                  per channel; outside the intermediate image is black.
 *
 * Rounding error of the compositing, per sample, in Q8 units of a channel:
 * at most 1/2 from C, 1/2 from C_s and 1 from the opacity (A and A_s each
 * round by 1/2 in Q16; the transparency error is damped by (1 - A_s) at
 * each step): n samples are within 2n / 256 of a level of the exact over
 * operator on the same samples, before the final rounding to 8 bits.
 *
 * Opacity is per sample, not corrected for the length of the ray between two
 * slices (1 / |cos| of the angle to axis k): an oblique view of the same
 * volume is a little more transparent than an axis-aligned one.
 *
 * Multiplications (32 x 32 -> 32-bit): per sample, i.e. per intermediate
 * pixel within a slice's footprint, 20: 4 corner weights by opacity, 12 by
 * colour, 3 + 1 to composite; none for a sample of a terminated pixel or
 * whose four corner voxels are all transparent.  Per slice 6, per output
 * pixel 9 (warp), none outside the volume's footprint or where its four
 * intermediate neighbours are black.  Shading a voxel with a table kernel
 * adds none.  The view set-up uses 64-bit arithmetic, its divisions and
 * square root bit by bit (no libgcc helper), once per view.
 *
 * Memory.  The workspace (vsh_render_workspace_size, 4-byte aligned) holds the
 * intermediate image (8 bytes per pixel: R, G, B, A as uint16) and one slice
 * of RGBA8 words with a zero row above and below: 8 inter_w inter_h
 * + 4 ni (nj + 2) bytes.  vsh_render_workspace_bound gives the most any view
 * of a volume needs, for static allocation.  The image is width x height x 3
 * bytes (R, G, B), row-major, row 0 at the top.  Within the limits below a
 * workspace is under 2^30 bytes, so OVERFLOW can only arise where size_t is
 * narrower than 32 bits.
 *
 * Slices.  The renderer asks for each slice in turn, front to back, through
 * a callback that writes ni x nj RGBA8 words (voxel.h's vsh_rgba layout:
 * R bits 0..7, G, B, A bits 24..31, A = opacity), i fastest, then j.  Only
 * one slice exists at a time: the shaded volume is never held.  Nor need the
 * voxels be: for the z axis the slices come in z order, so a callback can
 * normalize and shade slab by slab from a window of raw slices
 * (normalize.h, "Streaming"); for any axis it can read each slice from
 * storage where the normalized words were written slice by slice (vsh
 * render --slab does that; tests/test_slab.c shows both bit-identical to
 * the whole-volume render).
 * vsh_render_shade_voxels is the callback for packed voxels (voxel.h) and a
 * vsh_shader (or any span shader, such as a shading plan).
 */
#ifndef VSH_RENDER_H
#define VSH_RENDER_H

#include "volshade/shade.h"
#include "volshade/types.h"

#ifdef __cplusplus
extern "C" {
#endif

#define VSH_RENDER_DIM_MAX 4096u      /* volume and image dimensions: 1 .. 4096 */
#define VSH_RENDER_VEC_MAX 16384      /* |dir|, |up| components: at most 2^14 */
#define VSH_RENDER_SPACING_ONE 256u   /* voxel spacing 1.0 in UQ8.8 */
#define VSH_RENDER_SPACING_MAX 65535u /* voxel spacing: 1 .. 65535 (UQ8.8) per axis */
#define VSH_RENDER_ERT_DEFAULT 62259u /* 0.95 in Q16 */
#define VSH_RENDER_ERT_MAX 65535u     /* the least termination the format allows */

typedef enum vsh_axis { VSH_AXIS_X = 0, VSH_AXIS_Y = 1, VSH_AXIS_Z = 2 } vsh_axis;

typedef struct vsh_render_params {
    uint32_t nx, ny, nz;     /* volume, voxels along x, y, z */
    uint16_t spacing[3];     /* voxel spacing along x, y, z: UQ8.8, 1 .. 65535, only ratios matter */
    int32_t dir[3];          /* view direction, from the eye into the volume */
    int32_t up[3];           /* up on the screen; not parallel to dir */
    uint32_t width, height;  /* output image, pixels */
    uint32_t ert_threshold;  /* Q16 opacity that ends a ray, 1 .. 65535 */
} vsh_render_params;

/* Treat as read-only; filled by vsh_render_view_init. */
typedef struct vsh_render_view {
    vsh_axis axis;               /* principal axis k */
    vsh_axis axis_i, axis_j;     /* slice axes, i fastest */
    uint32_t ni, nj, nk;
    uint32_t k_first;            /* front slice */
    int32_t k_step;              /* +1 or -1, front to back */
    int32_t shear_i, shear_j;    /* Q16 */
    int32_t trans_i, trans_j;    /* Q16: off(0) */
    uint32_t inter_w, inter_h;   /* intermediate image, pixels */
    int64_t warp_u0, warp_v0;    /* Q24: intermediate position of output pixel (0, 0)'s centre */
    int64_t warp_du_dx, warp_dv_dx; /* Q24: per output pixel to the right */
    int64_t warp_du_dy, warp_dv_dy; /* Q24: per output row down */
    uint32_t width, height;
    uint32_t ert_threshold;
    uint32_t nx, ny, nz;
} vsh_render_view;

/* Checks the parameters and sets the view up, integer-only.  Errors: NULL,
 * ZERO (dir is the zero vector), RANGE (a dimension 0 or above
 * VSH_RENDER_DIM_MAX, a spacing 0, a dir or up component beyond
 * VSH_RENDER_VEC_MAX, up parallel to dir - the zero up included -, a
 * threshold 0 or above 65535). */
vsh_status vsh_render_view_init(vsh_render_view *view, const vsh_render_params *params);

/* Workspace bytes for this view.  Errors: NULL, OVERFLOW (does not fit size_t). */
vsh_status vsh_render_workspace_size(const vsh_render_view *view, size_t *bytes);

/* Workspace bytes enough for every view of an nx x ny x nz volume.  Errors:
 * NULL, RANGE (a dimension 0 or above VSH_RENDER_DIM_MAX), OVERFLOW. */
vsh_status vsh_render_workspace_bound(uint32_t nx, uint32_t ny, uint32_t nz, size_t *bytes);

/* Image bytes, width * height * 3.  Errors: NULL, OVERFLOW. */
vsh_status vsh_render_image_size(const vsh_render_view *view, size_t *bytes);

/* Writes slice k (along `axis`) as ni x nj RGBA8 words, i fastest, then j,
 * and nothing else.  A status other than VSH_OK stops the render and is
 * returned by it. */
typedef vsh_status (*vsh_render_slice_fn)(void *ctx, vsh_axis axis, uint32_t k, uint32_t *rgba);

/* What a render did (each pointer argument may be NULL). */
typedef struct vsh_render_stats {
    uint32_t slices;          /* slices shaded and composited */
    uint64_t samples;         /* samples composited */
    uint64_t transparent;     /* samples skipped: four transparent corners */
    uint64_t terminated;      /* samples skipped: the ray was terminated */
} vsh_render_stats;

/* Clears the intermediate image and composites every slice, front to back.
 * Errors: NULL (view, callback, workspace), RANGE (a view not from
 * vsh_render_view_init), OVERFLOW, SIZE, ALIGN (workspace not 4-byte
 * aligned), or the callback's status (the workspace is then partly
 * composited; stats are written only on success). */
vsh_status vsh_render_composite(const vsh_render_view *view, vsh_render_slice_fn shade_slice, void *ctx,
                                void *workspace, size_t workspace_bytes, vsh_render_stats *stats);

/* Warps the composited intermediate image into the RGB8 image.  Errors:
 * NULL, RANGE (a view not from vsh_render_view_init, or the image overlaps
 * the workspace), OVERFLOW, SIZE (workspace or image), ALIGN.  Nothing is
 * written on an error. */
vsh_status vsh_render_warp(const vsh_render_view *view, const void *workspace, size_t workspace_bytes,
                           uint8_t *image, size_t image_bytes);

/* vsh_render_composite, then vsh_render_warp; the errors of both, the
 * image's (SIZE, the overlap's RANGE) checked before any work. */
vsh_status vsh_render(const vsh_render_view *view, vsh_render_slice_fn shade_slice, void *ctx,
                      void *workspace, size_t workspace_bytes, uint8_t *image, size_t image_bytes,
                      vsh_render_stats *stats);

/* ---- the slice callback for packed voxels -------------------------------- */

/* Shades n packed voxels into n RGBA8 words (voxels and rgba do not overlap). */
typedef vsh_status (*vsh_render_span_fn)(const void *shading, const uint32_t *voxels, uint32_t *rgba, size_t n);

typedef struct vsh_render_source {
    const uint32_t *voxels;   /* nx * ny * nz packed voxels, x fastest, then y, then z */
    uint32_t nx, ny, nz;      /* as in the render's parameters */
    const vsh_shader *shader; /* shades with vsh_shade ... */
    vsh_render_span_fn span;  /* ... unless this is set: then span(span_ctx, ...) */
    const void *span_ctx;
} vsh_render_source;

/* A vsh_render_slice_fn; ctx is a vsh_render_source.  A z slice is shaded in
 * place (contiguous), a y slice row by row (rows of x are contiguous), an x
 * slice is gathered with stride nx in chunks of 64 words on the stack.
 * Errors: NULL, RANGE (axis, k beyond the volume), or the shader's status. */
vsh_status vsh_render_shade_voxels(void *ctx, vsh_axis axis, uint32_t k, uint32_t *rgba);

#ifdef __cplusplus
}
#endif

#endif /* VSH_RENDER_H */
