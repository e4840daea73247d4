/* tables.c - table entries E(k, d) and the run-time builder for every layout. */
#include "volshade/tables.h"
#include "internal.h"

vsh_q14 vsh_table_entry(int32_t k, int32_t d)
{
    /* cos(k pi/256) = vsh_cos_q30(2k); reduce first so 2k cannot overflow. */
    int32_t c = vsh_cos_q30((int32_t)(((uint32_t)k & 511u) << 1));
    int32_t h = vsh_cos_q30((int32_t)(((uint32_t)d & 255u) << 1));
    int32_t h2 = vshi_mul_q30(h, h); /* cos^2(d pi/256), Q30, in [0, 2^30] */
    int64_t prod = (int64_t)c * (int64_t)h2; /* Q60, |prod| <= 2^60 */
    /* to Q14, rounded half away from zero so E(256 - k, d) = -E(k, d) exactly */
    if (prod >= 0)
        return (vsh_q14)((prod + ((int64_t)1 << 45)) >> 46);
    return (vsh_q14)(-((-prod + ((int64_t)1 << 45)) >> 46));
}

/* 0 for an unknown layout */
static size_t layout_bytes(vsh_layout layout)
{
    switch (layout) {
    case VSH_LAYOUT_PAPER768: return VSH_PAPER768_BYTES;
    case VSH_LAYOUT_PAPER128: return VSH_PAPER128_BYTES;
    case VSH_LAYOUT_QUARTER: return VSH_QUARTER_BYTES;
    }
    return 0;
}

vsh_status vsh_tables_size(vsh_layout layout, size_t *bytes)
{
    size_t n = layout_bytes(layout);
    if (bytes == NULL)
        return VSH_ERR_NULL;
    if (n == 0u)
        return VSH_ERR_LAYOUT;
    *bytes = n;
    return VSH_OK;
}

const char *vsh_layout_name(vsh_layout layout)
{
    switch (layout) {
    case VSH_LAYOUT_PAPER768: return "paper768";
    case VSH_LAYOUT_PAPER128: return "paper128";
    case VSH_LAYOUT_QUARTER: return "quarter";
    }
    return NULL;
}

static void fill_rows(vsh_q14 *out, int32_t k_first, uint32_t rows, uint32_t cols, int32_t d_shift)
{
    uint32_t r, c;
    for (r = 0; r < rows; ++r)
        for (c = 0; c < cols; ++c)
            *out++ = vsh_table_entry(k_first + (int32_t)r, (int32_t)c + d_shift);
}

vsh_status vsh_tables_build(vsh_layout layout, vsh_q14 *buf, size_t bytes)
{
    size_t need = layout_bytes(layout);
    if (buf == NULL)
        return VSH_ERR_NULL;
    if (need == 0)
        return VSH_ERR_LAYOUT;
    if (bytes < need)
        return VSH_ERR_SIZE;
    if (!VSH_IS_ALIGNED(buf, 2))
        return VSH_ERR_ALIGN;

    switch (layout) {
    case VSH_LAYOUT_PAPER768:
        /* F rows then G rows; row r stands for k = r - 256 */
        fill_rows(buf, -256, VSH_PAPER768_ROWS, VSH_PAPER768_COLS, 0);
        fill_rows(buf + VSH_PAPER768_ROWS * VSH_PAPER768_COLS, -256, VSH_PAPER768_ROWS, VSH_PAPER768_COLS, 128);
        break;
    case VSH_LAYOUT_PAPER128:
        fill_rows(buf, 0, VSH_PAPER128_ROWS, VSH_PAPER128_COLS, 0);
        break;
    case VSH_LAYOUT_QUARTER:
        fill_rows(buf, 0, VSH_QUARTER_ROWS, VSH_QUARTER_COLS, 0);
        break;
    }
    return VSH_OK;
}
