/* kernel_lut_x86.c - the LUT kernel's SSE2 and AVX2 loops for x86-64 hosts (issue 19), same bits as kernel_lut.c's tuned loops.
 *
 * Host library only (src/host/), compiled to nothing but a typedef off x86-64;
 * AVX2 code is confined to functions with __attribute__((target("avx2"))), so
 * no global -mavx2 is needed and the SSE2 path runs on any x86-64.
 *
 * Per voxel, as tuned_kernel.h (kernel_lut.c) does it:
 *   level table attached (lut_levels): in uint16 byte offset 4 * level,
 *     0 .. 4 * 2^B, at levels[w & 0xFFFF]; masked to 0 for magnitude 0;
 *     out = the 32-bit word at byte 4 row VSH_MATERIAL_ROW_WORDS + offset
 *     of the material table, row = (w >> 24) & mask;
 *   LUT only (lut): in int16 Q1.14 N.L clamped to [-2^14, 2^14] at
 *     lut[w & 0xFFFF], widened to int32 lanes; one-sided x = raw + 2^(13-B),
 *     0 where x < 0; two-sided x = |raw| + 2^(13-B); x clamped to
 *     2^14 + 2^(13-B) (never taken for LUT entries); 0 for magnitude 0;
 *     level = x >> (14-B), 0 .. 2^B; out = materials[row * VSH_MATERIAL_ROW_WORDS
 *     + level] (material.h: 2^B + 1 words, or 2^(B + 1) padded).
 * Lanes are int32: |x| <= 2^14 + 2^13, offsets < 256 * 1024 * 4 < 2^21, so
 * nothing can overflow.
 *
 * The 16-bit tables are read by 32-bit gathers at byte 2 * code (scale 2);
 * the low half is the entry (x86 is little-endian).  Code 0xFFFF would read
 * two bytes past the table's end, so that lane reads at 2 * 0xFFFE instead
 * and takes the high half: no lane ever touches a byte outside the table.
 * SSE2 has no gather: its loop does the arithmetic 4 lanes at a time and
 * loads with pextrw (the code of each lane) / pinsrw (the entry) and four
 * scalar word loads.  Spans shorter than a step, and each span's remainder,
 * go through the tuned scalar voxel of tuned_kernel.h.
 */
#if defined(__x86_64__)

#include <immintrin.h>

#include "kernel_lut_x86.h"
#include "../tuned_kernel.h"

/* ---- scalar voxels (the remainder of a span) ---------------------------- */

static inline uint32_t levels_voxel(const uint16_t *levels, const uint32_t *materials, uint32_t mask, uint32_t w)
{
    return vshi_tuned_word_at((uint32_t)levels[w & 0xFFFFu] & vshi_gradient_mask(w), w, materials, mask);
}

static inline uint32_t lut_voxel(const vsh_q14 *lut, const uint32_t *materials, uint32_t mask, uint32_t w,
                                 int two_sided)
{
    return vshi_tuned_word(vshi_tuned_level((int32_t)lut[w & 0xFFFFu], w, two_sided), w, materials, mask);
}

static void levels_tail(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i)
        out[i] = levels_voxel(s->lut_levels, s->materials, s->material_mask, in[i]);
}

static void lut_tail(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n, int two_sided)
{
    size_t i;
    for (i = 0; i < n; ++i)
        out[i] = lut_voxel(s->lut, s->materials, s->material_mask, in[i], two_sided);
}

/* ---- SSE2: 4 lanes of arithmetic, scalar loads -------------------------- */

/* The four 16-bit entries table[code of lane k], zero-extended into 32-bit lanes. */
static inline __m128i sse2_entries(const uint16_t *table, __m128i w)
{
    __m128i v = _mm_setzero_si128();
    v = _mm_insert_epi16(v, (int16_t)table[_mm_extract_epi16(w, 0)], 0); /* the 16 bits as they are */
    v = _mm_insert_epi16(v, (int16_t)table[_mm_extract_epi16(w, 2)], 2); /* the 16 bits as they are */
    v = _mm_insert_epi16(v, (int16_t)table[_mm_extract_epi16(w, 4)], 4); /* the 16 bits as they are */
    v = _mm_insert_epi16(v, (int16_t)table[_mm_extract_epi16(w, 6)], 6); /* the 16 bits as they are */
    return v;
}

