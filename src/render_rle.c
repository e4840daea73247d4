/* render_rle.c - shear-warp over the run-length volume: skips transparent runs and terminated pixels (rle.h).
 *
 * Per slice k, front to back, placed as render_composite.c places it (same
 * offsets, same corner weights), per sample row r1 = 0 .. nj of the slice:
 *
 *   shade     row r1's kept voxels into a scanline buffer, each only if one
 *             of the four intermediate pixels it feeds (rows ov + r1 and
 *             ov + r1 + 1, columns ou + c and ou + c + 1) is still open;
 *   sample    the union of sample columns [s, e + 1] of the runs of rows
 *             r1 - 1 and r1, the open pixels only, with render_sample.h's
 *             arithmetic (the same bits as the full-slice compositor);
 *   clear     row r1 - 1's entries, so the buffer is zero outside the runs
 *             again (a dropped voxel reads 0, as its alpha would be).
 *
 * Scanline buffers hold column c at index c + 1, with a zero word at each end
 * for the missing neighbours.  Open pixels are found through a uint16 link per
 * intermediate pixel: 0 while the pixel is open, else a distance to jump
 * (at least 1, at most inter_w); every search compresses the path it took, so
 * a terminated run of pixels costs about one jump per visit.
 */
#include "volshade/rle.h"
#include "volshade/plan.h"
#include "internal.h"
#include "render_internal.h"
#include "render_sample.h"

typedef struct rle_frame {
    const vsh_render_view *v;
    uint16_t *inter;    /* inter_w x inter_h pixels, 4 channels */
    uint16_t *links;    /* inter_w x inter_h */
    uint32_t *row_a;    /* row r1 - 1, ni + 2 words */
    uint32_t *row_b;    /* row r1 */
    const vsh_rle_lines *lines;
    uint32_t k_scale, line_step; /* line of (row j, slice k): k k_scale + j line_step */
    vsh_rle_span_fn span;
    void *ctx;
    vsh_rle_stats st;
} rle_frame;

/* The first open pixel at or after u in a row of w links (w when none). */
static uint32_t next_open_slow(uint16_t *links, uint32_t u, uint32_t w, uint64_t *skipped)
{
    uint32_t t = u, n;
    uint16_t d;
    while (t < w && (d = VSH_LD(&links[t])) != 0u)
        t += d;
    if (t != u) {
        ++*skipped;
        while (u < t && u < w) { /* path compression: every pixel passed now jumps to t */
            n = u + VSH_LD(&links[u]);
            VSH_ST(&links[u], (uint16_t)(t - u));
            u = n;
        }
    }
    return t;
}

/* The common case inline: u itself open (or past the row). */
static VSH_ALWAYS_INLINE uint32_t next_open(uint16_t *links, uint32_t u, uint32_t w, uint64_t *skipped)
{
    if (u >= w || VSH_LD(&links[u]) == 0u)
        return u;
    return next_open_slow(links, u, w, skipped);
}

static VSH_ALWAYS_INLINE int open_at(const uint16_t *links, uint32_t u)
{
    return VSH_LD(&links[u]) == 0u;
}

/* Shades the kept voxels of one line that feed an open pixel into buf. */
static vsh_status shade_row(rle_frame *f, uint32_t line, uint32_t k, uint32_t *buf, uint32_t ou, uint32_t row0)
{
    const vsh_rle_lines *l = f->lines;
    const uint32_t w = f->v->inter_w;
    uint16_t *l0 = f->links + (size_t)row0 * w, *l1 = l0 + w;
    uint32_t p = VSH_LD(&l->line_pair[line]), p_end = VSH_LD(&l->line_pair[line + 1u]);
    const uint32_t *words = l->words + VSH_LD(&l->line_word[line]);
    uint32_t c = 0;
    for (; p < p_end; ++p) {
        const uint32_t s = c + VSH_LD(&l->pairs[2u * p]), n = VSH_LD(&l->pairs[2u * p + 1u]), e = s + n - 1u;
        uint32_t x = s;
        f->st.visited += n;
        while (x <= e) {
            /* first column >= x with an open pixel in either row; voxel col - 1 feeds it too */
            uint32_t o0 = next_open(l0, ou + x, w, &f->st.skipped), o1 = next_open(l1, ou + x, w, &f->st.skipped);
            uint32_t first = (o0 < o1 ? o0 : o1) - ou, end;
            vsh_status st;
            if (first > x)
                x = first - 1u;
            if (x > e)
                break;
            /* extend while the voxel feeds an open pixel: its column or the next */
            for (end = x; end < e; ++end) {
                const uint32_t u = ou + end + 1u;
                if (!(open_at(l0, u) || open_at(l1, u) || open_at(l0, u + 1u) || open_at(l1, u + 1u)))
                    break;
            }
            st = f->span(f->ctx, k, words + (x - s), buf + x + 1u, (size_t)(end - x) + 1u);
            if (st != VSH_OK)
                return st;
            f->st.shaded += (uint64_t)(end - x) + 1u;
            x = end + 1u;
        }
        c = e + 1u;
        words += n;
    }
    return VSH_OK;
}

