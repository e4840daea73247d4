/* render_rle.c - shear-warp over the run-length volume: skips transparent runs and terminated pixels (rle.h).
 *
 * Per slice k, front to back, placed as render_composite.c places it (same
 * offsets, same corner weights):
 *
 *   gather    every row's kept voxels that feed an intermediate pixel still
 *             open before the slice (rows ov + r and ov + r + 1, columns
 *             ou + c and ou + c + 1), with where each stretch goes;
 *   shade     them in one call of the span function (one call per slice:
 *             the call's cost is not paid per stretch), the colours written
 *             right after the n voxels gathered, so the call reads and
 *             writes 8 n bytes from the gather buffer's start (what a
 *             cache-placement rule for the stream must cover);
 *   then per sample row r1 = 0 .. nj:
 *   scatter   row r1's colours into its scanline buffer;
 *   sample    the union of the sample columns that the gathered stretches
 *             of rows r1 - 1 and r1 reach, the open pixels only, with
 *             render_sample.h's separable arithmetic (the same sums, so the
 *             same bits as the full-slice compositor's sample): a column's
 *             vertical sums are formed once for the two samples that read
 *             it.  Every other sample reads four zero words, so its qs is 0
 *             and it changes nothing: a sample row whose two rows gathered
 *             nothing costs no walk at all;
 *   clear     what row r1 - 1's stretches wrote, so the buffer is zero
 *             again wherever the next row has no colour (a dropped voxel
 *             reads 0, as its alpha would be).  A kept voxel left unshaded
 *             is never read: the pixels it feeds were terminated before the
 *             slice, and a sample is taken only at an open pixel.
 *
 * Scanline buffers hold column c at index c + 1, with a zero word at each end
 * for the missing neighbours.  Open pixels are found through a uint16 link per
 * intermediate pixel: 0 while the pixel is open, else a distance to jump
 * (at least 1, at most inter_w); every search compresses the path it took, so
 * a terminated run of pixels costs about one jump per visit.  Runs and links
 * are walked in lockstep: the gather keeps the first open pixel found, and
 * passes every run that ends before it without a search and without reading
 * its voxels; the sampling does the same over the stretches' intervals.
 * Each line's runs are read once per slice, by the gather.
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
    uint32_t *gather;   /* the slice's voxels to shade (n_gather words), then at once their colours */
    uint32_t *segs;     /* where they go: (buffer index << 16) | words, row after row */
    uint32_t *row_seg;  /* nj + 1: each row's first segment */
    row_weights *weights; /* this slice's fj a9(a) and (256 - fj) a9(a) */
    uint32_t n_gather, n_segs;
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

/* The first pixel column (slice coordinates, u - ou) at or after x that is
 * open in either of the two link rows: ni + 1 or more when there is none
 * before the rows end (ou + ni < inter_w). */
static VSH_ALWAYS_INLINE uint32_t first_open_col(uint16_t *l0, uint16_t *l1, uint32_t ou, uint32_t x, uint32_t w,
                                                 uint64_t *skipped)
{
    const uint32_t o0 = next_open(l0, ou + x, w, skipped), o1 = next_open(l1, ou + x, w, skipped);
    return (o0 < o1 ? o0 : o1) - ou;
}

/* Gathers the kept voxels of one line that feed an open pixel, and where
 * they go in the row's scanline buffer (one segment per stretch).
 *
 * Lockstep with the links: voxel x feeds pixel columns x and x + 1 of rows
 * row0 and row0 + 1, whose open/terminated state does not change while a
 * slice is gathered.  `o` is the first open column at or after the last
 * search, with none open in between, so a run that ends before o - 1 is
 * passed by arithmetic alone (no search, no voxel read), and a search starts
 * again only once the walk is past o.  Visited counts the voxels looked at
 * one by one: those gathered and the one that ends each stretch. */