/* All ones in lanes whose magnitude code is 0 (zero gradient). */
static inline __m128i sse2_flat(__m128i w)
{
    return _mm_cmpeq_epi32(_mm_and_si128(w, _mm_set1_epi32((int)VSHI_TUNED_MAGNITUDE_MASK)), _mm_setzero_si128());
}

/* Stores the words at the four byte offsets `off` of `base`. */
static inline void sse2_store_words(uint32_t *out, const unsigned char *base, __m128i off)
{
    const uint32_t o0 = (uint32_t)_mm_cvtsi128_si32(off);
    const uint32_t o1 = (uint32_t)_mm_cvtsi128_si32(_mm_shuffle_epi32(off, 0x55));
    const uint32_t o2 = (uint32_t)_mm_cvtsi128_si32(_mm_shuffle_epi32(off, 0xAA));
    const uint32_t o3 = (uint32_t)_mm_cvtsi128_si32(_mm_shuffle_epi32(off, 0xFF));
    out[0] = *(const uint32_t *)(const void *)(base + o0);
    out[1] = *(const uint32_t *)(const void *)(base + o1);
    out[2] = *(const uint32_t *)(const void *)(base + o2);
    out[3] = *(const uint32_t *)(const void *)(base + o3);
}

/* A material row's first word, row * VSH_MATERIAL_ROW_WORDS (material.h), per
 * lane: 2^B + 1 words by a shift and an add, or 2^(B + 1) by one shift under
 * VSH_OPT_MATERIAL_STRIDE_POW2.  Also right for a row already scaled to bytes. */
static inline __m128i sse2_row_words(__m128i row)
{
#if VSH_OPT_MATERIAL_STRIDE_POW2
    return _mm_slli_epi32(row, VSH_OPT_NL_BITS + 1);
#else
    return _mm_add_epi32(_mm_slli_epi32(row, VSH_OPT_NL_BITS), row);
#endif
}

static void levels_sse2(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n)
{
    const uint16_t *levels = s->lut_levels; /* local: the stores to out cannot reload it */
    const unsigned char *base = (const unsigned char *)(const void *)s->materials;
    const __m128i code_mask = _mm_set1_epi32(0xFFFF);
    const __m128i row_mask = _mm_set1_epi32((int)(s->material_mask << 2));
    size_t i = 0;
    for (; i + 4u <= n; i += 4u) {
        const __m128i w = _mm_loadu_si128((const __m128i *)(const void *)(in + i));
        const __m128i keep = _mm_andnot_si128(sse2_flat(w), code_mask);
        const __m128i row4 = _mm_and_si128(_mm_srli_epi32(w, VSH_VOXEL_MATERIAL_SHIFT - 2), row_mask);
        const __m128i level = _mm_and_si128(sse2_entries(levels, w), keep);
        sse2_store_words(out + i, base, _mm_add_epi32(sse2_row_words(row4), level));
    }
    levels_tail(s, in + i, out + i, n - i);
}

static VSH_ALWAYS_INLINE void lut_sse2(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n, int two_sided)
{
    const unsigned char *base = (const unsigned char *)(const void *)s->materials;
    const __m128i half = _mm_set1_epi32(VSHI_TUNED_HALF_LEVEL);
    const __m128i top = _mm_set1_epi32(VSHI_TUNED_TOP);
    const __m128i row_mask = _mm_set1_epi32((int)s->material_mask);
    const uint16_t *lut = (const uint16_t *)(const void *)s->lut; /* the int16 bits, sign-extended below */
    size_t i = 0;
    for (; i + 4u <= n; i += 4u) {
        const __m128i w = _mm_loadu_si128((const __m128i *)(const void *)(in + i));
        const __m128i raw = _mm_srai_epi32(_mm_slli_epi32(sse2_entries(lut, w), 16), 16);
        __m128i drop = sse2_flat(w), x, over, row;
        if (two_sided) {
            const __m128i sign = _mm_srai_epi32(raw, 31);
            x = _mm_add_epi32(_mm_sub_epi32(_mm_xor_si128(raw, sign), sign), half);
        } else {
            x = _mm_add_epi32(raw, half);
            drop = _mm_or_si128(drop, _mm_srai_epi32(x, 31));
        }
        over = _mm_cmpgt_epi32(x, top);
        x = _mm_or_si128(_mm_and_si128(over, top), _mm_andnot_si128(over, x));
        x = _mm_srli_epi32(_mm_andnot_si128(drop, x), VSHI_TUNED_LEVEL_SHIFT);
        row = _mm_and_si128(_mm_srli_epi32(w, VSH_VOXEL_MATERIAL_SHIFT), row_mask);
        /* word index row * (2^B + 1) + level, as a byte offset */
        sse2_store_words(out + i, base,
                         _mm_slli_epi32(_mm_add_epi32(sse2_row_words(row), x), 2));
    }
    lut_tail(s, in + i, out + i, n - i, two_sided);
}

