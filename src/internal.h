/* internal.h - private helpers shared by the library's sources (not installed). */
#ifndef VSH_INTERNAL_H
#define VSH_INTERNAL_H

#include <stddef.h>
#include <stdint.h>

#include "volshade/material.h"
#include "volshade/options.h"
#include "vsh_port.h"

/* Compile-time check: the message is the name of the array. */
#define VSH_STATIC_ASSERT(cond, name) typedef char vsh_static_assert_##name[(cond) ? 1 : -1]

/* The kernels and encoders rely on >> of a negative value being arithmetic
 * (C99 leaves it implementation-defined); every supported compiler does it. */
VSH_STATIC_ASSERT((-1 >> 1) == -1, right_shift_of_int_must_be_arithmetic);
VSH_STATIC_ASSERT(((int64_t)-1 >> 1) == -1, right_shift_of_int64_must_be_arithmetic);
VSH_STATIC_ASSERT(sizeof(uint32_t) == 4 && (unsigned char)-1 == 255u, needs_8_bit_bytes);

/* Internal invariants: compiled out unless VSH_OPT_ASSERT=1. */
#if VSH_OPT_ASSERT
#define VSH_ASSERT(cond) ((cond) ? (void)0 : (void)(VSH_PORT_ASSERT_FAIL(__FILE__, __LINE__)))
#else
#define VSH_ASSERT(cond) ((void)0)
#endif

/* Every multiplication in a kernel source goes through VSH_MUL, and every
 * memory access of a kernel through VSH_LD / VSH_ST.  Host-only variant
 * builds compile the kernel sources again and rename each kernel with
 * VSH_VARIANT, so all variants link into one program:
 *   VSH_COUNT_MULS  VSH_MUL also counts (vsh_mul_count), suffix _counted
 *                   (volshade/mulcount.h);
 *   VSH_TRACE_MEM   VSH_LD / VSH_ST also report each access to
 *                   vsh_trace_access, suffix _traced (volshade/tracemem.h).
 * The plain build has neither: the macros are the bare operations. */
#if defined(VSH_COUNT_MULS)
extern unsigned long long vsh_mul_count;
/* The count goes through a call: two VSH_MUL in one expression are then
 * indeterminately sequenced, never two unsequenced writes of the counter. */
static inline void vshi_mul_tick(void)
{
    ++vsh_mul_count;
}
#define VSH_MUL(a, b) (vshi_mul_tick(), (a) * (b))
#define VSH_VARIANT(name) name##_counted
#else
#define VSH_MUL(a, b) ((a) * (b))
#endif

#if defined(VSH_TRACE_MEM)
void vsh_trace_access(const void *address, uint32_t bytes, uint32_t is_write);
#define VSH_LD(p) (vsh_trace_access((p), (uint32_t)sizeof *(p), 0u), *(p))
#define VSH_ST(p, v) (*(p) = (v), vsh_trace_access((p), (uint32_t)sizeof *(p), 1u))
#define VSH_VARIANT(name) name##_traced
#else
#define VSH_LD(p) (*(p))
#define VSH_ST(p, v) ((void)(*(p) = (v)))
#endif

#ifndef VSH_VARIANT
#define VSH_VARIANT(name) name
#endif

/* Kernel bodies instantiated with constant flags must be inlined, or the
 * flags would become run-time tests in the loop. */
#if defined(__GNUC__)
#define VSH_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define VSH_ALWAYS_INLINE inline
#endif

/* Pointer alignment (uintptr_t is optional in C99 but present on every
 * target we support; its absence is a compile error here, not a silent bug). */
#define VSH_IS_ALIGNED(ptr, a) ((((uintptr_t)(const void *)(ptr)) & ((uintptr_t)(a) - 1u)) == 0u)

/* Q30 product, rounded half up: (a * b + 2^29) >> 30.  Table building only. */
static inline int32_t vshi_mul_q30(int32_t a, int32_t b)
{
    return (int32_t)(((int64_t)a * (int64_t)b + ((int64_t)1 << 29)) >> 30);
}

/* 1 when the byte ranges [a, a + a_bytes) and [b, b + b_bytes) share a byte. */
static inline int vshi_bytes_overlap(const void *a, size_t a_bytes, const void *b, size_t b_bytes)
{
    const uintptr_t a0 = (uintptr_t)a, b0 = (uintptr_t)b;
    return a0 < b0 + b_bytes && b0 < a0 + a_bytes;
}

/* Checks a material array as every material-table builder must: pointers,
 * 1..256 materials, Ka and Kd at most 1.  Sets *rows (material.h). */
vsh_status vshi_check_materials(const vsh_material *materials, uint32_t n_materials, const void *out,
                                uint32_t *rows);

/* vsh_encode_gradient's arithmetic; reserve_zero 1 keeps normal code 0 for the
 * zero gradient (VSH_OPT_ZERO_CODE, encode.c), 0 codes every direction to its
 * nearest code (lights and views, light.c). */
vsh_status vshi_encode_direction(const int32_t g[3], uint32_t mag_shift, uint32_t *magnitude, uint32_t *phi,
                                 uint32_t *theta, int reserve_zero);

/* The size query of a per-material table of row_bytes a row (rows as in
 * material.h): NULL, RANGE (n 0 or above 256); *bytes written on success. */
vsh_status vshi_rows_size(uint32_t n_materials, size_t row_bytes, size_t *bytes);

/* Bytes of a material table of `rows` rows (rows already checked). */
static inline size_t vshi_material_table_bytes(uint32_t rows)
{
    return (size_t)rows * VSH_MATERIAL_ROW_WORDS * sizeof(uint32_t);
}

/* The word offset of material row `row`: row * VSH_MATERIAL_ROW_WORDS with no
 * multiplication, (row << B) + row, or row << (B + 1) with
 * VSH_OPT_MATERIAL_STRIDE_POW2 = 1. */
static inline uint32_t vshi_material_row_offset(uint32_t row)
{
#if VSH_OPT_MATERIAL_STRIDE_POW2
    return row << (VSH_OPT_NL_BITS + 1);
#else
    return (row << VSH_OPT_NL_BITS) + row;
#endif
}

#endif /* VSH_INTERNAL_H */