static void gather_row(rle_frame *f, uint32_t line, uint32_t ou, uint32_t row0)
{
    const vsh_rle_lines *l = f->lines;
    const uint32_t w = f->v->inter_w;
    uint16_t *l0 = f->links + (size_t)row0 * w, *l1 = l0 + w;
    uint32_t p = VSH_LD(&l->line_pair[line]), p_end = VSH_LD(&l->line_pair[line + 1u]);
    const uint32_t *words = l->words + VSH_LD(&l->line_word[line]);
    uint32_t *gather = f->gather + f->n_gather, *segs = f->segs + f->n_segs; /* locals: no reload after a store */
    uint32_t c = 0, o = 0, i;
    uint64_t visited = 0;
    for (; p < p_end; ++p) {
        const uint32_t s = c + VSH_LD(&l->pairs[2u * p]), n = VSH_LD(&l->pairs[2u * p + 1u]), e = s + n - 1u;
        uint32_t x = s;
        while (x <= e) {
            uint32_t end;
            int next_col_open;
            if (o <= x) /* o is stale (or not yet searched): search from x */
                o = first_open_col(l0, l1, ou, x, w, &f->st.skipped);
            if (o > x + 1u)
                x = o - 1u; /* voxels before o - 1 feed terminated pixels only */
            if (x > e)
                break;
            /* extend while the next voxel feeds an open pixel: column end + 1 or end + 2
             * (column end + 1's state is carried from the step before) */
            next_col_open = open_at(l0, ou + x + 1u) || open_at(l1, ou + x + 1u);
            for (end = x; end < e; ++end) {
                const uint32_t u = ou + end + 2u;
                const int far_open = open_at(l0, u) || open_at(l1, u);
                if (!(next_col_open || far_open))
                    break;
                next_col_open = far_open;
            }
            for (i = x; i <= end; ++i)
                VSH_ST(gather++, VSH_LD(&words[i - s]));
            VSH_ST(segs++, (x + 1u) << 16 | (end - x + 1u));
            visited += end - x + 1u + (end < e ? 1u : 0u);
            /* voxel end + 1 feeds no open pixel: columns end + 1 and end + 2 are terminated */
            x = end + 2u;
        }
        c = e + 1u;
        words += n;
    }
    f->n_gather = (uint32_t)(gather - f->gather);
    f->n_segs = (uint32_t)(segs - f->segs);
    f->st.visited += visited;
}

/* Copies row r's shaded colours into its scanline buffer; from: the index in
 * the gather buffer of its first colour (the colours start at n_gather). */
static uint32_t scatter_row(const rle_frame *f, uint32_t r, uint32_t *buf, uint32_t from)
{
    uint32_t i, j, first = VSH_LD(&f->row_seg[r]), last = VSH_LD(&f->row_seg[r + 1u]);
    for (i = first; i < last; ++i) {
        const uint32_t sg = VSH_LD(&f->segs[i]), at = sg >> 16, len = sg & 0xFFFFu;
        for (j = 0; j < len; ++j)
            VSH_ST(&buf[at + j], VSH_LD(&f->gather[from + j]));
        from += len;
    }
    return from;
}

/* Zeroes what row r's segments wrote into buf, so the cost is the voxels
 * shaded, not the voxels kept. */
static void clear_row(const rle_frame *f, uint32_t r, uint32_t *buf)
{
    uint32_t i, j, first = VSH_LD(&f->row_seg[r]), last = VSH_LD(&f->row_seg[r + 1u]);
    for (i = first; i < last; ++i) {
        const uint32_t sg = VSH_LD(&f->segs[i]), at = sg >> 16, len = sg & 0xFFFFu;
        for (j = 0; j < len; ++j)
            VSH_ST(&buf[at + j], 0u);
    }
}

/* A cursor over one row's gathered stretches, as the sample columns they
 * reach.  The stretch of voxels x .. end sits at buffer indices x + 1 ..
 * end + 1, and sample c1 reads indices c1 and c1 + 1, so it reaches sample
 * columns [x, end + 1] = [at - 1, at + len - 1]. */
