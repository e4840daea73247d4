/* rle_build.c - classification into the run-length volume: counting, sizing and building the runs (rle.h).
 *
 * A voxel is kept when opacity[material * 256 + magnitude] is non-zero (rle.h).
 * Each line is walked once to count and once to build; a run is a pair
 * (skip, count) of uint16, skip the transparent voxels before count kept ones.
 * Each copy stores its lines in the order that puts one slice's lines next to
 * each other for the principal axis it serves (copy_shape): x runs z after z,
 * x runs by y y after y, y runs x after x (lines of stride nx; one pass per
 * classification, never per frame).  No multiplication per voxel: line
 * starts advance by additions.
 */
#include "volshade/rle.h"
#include "internal.h"

typedef struct copy_counts {
    uint64_t pairs, kept;
} copy_counts;

static VSH_ALWAYS_INLINE int kept(const uint8_t *opacity, uint32_t rows, uint32_t word)
{
    uint32_t m = word >> 24;
    return m < rows && opacity[(m << 8) | ((word >> 16) & 0xFFu)] != 0u;
}

static int dims_ok(uint32_t nx, uint32_t ny, uint32_t nz)
{
    return nx != 0u && ny != 0u && nz != 0u && nx <= VSH_RENDER_DIM_MAX && ny <= VSH_RENDER_DIM_MAX
        && nz <= VSH_RENDER_DIM_MAX;
}

/* Runs and kept voxels of one line: n voxels, stride apart. */
static void count_line(const uint32_t *v, size_t stride, uint32_t n, const uint8_t *opacity, uint32_t rows,
                       copy_counts *c)
{
    uint32_t i;
    int prev = 0;
    for (i = 0; i < n; ++i, v += stride) {
        int k = kept(opacity, rows, *v);
        c->pairs += (uint64_t)(k && !prev);
        c->kept += (uint64_t)k;
        prev = k;
    }
}

static void count_copy(const uint32_t *voxels, uint32_t nx, uint32_t ny, uint32_t nz, int along_y,
                       const uint8_t *opacity, uint32_t rows, copy_counts *c)
{
    uint32_t a, z;
    const size_t plane = (size_t)nx * ny;
    for (z = 0; z < nz; ++z) {
        const uint32_t *p = voxels + (size_t)z * plane;
        for (a = 0; a < (along_y ? nx : ny); ++a)
            if (along_y)
                count_line(p + a, nx, ny, opacity, rows, c);
            else
                count_line(p + (size_t)a * nx, 1u, nx, opacity, rows, c);
    }
}

/* Bytes of one copy: line tables, pairs, words; 0 on overflow. */
static size_t copy_bytes(uint64_t lines, uint64_t pairs, uint64_t kept_voxels)
{
    uint64_t b = 8u * (lines + 1u) + 4u * pairs + 4u * kept_voxels;
    if (b > (uint64_t)SIZE_MAX)
        return 0;
    return (size_t)b;
}

/* The total of the copies asked for: bx bytes per x-run copy (one or two
 * orders), by for the y runs; OVERFLOW beyond size_t. */
static vsh_status sum_copies(uint32_t flags, size_t bx, size_t by, size_t *bytes)
{
    size_t total = 0;
    if (flags & VSH_RLE_X_RUNS)
        total = bx;
    if (flags & VSH_RLE_XY_RUNS) {
        if (total > SIZE_MAX - bx)
            return VSH_ERR_OVERFLOW;
        total += bx;
    }
    if (flags & VSH_RLE_Y_RUNS) {
        if (total > SIZE_MAX - by)
            return VSH_ERR_OVERFLOW;
        total += by;
    }
    *bytes = total;
    return VSH_OK;
}

static vsh_status check_args(uint32_t nx, uint32_t ny, uint32_t nz, uint32_t rows, uint32_t flags)
{
    if (!dims_ok(nx, ny, nz) || rows == 0u || rows > 256u || flags == 0u || (flags & ~VSH_RLE_ALL) != 0u)
        return VSH_ERR_RANGE;
    return VSH_OK;
}

/* Counts both copies; OVERFLOW when the kept voxels or the bytes do not fit. */
/* Counts the copies asked for (x runs once for both of their orders) and
 * their bytes; OVERFLOW when the kept voxels or the bytes do not fit. */
static vsh_status measure(const uint32_t *voxels, uint32_t nx, uint32_t ny, uint32_t nz, const uint8_t *opacity,
                          uint32_t rows, uint32_t flags, copy_counts *cx, copy_counts *cy, size_t *bytes)
{
    size_t bx = 0, by = 0;
    cx->pairs = cx->kept = cy->pairs = cy->kept = 0;
    if (flags & (VSH_RLE_X_RUNS | VSH_RLE_XY_RUNS)) {
        count_copy(voxels, nx, ny, nz, 0, opacity, rows, cx);
        bx = copy_bytes((uint64_t)ny * nz, cx->pairs, cx->kept);
        if (bx == 0u || cx->kept > 0xFFFFFFFFu)
            return VSH_ERR_OVERFLOW;
    }
    if (flags & VSH_RLE_Y_RUNS) {
        count_copy(voxels, nx, ny, nz, 1, opacity, rows, cy);
        by = copy_bytes((uint64_t)nx * nz, cy->pairs, cy->kept);
        if (by == 0u || cy->kept > 0xFFFFFFFFu)
            return VSH_ERR_OVERFLOW;
    }
    return sum_copies(flags, bx, by, bytes);
}

