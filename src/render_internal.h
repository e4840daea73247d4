/* render_internal.h - the renderer's workspace layout and view check, shared by src/render*.c. */
#ifndef VSH_RENDER_INTERNAL_H
#define VSH_RENDER_INTERNAL_H

#include "volshade/render.h"
#include "internal.h"

/* An intermediate pixel: R, G, B (Q8) and A (Q16), uint16 each. */
#define VSHI_INTER_CHANNELS 4u
#define VSHI_INTER_PIXEL_BYTES 8u

/* Bytes of an intermediate image of w x h pixels, then of a slice buffer of
 * ni x (nj + 2) words (a zero row above and below the slice), and their sum;
 * 0 when the sum does not fit size_t.  The slice starts at the intermediate
 * image's byte count, a multiple of 8, so it stays 4-byte aligned. */
size_t vshi_render_bytes(uint32_t w, uint32_t h, uint32_t ni, uint32_t nj, size_t *inter_bytes);

/* The checks every entry point makes on a view: what vsh_render_view_init
 * guarantees, so a view that was not made by it cannot index outside the
 * workspace.  1 if it passes. */
int vshi_render_view_ok(const vsh_render_view *v);

/* The checks vsh_render and vsh_render_rle make before compositing, in
 * their documented order: NULL view or image, the view, an image smaller than
 * width x height x 3, an image over the workspace (a NULL workspace is left
 * for the compositor to report). */
vsh_status vshi_render_image_check(const vsh_render_view *v, const void *workspace, size_t workspace_bytes,
                                   const uint8_t *image, size_t image_bytes);

/* A compositor's workspace of `need` bytes (0: its size overflowed size_t):
 * OVERFLOW, then SIZE when the caller gave fewer bytes, then ALIGN when it is
 * not 4-byte aligned. */
vsh_status vshi_workspace_check(size_t need, const void *workspace, size_t workspace_bytes);

/* The warp's work, after every check: the intermediate image (inter_w x
 * inter_h pixels, render.h's layout) into the width x height RGB8 image. */
void vshi_render_warp_image(const vsh_render_view *v, const uint16_t *inter, uint8_t *image);

#endif /* VSH_RENDER_INTERNAL_H */