typedef struct seg_cursor {
    const uint32_t *seg, *end;
    uint32_t lo, hi;       /* the current interval; lo > hi when exhausted */
} seg_cursor;

static void cursor_next(seg_cursor *r)
{
    uint32_t sg, at;
    if (r->seg == r->end) {
        r->lo = 1u;
        r->hi = 0u;
        return;
    }
    sg = VSH_LD(r->seg);
    at = sg >> 16;
    r->lo = at - 1u;
    r->hi = at + (sg & 0xFFFFu) - 1u;
    r->seg++;
}

/* Row r's stretches (none when !present). */
static void cursor_init(seg_cursor *r, const rle_frame *f, uint32_t row, int present)
{
    r->seg = r->end = f->segs;
    if (present) {
        r->seg = f->segs + VSH_LD(&f->row_seg[row]);
        r->end = f->segs + VSH_LD(&f->row_seg[row + 1u]);
    }
    cursor_next(r);
}

/* Samples intermediate row `row` over the union of both rows' stretch intervals,
 * with render_sample.h's separable arithmetic: a buffer column's vertical
 * sums are formed once and kept for the next sample when it is the next
 * pixel (sample c1 reads columns c1 and c1 + 1 of the buffers). */
static void sample_row(rle_frame *f, uint32_t row, uint32_t ou, uint32_t fi, seg_cursor *a, seg_cursor *b)
{
    const uint32_t w = f->v->inter_w, thr = f->v->ert_threshold;
    uint16_t *links = f->links + (size_t)row * w;
    uint16_t *inter = f->inter + (size_t)row * w * VSHI_INTER_CHANNELS;
    const uint32_t *ra = f->row_a, *rb = f->row_b;
    uint32_t next = 0; /* columns below this are done */
    uint32_t open = 0;
    uint32_t right_col = 0xFFFFFFFFu; /* the buffer column `right` holds (none yet) */
    uint64_t composited = 0;
    column_sums left = {0, 0, 0, 0}, right = {0, 0, 0, 0};
    for (;;) {
        seg_cursor *r;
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
        /* lockstep: `open` is the first open pixel at or after the last search,
         * none open in between; an interval that ends before it is passed
         * without a search */
        if (open < ou + lo || open == 0u) /* 0: not searched yet (or pixel 0, found again at once) */
            open = next_open(links, ou + lo, w, &f->st.skipped);
        for (u = open; u <= ou + hi; u = next_open(links, u + 1u, w, &f->st.skipped)) {
            const uint32_t c1 = u - ou;
            uint16_t *px = inter + (size_t)u * VSHI_INTER_CHANNELS;
            /* an open pixel has A below the threshold (links, and thresholds >= 1) */
            if (right_col == c1)
                left = right;
            else
                column_sums_of(f->weights, VSH_LD(&ra[c1]), VSH_LD(&rb[c1]), &left);
            column_sums_of(f->weights, VSH_LD(&ra[c1 + 1u]), VSH_LD(&rb[c1 + 1u]), &right);
            right_col = c1 + 1u;
            composited += sample_columns(px, fi, &left, &right);
            if (VSH_LD(&px[3]) >= thr)
                VSH_ST(&links[u], (uint16_t)1u);
        }
        open = u;
    }
    f->st.samples += composited;
}

/* The lines of a slice are apart in memory (ny or nx lines for the y and x
 * axes), so the gather's first read of each misses the cache on a host.  A
 * hint fetches the runs RLE_AHEAD lines ahead; it changes no result, and is
 * compiled only where GCC has a prefetch to emit (not for MIPS I). */
#define RLE_AHEAD 2u
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__) || defined(__aarch64__))
static VSH_ALWAYS_INLINE void prefetch_line(const vsh_rle_lines *l, uint32_t line)
{
    __builtin_prefetch(&l->words[l->line_word[line]]);
    __builtin_prefetch(&l->pairs[2u * l->line_pair[line]]);
}
#else
static VSH_ALWAYS_INLINE void prefetch_line(const vsh_rle_lines *l, uint32_t line)
{
    (void)l;
    (void)line;
}
#endif