void vshi_kernel_lut_sse2(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n)
{
    if (s->lut_levels != NULL)
        levels_sse2(s, in, out, n);
    else if (s->sides == VSH_TWO_SIDED)
        lut_sse2(s, in, out, n, 1);
    else
        lut_sse2(s, in, out, n, 0);
}

/* ---- AVX2: 8 lanes, both loads gathered --------------------------------- */

#define VSHI_AVX2 __attribute__((target("avx2")))

/* avx2_clean: each AVX2 loop ends with vzeroupper itself.  GCC 12 leaves it
 * out before a tail call (levels_avx2's jump to levels_tail), and dirty upper
 * halves make every later legacy-SSE instruction of the program (the SSE2
 * loop, the floor, libm) slow: measured 3-4x on lut_sse2 in the same run. */

/* The 32 bits at byte 2 * code' of `table`, code' = code except 0xFFFF ->
 * 0xFFFE; `last` gets all ones in the lanes where code was 0xFFFF (their
 * entry is the high half). */
static VSHI_AVX2 VSH_ALWAYS_INLINE __m256i avx2_pairs(const uint16_t *table, __m256i w, __m256i *last)
{
    const __m256i code_mask = _mm256_set1_epi32(0xFFFF);
    const __m256i code = _mm256_and_si256(w, code_mask);
    *last = _mm256_cmpeq_epi32(code, code_mask);
    return _mm256_i32gather_epi32((const int *)(const void *)table, _mm256_add_epi32(code, *last), 2);
}

static VSHI_AVX2 VSH_ALWAYS_INLINE __m256i avx2_flat(__m256i w)
{
    return _mm256_cmpeq_epi32(_mm256_and_si256(w, _mm256_set1_epi32((int)VSHI_TUNED_MAGNITUDE_MASK)),
                              _mm256_setzero_si256());
}

static VSHI_AVX2 VSH_ALWAYS_INLINE __m256i avx2_row_words(__m256i row)
{
#if VSH_OPT_MATERIAL_STRIDE_POW2
    return _mm256_slli_epi32(row, VSH_OPT_NL_BITS + 1);
#else
    return _mm256_add_epi32(_mm256_slli_epi32(row, VSH_OPT_NL_BITS), row);
#endif
}

static VSHI_AVX2 void levels_avx2(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n)
{
    const uint16_t *levels = s->lut_levels;
    const int *base = (const int *)(const void *)s->materials;
    const __m256i code_mask = _mm256_set1_epi32(0xFFFF);
    const __m256i sixteen = _mm256_set1_epi32(16);
    const __m256i row_mask = _mm256_set1_epi32((int)(s->material_mask << 2));
    size_t i = 0;
    for (; i + 8u <= n; i += 8u) {
        const __m256i w = _mm256_loadu_si256((const __m256i *)(const void *)(in + i));
        __m256i last;
        const __m256i pairs = avx2_pairs(levels, w, &last);
        const __m256i keep = _mm256_andnot_si256(avx2_flat(w), code_mask);
        const __m256i level = _mm256_and_si256(_mm256_srlv_epi32(pairs, _mm256_and_si256(last, sixteen)), keep);
        const __m256i row4 = _mm256_and_si256(_mm256_srli_epi32(w, VSH_VOXEL_MATERIAL_SHIFT - 2), row_mask);
        const __m256i off = _mm256_add_epi32(avx2_row_words(row4), level);
        _mm256_storeu_si256((__m256i *)(void *)(out + i), _mm256_i32gather_epi32(base, off, 1));
    }
    _mm256_zeroupper(); /* see avx2_clean */
    levels_tail(s, in + i, out + i, n - i);
}

