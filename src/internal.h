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

/* Every multiplication in a kernel source goes through VSH_MUL.  The counted
 * build (VSH_COUNT_MULS, host only) also counts it, and renames the kernel
 * with VSH_COUNTED so both builds link into one program (mulcount.h). */
#ifdef VSH_COUNT_MULS
extern unsigned long long vsh_mul_count;
#define VSH_MUL(a, b) (vsh_mul_count++, (a) * (b))
#define VSH_COUNTED(name) name##_counted
#else
#define VSH_MUL(a, b) ((a) * (b))
#define VSH_COUNTED(name) name
#endif

/* Pointer alignment (uintptr_t is optional in C99 but present on every
 * target we support; its absence is a compile error here, not a silent bug). */
#define VSH_IS_ALIGNED(ptr, a) ((((uintptr_t)(const void *)(ptr)) & ((uintptr_t)(a) - 1u)) == 0u)

/* Q30 product, rounded half up: (a * b + 2^29) >> 30.  Table building only. */
static inline int32_t vshi_mul_q30(int32_t a, int32_t b)
{
    return (int32_t)(((int64_t)a * (int64_t)b + ((int64_t)1 << 29)) >> 30);
}

/* Checks a material array as every material-table builder must: pointers,
 * 1..256 materials, Ka and Kd at most 1.  Sets *rows (material.h). */
vsh_status vshi_check_materials(const vsh_material *materials, uint32_t n_materials, const void *out,
                                uint32_t *rows);

#endif /* VSH_INTERNAL_H */