/* Zeroes a line's run entries in buf. */
static void clear_row(const vsh_rle_lines *l, uint32_t line, uint32_t *buf)
{
    uint32_t p = VSH_LD(&l->line_pair[line]), p_end = VSH_LD(&l->line_pair[line + 1u]), c = 0, i;
    for (; p < p_end; ++p) {
        const uint32_t s = c + VSH_LD(&l->pairs[2u * p]), n = VSH_LD(&l->pairs[2u * p + 1u]);
        for (i = 0; i < n; ++i)
            VSH_ST(&buf[s + 1u + i], 0u);
        c = s + n;
    }
}

/* A cursor over one line's runs, as sample-column intervals [s, e + 1]. */
typedef struct run_cursor {
    const uint16_t *pair, *end;
    uint32_t c;            /* column after the previous run */
    uint32_t lo, hi;       /* the current interval; lo > hi when exhausted */
} run_cursor;

static void cursor_next(run_cursor *r)
{
    if (r->pair == r->end) {
        r->lo = 1u;
        r->hi = 0u;
        return;
    }
    r->lo = r->c + VSH_LD(&r->pair[0]);
    r->c = r->lo + VSH_LD(&r->pair[1]);
    r->hi = r->c; /* e + 1 */
    r->pair += 2;
}

static void cursor_init(run_cursor *r, const vsh_rle_lines *l, uint32_t line, int present)
{
    r->c = 0;
    r->pair = r->end = l->pairs;
    if (present) {
        r->pair = l->pairs + 2u * VSH_LD(&l->line_pair[line]);
        r->end = l->pairs + 2u * VSH_LD(&l->line_pair[line + 1u]);
    }
    cursor_next(r);
}

/* Samples intermediate row `row` over the union of both lines' intervals. */
static void sample_row(rle_frame *f, uint32_t row, uint32_t ou, const corner_weights *wt, run_cursor *a,
                       run_cursor *b)
{
    const uint32_t w = f->v->inter_w, thr = f->v->ert_threshold;
    uint16_t *links = f->links + (size_t)row * w;
    uint16_t *inter = f->inter + (size_t)row * w * VSHI_INTER_CHANNELS;
    const uint32_t *ra = f->row_a, *rb = f->row_b;
    uint32_t next = 0; /* columns below this are done */
    slice_counts n = {0, 0};
    for (;;) {
        run_cursor *r;
        uint32_t lo, hi, u;
        if (a->lo <= a->hi && (b->lo > b->hi || a->lo <= b->lo))
            r = a;
        else if (b->lo <= b->hi)
            r = b;
        else
            break;
        lo = r->lo > next ? r->lo : next;
        hi = r->hi;
        cursor_next(r);
        if (lo > hi)
            continue;
        next = hi + 1u;
        for (u = next_open(links, ou + lo, w, &f->st.skipped); u <= ou + hi;
             u = next_open(links, u + 1u, w, &f->st.skipped)) {
            const uint32_t c1 = u - ou;
            uint16_t *px = inter + (size_t)u * VSHI_INTER_CHANNELS;
            sample(px, thr, wt, VSH_LD(&ra[c1]), VSH_LD(&rb[c1]), VSH_LD(&ra[c1 + 1u]), VSH_LD(&rb[c1 + 1u]), &n);
            if (VSH_LD(&px[3]) >= thr)
                VSH_ST(&links[u], (uint16_t)1u);
        }
    }
    f->st.samples += n.composited;
}

