/* rle.h - the classified run-length volume, and shear-warp that pays only for what a frame shows.
 *
 * render.h's compositor asks for every voxel of every slice: a transparent
 * voxel is still shaded and every sample position still visited.  This path
 * does what Lacroute and Levoy's VolPack does and the same arithmetic as
 * render.h, so it gives the same image bits:
 *
 *   classify once  vsh_rle_build keeps, per scanline, only the voxels the
 *                  opacity table makes visible - their packed words (voxel.h),
 *                  not colours - as (skip, count) runs.  A light move
 *                  rebuilds nothing; a view move rebuilds nothing; only a new
 *                  classification does.
 *   skip empty     a frame walks the runs: transparent runs cost nothing, and
 *                  sample positions with four transparent corners are never
 *                  visited.
 *   skip opaque    each intermediate pixel whose opacity reached the view's
 *                  termination threshold gets a link past it (path-compressed,
 *                  Lacroute's run-length intermediate image), so terminated
 *                  rays cost one jump per run of them.
 *   shade late     a voxel is shaded, through the caller's span function (any
 *                  kernel of shade.h, or a plan; one call per slice), only
 *                  when one of the four intermediate pixels it contributes
 *                  to is still open when its slice begins.
 *
 * Copies.  A scanline runs along the slice's fastest axis i.  For principal
 * axes z and y that axis is x in both (render.h: k = z -> (x, y), k = y ->
 * (x, z)), and the scanline (y, z) is the same voxels in both; only k = x
 * needs scanlines along y.  Each copy stores its lines so that one slice's
 * lines are adjacent in memory for the axis it serves, which is what makes
 * a frame stream through them:
 *   "x runs"      lines (y, z), index y + ny z: principal axis z (and y);
 *   "x runs by y" the same lines, index z + nz y: principal axis y;
 *   "y runs"      lines (x, z), index z + nz x: principal axis x.
 * VSH_RLE_BOTH (x runs and y runs) renders every view in 2/3 of VolPack's
 * voxel storage; a y-axis view then reads its slice's lines ny apart.
 * VSH_RLE_ALL adds "x runs by y", VolPack's three copies, for views along y
 * that stream as views along z do.  A copy may be left out when the views
 * to render do not need it: a render whose axis has no copy built is
 * refused (VSH_ERR_RANGE).  The renderer picks "x runs by y" for axis y when
 * it is built, else "x runs"; the images are the same bits.
 *
 * Formats.  Classification: `opacity`, rows x 256 bytes, alpha of material
 * row m (voxel bits 24..31) and magnitude code g (bits 16..23) at
 * opacity[m * 256 + g]; a voxel is kept when it is non-zero; a material m >=
 * rows is transparent.  The image is bit for bit render.h's when the span
 * function gives alpha 0 to every voxel the table gives 0 (true of the plan's
 * opacity rule, plan.h, and of a material table's per-material alpha): a
 * dropped voxel's alpha would have been 0, so it contributes nothing to any
 * sample, and both compositors share render.h's sample arithmetic
 * (src/render_sample.h).  Runs: uint16 skip and count (a line is at most 4096
 * voxels), pairs in line order; a line's words are contiguous.  Line tables:
 * uint32 index of each line's first pair and first word (n_lines + 1 each).
 *
 * Memory.  vsh_rle_measure gives the exact bytes of one classification (one
 * pass over the voxels), vsh_rle_bound the most any classification needs.
 * Per copy: 4 bytes per kept voxel, 4 per run pair (two uint16) and 8 per
 * scanline, + 8; 4-byte aligned.  The render workspace
 * (vsh_render_rle_workspace_size) holds render.h's intermediate image, a
 * uint16 link per intermediate pixel, the slice's two row-weight tables (256
 * uint32 each), two scanline buffers of ni + 2 RGBA words, and per slice the
 * voxels to shade, their colours (right after the voxels: a slice that
 * gathers n voxels shades from and into the 8 n bytes at the buffer's start)
 * and where they go: 10 inter_w inter_h
 * (rounded up to 4) + 2048 + 8 (ni + 2) + 4 (nj + 1) + 8 ni nj + 4 nj
 * floor((ni + 1) / 2) bytes.
 *
 * Counts (vsh_rle_stats).  Visited: kept voxels looked at one by one - those
 * gathered for shading and the one that ends each gathered stretch.  The walk
 * goes through the runs and the links in lockstep (Lacroute): a run, or the
 * part of one, whose pixels are all terminated is passed by arithmetic and
 * not visited, so visited is far below the kept voxels once the image
 * fills.  Shaded: voxels given to the span function.  Samples: samples composited - equal to render.h's
 * vsh_render_stats.samples for the same view and classification, a check the
 * tests make.  Skipped: open-pixel searches that jumped at least one
 * terminated pixel.
 *
 * Multiplications: the same sums as render.h's sample, factored (the
 * separable form of src/render_sample.h, exact): per slice, two row-weight
 * tables by additions; per buffer column a sample row reads, 6 (3 when only
 * one of its two voxels is visible); per composited sample 4, plus the over's
 * 4 unless the pixel is still at A = 0.  Adjacent samples share a column, so
 * a run of samples costs about 14 per sample where render.h's costs 20; its
 * 9 per output pixel; none per visited or shaded voxel beyond the kernel's
 * (0 for table kernels); building the runs has none.
 */