static vsh_status composite_slice(rle_frame *f, uint32_t k)
{
    const vsh_render_view *v = f->v;
    const vsh_rle_lines *l = f->lines;
    slice_place p;
    uint32_t r1, line = VSH_MUL(k, f->k_scale), from; /* line: row 0's, then each row's */
    vsh_status st;
    vshi_slice_place(v, k, &p);
    vshi_row_weights(p.fj, f->weights);
    /* what the slice needs shaded, by the pixels open before it: a voxel whose
     * four pixels are all terminated now stays unread by every sample */
    f->n_gather = f->n_segs = 0;
    for (r1 = 0; r1 < v->nj; ++r1, line += f->line_step) {
        VSH_ST(&f->row_seg[r1], f->n_segs);
        if (r1 + RLE_AHEAD < v->nj)
            prefetch_line(l, line + RLE_AHEAD * f->line_step);
        gather_row(f, line, p.ou, p.ov + r1);
    }
    VSH_ST(&f->row_seg[v->nj], f->n_segs);
    /* the colours follow the voxels directly, so a slice's shading touches
     * 8 n_gather bytes from f->gather, not ni nj words and then n_gather more */
    from = f->n_gather;
    if (f->n_gather != 0u) { /* one call shades the whole slice */
        st = f->span(f->ctx, k, f->gather, f->gather + f->n_gather, f->n_gather);
        if (st != VSH_OK)
            return st;
        f->st.shaded += f->n_gather;
    }
    for (r1 = 0; r1 <= v->nj; ++r1) {
        const int has_a = r1 > 0u, has_b = r1 < v->nj;
        seg_cursor ca, cb;
        uint32_t *t;
        if (has_b)
            from = scatter_row(f, r1, f->row_b, from);
        cursor_init(&ca, f, r1 - 1u, has_a);
        cursor_init(&cb, f, r1, has_b);
        sample_row(f, p.ov + r1, p.ou, p.fi, &ca, &cb);
        if (has_a)
            clear_row(f, r1 - 1u, f->row_a);
        t = f->row_a; /* row r1 becomes row r1 - 1 of the next sample row */
        f->row_a = f->row_b;
        f->row_b = t;
    }
    return VSH_OK;
}

/* Workspace: intermediate image, links, the row-weight tables, two scanline
 * buffers, the slice's gathered voxels and colours (2 ni nj words: the worst
 * case, every voxel gathered; a slice's colours start right after its
 * n_gather voxels), and its segments; 0 on overflow. */