static vsh_status check_volume(const uint32_t *voxels, size_t voxel_count, uint32_t nx, uint32_t ny, uint32_t nz,
                               const uint8_t *opacity, uint32_t rows, uint32_t flags)
{
    vsh_status s;
    if (voxels == NULL || opacity == NULL)
        return VSH_ERR_NULL;
    s = check_args(nx, ny, nz, rows, flags);
    if (s != VSH_OK)
        return s;
    /* nx ny nz <= 2^36 fits uint64; voxel_count below it means the array is short */
    if ((uint64_t)voxel_count < (uint64_t)nx * ny * nz)
        return VSH_ERR_SIZE;
    return VSH_OK;
}

vsh_status vsh_rle_measure(const uint32_t *voxels, size_t voxel_count, uint32_t nx, uint32_t ny, uint32_t nz,
                           const uint8_t *opacity, uint32_t rows, uint32_t flags, size_t *bytes)
{
    copy_counts cx, cy;
    size_t b = 0;
    vsh_status s;
    if (bytes == NULL)
        return VSH_ERR_NULL;
    s = check_volume(voxels, voxel_count, nx, ny, nz, opacity, rows, flags);
    if (s == VSH_OK)
        s = measure(voxels, nx, ny, nz, opacity, rows, flags, &cx, &cy, &b);
    if (s == VSH_OK)
        *bytes = b;
    return s;
}

vsh_status vsh_rle_bound(uint32_t nx, uint32_t ny, uint32_t nz, uint32_t flags, size_t *bytes)
{
    uint64_t voxels = (uint64_t)nx * ny * nz;
    size_t bx = 0, by = 0;
    vsh_status s;
    if (bytes == NULL)
        return VSH_ERR_NULL;
    s = check_args(nx, ny, nz, 1u, flags);
    if (s != VSH_OK)
        return s;
    if (voxels > 0xFFFFFFFFu)
        return VSH_ERR_OVERFLOW;
    if (flags & (VSH_RLE_X_RUNS | VSH_RLE_XY_RUNS)) {
        bx = copy_bytes((uint64_t)ny * nz, (uint64_t)ny * nz * ((nx + 1u) / 2u), voxels);
        if (bx == 0u)
            return VSH_ERR_OVERFLOW;
    }
    if (flags & VSH_RLE_Y_RUNS) {
        by = copy_bytes((uint64_t)nx * nz, (uint64_t)nx * nz * ((ny + 1u) / 2u), voxels);
        if (by == 0u)
            return VSH_ERR_OVERFLOW;
    }
    return sum_copies(flags, bx, by, bytes);
}

/* Bytes of the voxel array, saturating at SIZE_MAX (for the overlap check only). */
static size_t voxel_bytes(uint32_t nx, uint32_t ny, uint32_t nz)
{
    uint64_t b = (uint64_t)nx * ny * nz * 4u;
    return b > (uint64_t)SIZE_MAX ? SIZE_MAX : (size_t)b;
}

/* Where a copy's lines come from: line (a, b) is line a n_inner + b, its
 * first voxel at voxels + a outer_step + b inner_step, its voxels voxel_step
 * apart.  The order puts the lines of one slice of the axis the copy serves
 * next to each other in memory. */
typedef struct copy_shape {
    uint32_t n_outer, n_inner, length;
    size_t outer_step, inner_step, voxel_step;
} copy_shape;

static copy_shape shape_of(uint32_t flag, uint32_t nx, uint32_t ny, uint32_t nz)
{
    const size_t plane = (size_t)nx * ny;
    copy_shape c;
    switch (flag) {
    case VSH_RLE_X_RUNS: /* line y + ny z: a slice z's lines adjacent */
        c.n_outer = nz, c.n_inner = ny, c.length = nx;
        c.outer_step = plane, c.inner_step = nx, c.voxel_step = 1u;
        break;
    case VSH_RLE_XY_RUNS: /* line z + nz y: a slice y's lines adjacent */
        c.n_outer = ny, c.n_inner = nz, c.length = nx;
        c.outer_step = nx, c.inner_step = plane, c.voxel_step = 1u;
        break;
    default: /* VSH_RLE_Y_RUNS, line z + nz x: a slice x's lines adjacent */
        c.n_outer = nx, c.n_inner = nz, c.length = ny;
        c.outer_step = 1u, c.inner_step = plane, c.voxel_step = nx;
        break;
    }
    return c;
}