static vsh_status composite_slice(rle_frame *f, uint32_t k)
{
    const vsh_render_view *v = f->v;
    const vsh_rle_lines *l = f->lines;
    slice_place p;
    uint32_t r1, line = VSH_MUL(k, f->k_scale); /* line of row 0 */
    vsh_status st;
    vshi_slice_place(v, k, &p);
    for (r1 = 0; r1 <= v->nj; ++r1, line += f->line_step) {
        const int has_a = r1 > 0u, has_b = r1 < v->nj;
        const uint32_t line_a = line - f->line_step; /* used only when has_a */
        run_cursor ca, cb;
        uint32_t *t;
        if (has_b) {
            st = shade_row(f, line, k, f->row_b, p.ou, p.ov + r1);
            if (st != VSH_OK)
                return st;
        }
        cursor_init(&ca, l, line_a, has_a);
        cursor_init(&cb, l, line, has_b);
        sample_row(f, p.ov + r1, p.ou, &p.w, &ca, &cb);
        if (has_a)
            clear_row(l, line_a, f->row_a);
        t = f->row_a; /* row r1 becomes row r1 - 1 of the next sample row */
        f->row_a = f->row_b;
        f->row_b = t;
    }
    return VSH_OK;
}

/* Workspace: intermediate image, links, two scanline buffers; 0 on overflow. */
static size_t rle_workspace_bytes(const vsh_render_view *v, size_t *inter_bytes, size_t *link_bytes)
{
    size_t inter, links, rows;
    if ((size_t)v->inter_h > SIZE_MAX / VSHI_INTER_PIXEL_BYTES / v->inter_w)
        return 0;
    inter = (size_t)v->inter_w * v->inter_h * VSHI_INTER_PIXEL_BYTES;
    links = ((size_t)v->inter_w * v->inter_h * sizeof(uint16_t) + 3u) & ~(size_t)3u;
    rows = ((size_t)v->ni + 2u) * 2u * sizeof(uint32_t);
    if (inter > SIZE_MAX - links || inter + links > SIZE_MAX - rows)
        return 0;
    *inter_bytes = inter;
    *link_bytes = links;
    return inter + links + rows;
}

vsh_status vsh_render_rle_workspace_size(const vsh_render_view *view, size_t *bytes)
{
    size_t a, b, n;
    if (view == NULL || bytes == NULL)
        return VSH_ERR_NULL;
    if (!vshi_render_view_ok(view))
        return VSH_ERR_RANGE;
    n = rle_workspace_bytes(view, &a, &b);
    if (n == 0u)
        return VSH_ERR_OVERFLOW;
    *bytes = n;
    return VSH_OK;
}

/* The copy a view's principal axis reads, and how lines are indexed; NULL when not built. */
static const vsh_rle_lines *lines_for(const vsh_rle_volume *rle, vsh_axis axis, uint32_t *k_scale, uint32_t *step)
{
    switch (axis) {
    case VSH_AXIS_Z: /* rows y, slice z: line y + ny z */
        *k_scale = rle->ny;
        *step = 1u;
        return (rle->flags & VSH_RLE_X_RUNS) ? &rle->x_runs : NULL;
    case VSH_AXIS_Y: /* rows z, slice y: line y + ny z */
        *k_scale = 1u;
        *step = rle->ny;
        return (rle->flags & VSH_RLE_X_RUNS) ? &rle->x_runs : NULL;
    case VSH_AXIS_X: /* rows z, slice x: line x + nx z */
        *k_scale = 1u;
        *step = rle->nx;
        return (rle->flags & VSH_RLE_Y_RUNS) ? &rle->y_runs : NULL;
    }
    return NULL;
}

/* The checks a run-length volume must pass to be walked for this view. */
static int rle_ok(const vsh_render_view *v, const vsh_rle_volume *rle, const vsh_rle_lines *l)
{
    const uint32_t length = v->axis == VSH_AXIS_X ? rle->ny : rle->nx;
    const uint32_t lines = v->axis == VSH_AXIS_X ? rle->nx * rle->nz : rle->ny * rle->nz;
    return l != NULL && rle->nx == v->nx && rle->ny == v->ny && rle->nz == v->nz && l->length == length
        && l->n_lines == lines && l->line_pair != NULL && l->line_word != NULL && l->pairs != NULL
        && l->words != NULL && length == v->ni;
}