static size_t rle_workspace_bytes(const vsh_render_view *v, size_t *inter_bytes, size_t *link_bytes)
{
    size_t inter, links, rows, slice;
    if ((size_t)v->inter_h > SIZE_MAX / VSHI_INTER_PIXEL_BYTES / v->inter_w)
        return 0;
    inter = (size_t)v->inter_w * v->inter_h * VSHI_INTER_PIXEL_BYTES;
    links = ((size_t)v->inter_w * v->inter_h * sizeof(uint16_t) + 3u) & ~(size_t)3u;
    rows = sizeof(row_weights) + ((size_t)v->ni + 2u) * 2u * sizeof(uint32_t)
        + ((size_t)v->nj + 1u) * sizeof(uint32_t);
    /* gathered words and colours (at most ni nj each), segments (at most (ni + 1) / 2 a row) */
    if ((size_t)v->nj > SIZE_MAX / 12u / v->ni)
        return 0;
    slice = (size_t)v->ni * v->nj * 2u * sizeof(uint32_t) + (((size_t)v->ni + 1u) / 2u) * v->nj * sizeof(uint32_t);
    if (inter > SIZE_MAX - links || inter + links > SIZE_MAX - rows || inter + links + rows > SIZE_MAX - slice)
        return 0;
    *inter_bytes = inter;
    *link_bytes = links;
    return inter + links + rows + slice;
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

/* The copy a render along `axis` reads from the copies `built` (rle.h). */
vsh_status vsh_rle_copy_for_axis(vsh_axis axis, uint32_t built, uint32_t *copy)
{
    uint32_t c;
    if (copy == NULL)
        return VSH_ERR_NULL;
    if (built == 0u || (built & ~VSH_RLE_ALL) != 0u)
        return VSH_ERR_RANGE;
    switch (axis) {
    case VSH_AXIS_X:
        c = VSH_RLE_Y_RUNS;
        break;
    case VSH_AXIS_Y: /* x runs by y stream (a slice's lines adjacent); x runs give the same bits */
        c = (built & VSH_RLE_XY_RUNS) ? VSH_RLE_XY_RUNS : VSH_RLE_X_RUNS;
        break;
    case VSH_AXIS_Z:
        c = VSH_RLE_X_RUNS;
        break;
    default:
        return VSH_ERR_RANGE;
    }
    if ((built & c) == 0u)
        return VSH_ERR_RANGE;
    *copy = c;
    return VSH_OK;
}

/* The lines of the copy vsh_rle_copy_for_axis picks, how a slice index k scales to its first
   line and the step between a slice's rows; NULL when no built copy serves the axis. */
static const vsh_rle_lines *lines_for(const vsh_rle_volume *rle, vsh_axis axis, uint32_t *k_scale, uint32_t *step)
{
    uint32_t copy = 0;
    if (vsh_rle_copy_for_axis(axis, rle->flags, &copy) != VSH_OK)
        return NULL;
    switch (copy) {
    case VSH_RLE_Y_RUNS: /* axis x: rows z, slice x: line z + nz x */
        *k_scale = rle->nz;
        *step = 1u;
        return &rle->y_runs;
    case VSH_RLE_XY_RUNS: /* axis y: rows z, slice y: line z + nz y, a slice's lines adjacent */
        *k_scale = rle->nz;
        *step = 1u;
        return &rle->xy_runs;
    default: /* x runs, line y + ny z: axis z (rows y, slice z) or y (rows z, slice y, ny apart) */
        if (axis == VSH_AXIS_Z) {
            *k_scale = rle->ny;
            *step = 1u;
        } else {
            *k_scale = 1u;
            *step = rle->ny;
        }
        return &rle->x_runs;
    }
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
    vsh_status st_ws;
    if (view == NULL || rle == NULL || span == NULL || workspace == NULL)
        return VSH_ERR_NULL;
    if (!vshi_render_view_ok(view) || !vshi_slice_offsets_ok(view))
        return VSH_ERR_RANGE;
    lines = lines_for(rle, view->axis, &k_scale, &step);
    if (!rle_ok(view, rle, lines))
        return VSH_ERR_RANGE;
    need = rle_workspace_bytes(view, &inter_bytes, &link_bytes);
    st_ws = vshi_workspace_check(need, workspace, workspace_bytes);
    if (st_ws != VSH_OK)
        return st_ws;
    f.v = view;
    f.inter = (uint16_t *)workspace;
    f.links = (uint16_t *)(void *)((unsigned char *)workspace + inter_bytes);
    f.weights = (row_weights *)(void *)((unsigned char *)workspace + inter_bytes + link_bytes);
    f.row_a = (uint32_t *)(void *)(f.weights + 1);
    f.row_b = f.row_a + view->ni + 2u;
    f.row_seg = f.row_b + view->ni + 2u;
    f.gather = f.row_seg + view->nj + 1u;
    f.segs = f.gather + 2u * (size_t)view->ni * view->nj;
    f.n_gather = f.n_segs = 0;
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
    vsh_status s = vshi_render_image_check(view, workspace, workspace_bytes, image, image_bytes);
    if (s != VSH_OK)
        return s;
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
