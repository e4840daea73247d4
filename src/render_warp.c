/* render_warp.c - shear-warp's 2-D warp: intermediate image -> RGB8 image by the inverse affine (render.h).
 *
 * Per output pixel: its intermediate position (u, v), Q24 int64, is the row's
 * start (u0 + py du/dy, computed) plus px additions of du/dx.  Rounded to Q15
 * it splits into a pixel x0 and a weight fx in 0..32767; likewise y.  The
 * four neighbours (zero outside the intermediate image) are interpolated
 * per channel, separably:
 *
 *   row   h = (c0 (32768 - fx) + c1 fx + 2^14) >> 15   c Q8 <= 65535: < 2^31
 *   col   C = (h0 (32768 - fy) + h1 fy + 2^14) >> 15   again Q8, <= 65535
 *   out   min(255, (C + 128) >> 8)
 *
 * 12 multiplications per output pixel, none outside the intermediate image.
 */
#include "volshade/render.h"
#include "internal.h"
#include "render_internal.h"

static VSH_ALWAYS_INLINE uint32_t lerp_q15(uint32_t a, uint32_t b, uint32_t f)
{
    return (VSH_MUL(a, 32768u - f) + VSH_MUL(b, f) + 16384u) >> 15;
}

/* Channel ch of intermediate pixel (x, y), or 0 outside the image. */
static VSH_ALWAYS_INLINE uint32_t inter_at(const uint16_t *inter, uint32_t w, uint32_t h, int32_t x, int32_t y,
                                           uint32_t ch)
{
    if (x < 0 || y < 0 || (uint32_t)x >= w || (uint32_t)y >= h)
        return 0u;
    return VSH_LD(&inter[((size_t)(uint32_t)y * w + (uint32_t)x) * VSHI_INTER_CHANNELS + ch]);
}


/* Channel ch of the four neighbours (x, y) .. (x + 1, y + 1), all inside the image. */
static VSH_ALWAYS_INLINE uint32_t warp_inside(const uint16_t *p, uint32_t w, uint32_t fx, uint32_t fy, uint32_t ch)
{
    const uint16_t *q = p + (size_t)w * VSHI_INTER_CHANNELS;
    uint32_t top = lerp_q15(VSH_LD(&p[ch]), VSH_LD(&p[VSHI_INTER_CHANNELS + ch]), fx);
    uint32_t bot = lerp_q15(VSH_LD(&q[ch]), VSH_LD(&q[VSHI_INTER_CHANNELS + ch]), fx);
    return (lerp_q15(top, bot, fy) + 128u) >> 8;
}

static void warp_pixel(const vsh_render_view *v, const uint16_t *inter, int64_t u, int64_t w, uint8_t *out)
{
    const int64_t q15_u = (u + 256) >> 9, q15_v = (w + 256) >> 9;
    const int64_t x0 = q15_u >> 15, y0 = q15_v >> 15;
    uint32_t fx, fy, ch;
    if (x0 < -1 || y0 < -1 || x0 >= (int64_t)v->inter_w || y0 >= (int64_t)v->inter_h) {
        VSH_ST(&out[0], (uint8_t)0);
        VSH_ST(&out[1], (uint8_t)0);
        VSH_ST(&out[2], (uint8_t)0);
        return;
    }
    fx = (uint32_t)(q15_u & 32767);
    fy = (uint32_t)(q15_v & 32767);
    if (x0 >= 0 && y0 >= 0 && x0 + 1 < (int64_t)v->inter_w && y0 + 1 < (int64_t)v->inter_h) {
        /* all four neighbours inside: the same arithmetic without the edge tests */
        const uint16_t *p = inter + ((size_t)y0 * v->inter_w + (size_t)x0) * VSHI_INTER_CHANNELS;
        for (ch = 0; ch < 3u; ++ch) {
            uint32_t c = warp_inside(p, v->inter_w, fx, fy, ch);
            VSH_ST(&out[ch], (uint8_t)(c > 255u ? 255u : c));
        }
        return;
    }
    for (ch = 0; ch < 3u; ++ch) {
        const int32_t x = (int32_t)x0, y = (int32_t)y0;
        uint32_t top = lerp_q15(inter_at(inter, v->inter_w, v->inter_h, x, y, ch),
                                inter_at(inter, v->inter_w, v->inter_h, x + 1, y, ch), fx);
        uint32_t bot = lerp_q15(inter_at(inter, v->inter_w, v->inter_h, x, y + 1, ch),
                                inter_at(inter, v->inter_w, v->inter_h, x + 1, y + 1, ch), fx);
        uint32_t c = (lerp_q15(top, bot, fy) + 128u) >> 8;
        VSH_ST(&out[ch], (uint8_t)(c > 255u ? 255u : c));
    }
}

void vshi_render_warp_image(const vsh_render_view *view, const uint16_t *inter, uint8_t *image)
{
    uint32_t px, py;
    for (py = 0; py < view->height; ++py) {
        int64_t u = view->warp_u0 + (int64_t)py * view->warp_du_dy;
        int64_t w = view->warp_v0 + (int64_t)py * view->warp_dv_dy;
        uint8_t *out = image + (size_t)py * view->width * 3u;
        for (px = 0; px < view->width; ++px) {
            warp_pixel(view, inter, u, w, out);
            u += view->warp_du_dx;
            w += view->warp_dv_dx;
            out += 3;
        }
    }
}

vsh_status vsh_render_warp(const vsh_render_view *view, const void *workspace, size_t workspace_bytes,
                           uint8_t *image, size_t image_bytes)
{
    size_t need;
    if (view == NULL || workspace == NULL || image == NULL)
        return VSH_ERR_NULL;
    if (!vshi_render_view_ok(view))
        return VSH_ERR_RANGE;
    need = vshi_render_bytes(view->inter_w, view->inter_h, view->ni, view->nj, NULL);
    if (need == 0u)
        return VSH_ERR_OVERFLOW;
    if (workspace_bytes < need || image_bytes / 3u / view->width < view->height)
        return VSH_ERR_SIZE;
    if (!VSH_IS_ALIGNED(workspace, 4))
        return VSH_ERR_ALIGN;
    if (vshi_bytes_overlap(workspace, workspace_bytes, image, image_bytes))
        return VSH_ERR_RANGE;
    vshi_render_warp_image(view, (const uint16_t *)workspace, image);
    return VSH_OK;
}

vsh_status vsh_render(const vsh_render_view *view, vsh_render_slice_fn shade_slice, void *ctx,
                      void *workspace, size_t workspace_bytes, uint8_t *image, size_t image_bytes,
                      vsh_render_stats *stats)
{
    vsh_status s = vshi_render_image_check(view, workspace, workspace_bytes, image, image_bytes);
    if (s != VSH_OK)
        return s;
    s = vsh_render_composite(view, shade_slice, ctx, workspace, workspace_bytes, stats);
    if (s != VSH_OK)
        return s;
    return vsh_render_warp(view, workspace, workspace_bytes, image, image_bytes);
}