static VSHI_AVX2 VSH_ALWAYS_INLINE void lut_avx2(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n,
                                                  int two_sided)
{
    const int *base = (const int *)(const void *)s->materials;
    const __m256i sixteen = _mm256_set1_epi32(16);
    const __m256i half = _mm256_set1_epi32(VSHI_TUNED_HALF_LEVEL);
    const __m256i top = _mm256_set1_epi32(VSHI_TUNED_TOP);
    const __m256i row_mask = _mm256_set1_epi32((int)s->material_mask);
    const uint16_t *lut = (const uint16_t *)(const void *)s->lut;
    size_t i = 0;
    for (; i + 8u <= n; i += 8u) {
        const __m256i w = _mm256_loadu_si256((const __m256i *)(const void *)(in + i));
        __m256i last, drop = avx2_flat(w), x, row;
        const __m256i pairs = avx2_pairs(lut, w, &last);
        /* the entry to the top half (already there for code 0xFFFF), then sign-extended */
        const __m256i raw = _mm256_srai_epi32(_mm256_sllv_epi32(pairs, _mm256_andnot_si256(last, sixteen)), 16);
        if (two_sided) {
            x = _mm256_add_epi32(_mm256_abs_epi32(raw), half);
        } else {
            x = _mm256_add_epi32(raw, half);
            drop = _mm256_or_si256(drop, _mm256_srai_epi32(x, 31));
        }
        x = _mm256_srli_epi32(_mm256_andnot_si256(drop, _mm256_min_epi32(x, top)), VSHI_TUNED_LEVEL_SHIFT);
        row = _mm256_and_si256(_mm256_srli_epi32(w, VSH_VOXEL_MATERIAL_SHIFT), row_mask);
        x = _mm256_add_epi32(avx2_row_words(row), x);
        _mm256_storeu_si256((__m256i *)(void *)(out + i), _mm256_i32gather_epi32(base, x, 4));
    }
    _mm256_zeroupper(); /* see avx2_clean */
    lut_tail(s, in + i, out + i, n - i, two_sided);
}

static VSHI_AVX2 void lut_avx2_one(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n)
{
    lut_avx2(s, in, out, n, 0);
}

static VSHI_AVX2 void lut_avx2_two(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n)
{
    lut_avx2(s, in, out, n, 1);
}

void vshi_kernel_lut_avx2(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n)
{
    if (s->lut_levels != NULL)
        levels_avx2(s, in, out, n);
    else if (s->sides == VSH_TWO_SIDED)
        lut_avx2_two(s, in, out, n);
    else
        lut_avx2_one(s, in, out, n);
}

/* ---- the pick ----------------------------------------------------------- */

int vshi_lut_x86_has_avx2(void)
{
    return __builtin_cpu_supports("avx2") ? 1 : 0;
}

/* What measured fastest of the SIMD loops (make bench, docs/per-voxel-limits.md
 * section 4): SSE2, with or without the level table.  The AVX2 loop beats the
 * scalar LUT loop too, but not SSE2 (Zen 4's vpgatherdd costs more than the
 * scalar loads it replaces), so it is not picked even when the CPU has it.
 * vsh_kernel_lut calls this only without a level table: with one, the portable
 * tuned loop of kernel_lut.c (no zero-gradient mask under VSH_OPT_ZERO_CODE,
 * one load each) is faster than either SIMD loop. */
void vshi_kernel_lut_x86(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n)
{
    vshi_kernel_lut_sse2(s, in, out, n);
}

#else
/* Not x86-64: nothing here (ISO C wants a declaration in every file). */
typedef int vshi_kernel_lut_x86_unused;
#endif