#ifndef VSH_RLE_H
#define VSH_RLE_H

#include "volshade/render.h"

#ifdef __cplusplus
extern "C" {
#endif

#define VSH_RLE_X_RUNS 0x1u  /* lines along x, z after z: principal axes z and y */
#define VSH_RLE_Y_RUNS 0x2u  /* lines along y, x after x: principal axis x */
#define VSH_RLE_XY_RUNS 0x4u /* lines along x, y after y: principal axis y */
#define VSH_RLE_BOTH (VSH_RLE_X_RUNS | VSH_RLE_Y_RUNS)
#define VSH_RLE_ALL (VSH_RLE_X_RUNS | VSH_RLE_Y_RUNS | VSH_RLE_XY_RUNS)

/* One copy: the runs of every scanline along one axis. */
typedef struct vsh_rle_lines {
    uint32_t n_lines;          /* ny nz (x runs) or nx nz (y runs); 0 when not built */
    uint32_t length;           /* voxels per line: nx (x runs) or ny (y runs) */
    const uint32_t *line_pair; /* n_lines + 1: index of each line's first (skip, count) pair */
    const uint32_t *line_word; /* n_lines + 1: index of each line's first kept word */
    const uint16_t *pairs;     /* 2 per run: transparent voxels skipped, then kept voxels */
    const uint32_t *words;     /* kept packed voxels, line after line */
} vsh_rle_lines;

/* Treat as read-only; filled by vsh_rle_build.  Points into the caller's memory. */
typedef struct vsh_rle_volume {
    uint32_t nx, ny, nz;
    uint32_t flags;            /* the copies built: VSH_RLE_X_RUNS, _Y_RUNS, _XY_RUNS */
    uint32_t kept;             /* voxels the classification keeps (at most 2^32 - 1) */
    vsh_rle_lines x_runs, y_runs, xy_runs;
    size_t bytes;              /* memory in use */
} vsh_rle_volume;

/* The copy (one VSH_RLE_* flag) a render along principal axis `axis` reads
 * when the copies in `built` exist, into *copy: the renderer's own choice
 * (vsh_render_rle_composite asks this function).  Axis x: y runs; axis y: x
 * runs by y when built, else x runs; axis z: x runs.  With built =
 * VSH_RLE_ALL it is the copy that streams best for the axis, so OR-ing it
 * over a set of views gives the copies to build for them.  Errors: NULL,
 * RANGE (axis not x, y or z; built 0 or with unknown bits; no copy in built
 * serves the axis - the render would be refused); *copy is written only on
 * success. */
vsh_status vsh_rle_copy_for_axis(vsh_axis axis, uint32_t built, uint32_t *copy);

/* Exact bytes vsh_rle_build needs for this classification.  Errors: NULL,
 * RANGE (a dimension 0 or above VSH_RENDER_DIM_MAX, rows 0 or above 256,
 * flags 0 or unknown), SIZE (voxel_count below nx ny nz), OVERFLOW (more
 * than 2^32 - 1 kept voxels, or bytes beyond size_t). */
vsh_status vsh_rle_measure(const uint32_t *voxels, size_t voxel_count, uint32_t nx, uint32_t ny, uint32_t nz,
                           const uint8_t *opacity, uint32_t rows, uint32_t flags, size_t *bytes);

/* Bytes enough for any classification of an nx x ny x nz volume (every
 * voxel kept, and a line's most runs, ceil(length / 2)), for static
 * allocation.  Errors: NULL, RANGE, OVERFLOW. */
vsh_status vsh_rle_bound(uint32_t nx, uint32_t ny, uint32_t nz, uint32_t flags, size_t *bytes);

/* Classifies the x-fastest packed volume into runs in `memory` (4-byte
 * aligned, `bytes` from vsh_rle_measure or more).  Errors: those of
 * vsh_rle_measure, ALIGN, SIZE (memory), RANGE (memory overlaps the voxels
 * or the opacity table).  Nothing is written to *rle on an error. */
vsh_status vsh_rle_build(vsh_rle_volume *rle, const uint32_t *voxels, size_t voxel_count, uint32_t nx, uint32_t ny,
                         uint32_t nz, const uint8_t *opacity, uint32_t rows, uint32_t flags, void *memory,
                         size_t bytes);

/* Shades n kept voxels of slice k (along the view's principal axis, k in
 * 0 .. nk - 1: for a depth cue) into n RGBA8 words.  The renderer passes
 * the same `voxels` (its gather buffer) in every call and rgba = voxels + n,
 * right after them: the function writes exactly those n words and nothing
 * past them.  A status other than VSH_OK stops the render and is returned
 * by it. */
typedef vsh_status (*vsh_rle_span_fn)(void *ctx, uint32_t k, const uint32_t *voxels, uint32_t *rgba, size_t n);

/* Span functions for the two shaders of the library: ctx is a const
 * vsh_shader * (vsh_shade) or a const vsh_plan * (vsh_plan_shade). */
vsh_status vsh_rle_span_shader(void *ctx, uint32_t k, const uint32_t *voxels, uint32_t *rgba, size_t n);
vsh_status vsh_rle_span_plan(void *ctx, uint32_t k, const uint32_t *voxels, uint32_t *rgba, size_t n);

typedef struct vsh_rle_stats {
    uint32_t slices;          /* slices composited */
    uint64_t visited;         /* kept voxels walked */
    uint64_t shaded;          /* voxels shaded */
    uint64_t samples;         /* samples composited */
    uint64_t skipped;         /* jumps over terminated pixels */
} vsh_rle_stats;

/* Workspace bytes for this view (4-byte aligned).  Errors: NULL, RANGE (a
 * view not from vsh_render_view_init), OVERFLOW. */
vsh_status vsh_render_rle_workspace_size(const vsh_render_view *view, size_t *bytes);

/* Composites the runs front to back into the workspace's intermediate image
 * (render.h's layout and bits).  Errors: NULL (view, rle, span, workspace),
 * RANGE (a view not from vsh_render_view_init, a volume of other dimensions
 * than the view's, or without the copy the view's axis needs), OVERFLOW,
 * SIZE, ALIGN, or the span function's status (the workspace is then partly
 * composited; stats are written only on success). */
vsh_status vsh_render_rle_composite(const vsh_render_view *view, const vsh_rle_volume *rle, vsh_rle_span_fn span,
                                    void *ctx, void *workspace, size_t workspace_bytes, vsh_rle_stats *stats);

/* vsh_render_rle_composite, then render.h's warp into the RGB8 image
 * (width x height x 3 bytes).  The image's SIZE and its overlap with the
 * workspace (RANGE) are checked before any work. */
vsh_status vsh_render_rle(const vsh_render_view *view, const vsh_rle_volume *rle, vsh_rle_span_fn span, void *ctx,
                          void *workspace, size_t workspace_bytes, uint8_t *image, size_t image_bytes,
                          vsh_rle_stats *stats);

#ifdef __cplusplus
}
#endif

#endif /* VSH_RLE_H */