vsh_status vsh_render_rle_composite(const vsh_render_view *view, const vsh_rle_volume *rle, vsh_rle_span_fn span,
                                    void *ctx, void *workspace, size_t workspace_bytes, vsh_rle_stats *stats)
{
    size_t need, inter_bytes = 0, link_bytes = 0, i, n;
    rle_frame f;
    uint32_t k, left, k_scale = 0, step = 0;
    const vsh_rle_lines *lines;
    if (view == NULL || rle == NULL || span == NULL || workspace == NULL)
        return VSH_ERR_NULL;
    if (!vshi_render_view_ok(view) || !vshi_slice_offsets_ok(view))
        return VSH_ERR_RANGE;
    lines = lines_for(rle, view->axis, &k_scale, &step);
    if (!rle_ok(view, rle, lines))
        return VSH_ERR_RANGE;
    need = rle_workspace_bytes(view, &inter_bytes, &link_bytes);
    if (need == 0u)
        return VSH_ERR_OVERFLOW;
    if (workspace_bytes < need)
        return VSH_ERR_SIZE;
    if (!VSH_IS_ALIGNED(workspace, 4))
        return VSH_ERR_ALIGN;
    f.v = view;
    f.inter = (uint16_t *)workspace;
    f.links = (uint16_t *)(void *)((unsigned char *)workspace + inter_bytes);
    f.row_a = (uint32_t *)(void *)((unsigned char *)workspace + inter_bytes + link_bytes);
    f.row_b = f.row_a + view->ni + 2u;
    f.lines = lines;
    f.k_scale = k_scale;
    f.line_step = step;
    f.span = span;
    f.ctx = ctx;
    f.st.slices = 0;
    f.st.visited = f.st.shaded = f.st.samples = f.st.skipped = 0;
    n = (inter_bytes + link_bytes) / sizeof(uint16_t);
    for (i = 0; i < n; ++i)
        VSH_ST(&f.inter[i], (uint16_t)0); /* the image, then the links: every pixel open */
    for (i = 0; i < 2u * ((size_t)view->ni + 2u); ++i)
        VSH_ST(&f.row_a[i], 0u);
    for (k = view->k_first, left = view->nk; left > 0u; --left, k = (uint32_t)((int32_t)k + view->k_step)) {
        vsh_status st = composite_slice(&f, k);
        if (st != VSH_OK)
            return st;
        f.st.slices++;
    }
    if (stats != NULL)
        *stats = f.st;
    return VSH_OK;
}

vsh_status vsh_render_rle(const vsh_render_view *view, const vsh_rle_volume *rle, vsh_rle_span_fn span, void *ctx,
                          void *workspace, size_t workspace_bytes, uint8_t *image, size_t image_bytes,
                          vsh_rle_stats *stats)
{
    vsh_status s;
    if (view == NULL || image == NULL)
        return VSH_ERR_NULL;
    if (!vshi_render_view_ok(view))
        return VSH_ERR_RANGE;
    if (image_bytes / 3u / view->width < view->height)
        return VSH_ERR_SIZE;
    if (workspace != NULL && vshi_bytes_overlap(workspace, workspace_bytes, image, image_bytes))
        return VSH_ERR_RANGE;
    s = vsh_render_rle_composite(view, rle, span, ctx, workspace, workspace_bytes, stats);
    if (s != VSH_OK)
        return s;
    vshi_render_warp_image(view, (const uint16_t *)workspace, image);
    return VSH_OK;
}

vsh_status vsh_rle_span_shader(void *ctx, uint32_t k, const uint32_t *voxels, uint32_t *rgba, size_t n)
{
    (void)k;
    return vsh_shade((const vsh_shader *)ctx, voxels, rgba, n);
}

vsh_status vsh_rle_span_plan(void *ctx, uint32_t k, const uint32_t *voxels, uint32_t *rgba, size_t n)
{
    (void)k;
    return vsh_plan_shade((const vsh_plan *)ctx, voxels, rgba, n);
}