/* Lays one copy out at `at` (4-byte aligned) and fills it; returns the bytes used. */
static size_t build_copy(vsh_rle_lines *out, unsigned char *at, const uint32_t *voxels, const copy_shape *sh,
                         const uint8_t *opacity, uint32_t rows, const copy_counts *c)
{
    const uint32_t n_lines = sh->n_outer * sh->n_inner;
    uint32_t *line_pair = (uint32_t *)(void *)at;
    uint32_t *line_word = line_pair + n_lines + 1u;
    uint16_t *pairs = (uint16_t *)(void *)(line_word + n_lines + 1u);
    uint32_t *words = (uint32_t *)(void *)(pairs + 2u * c->pairs);
    uint32_t line = 0, np = 0, nw = 0, a, b, i;
    const uint32_t *outer = voxels;
    for (a = 0; a < sh->n_outer; ++a, outer += sh->outer_step) {
        const uint32_t *first = outer;
        for (b = 0; b < sh->n_inner; ++b, ++line, first += sh->inner_step) {
            const uint32_t *v = first;
            uint32_t skip = 0, count = 0;
            VSH_ST(&line_pair[line], np);
            VSH_ST(&line_word[line], nw);
            for (i = 0; i < sh->length; ++i, v += sh->voxel_step) {
                uint32_t w = VSH_LD(v);
                if (kept(opacity, rows, w)) {
                    VSH_ST(&words[nw++], w);
                    ++count;
                } else if (count != 0u) {
                    VSH_ST(&pairs[2u * np], (uint16_t)skip);
                    VSH_ST(&pairs[2u * np + 1u], (uint16_t)count);
                    ++np;
                    skip = 1;
                    count = 0;
                } else {
                    ++skip;
                }
            }
            if (count != 0u) {
                VSH_ST(&pairs[2u * np], (uint16_t)skip);
                VSH_ST(&pairs[2u * np + 1u], (uint16_t)count);
                ++np;
            }
        }
    }
    VSH_ST(&line_pair[n_lines], np);
    VSH_ST(&line_word[n_lines], nw);
    VSH_ASSERT(np == c->pairs && nw == c->kept);
    out->n_lines = n_lines;
    out->length = sh->length;
    out->line_pair = line_pair;
    out->line_word = line_word;
    out->pairs = pairs;
    out->words = words;
    return copy_bytes(n_lines, c->pairs, c->kept);
}

static vsh_rle_lines empty_copy(void)
{
    vsh_rle_lines l;
    l.n_lines = l.length = 0;
    l.line_pair = l.line_word = NULL;
    l.pairs = NULL;
    l.words = NULL;
    return l;
}

vsh_status vsh_rle_build(vsh_rle_volume *rle, const uint32_t *voxels, size_t voxel_count, uint32_t nx, uint32_t ny,
                         uint32_t nz, const uint8_t *opacity, uint32_t rows, uint32_t flags, void *memory,
                         size_t bytes)
{
    copy_counts cx, cy;
    size_t need = 0, used = 0;
    vsh_rle_volume r;
    copy_shape sh;
    vsh_status s;
    if (rle == NULL || memory == NULL)
        return VSH_ERR_NULL;
    s = check_volume(voxels, voxel_count, nx, ny, nz, opacity, rows, flags);
    if (s != VSH_OK)
        return s;
    if (!VSH_IS_ALIGNED(memory, 4))
        return VSH_ERR_ALIGN;
    if (vshi_bytes_overlap(memory, bytes, voxels, voxel_bytes(nx, ny, nz))
        || vshi_bytes_overlap(memory, bytes, opacity, (size_t)rows * 256u))
        return VSH_ERR_RANGE;
    s = measure(voxels, nx, ny, nz, opacity, rows, flags, &cx, &cy, &need);
    if (s != VSH_OK)
        return s;
    if (bytes < need)
        return VSH_ERR_SIZE;
    r.nx = nx;
    r.ny = ny;
    r.nz = nz;
    r.flags = flags;
    r.x_runs = r.y_runs = r.xy_runs = empty_copy();
    if (flags & VSH_RLE_X_RUNS) {
        sh = shape_of(VSH_RLE_X_RUNS, nx, ny, nz);
        used += build_copy(&r.x_runs, (unsigned char *)memory + used, voxels, &sh, opacity, rows, &cx);
    }
    if (flags & VSH_RLE_Y_RUNS) {
        sh = shape_of(VSH_RLE_Y_RUNS, nx, ny, nz);
        used += build_copy(&r.y_runs, (unsigned char *)memory + used, voxels, &sh, opacity, rows, &cy);
    }
    if (flags & VSH_RLE_XY_RUNS) {
        sh = shape_of(VSH_RLE_XY_RUNS, nx, ny, nz);
        used += build_copy(&r.xy_runs, (unsigned char *)memory + used, voxels, &sh, opacity, rows, &cx);
    }
    r.kept = (uint32_t)((flags & VSH_RLE_Y_RUNS) ? cy.kept : cx.kept);
    r.bytes = used;
    *rle = r;
    return VSH_OK;
}
