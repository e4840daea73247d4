/* kernel_lut_x86.h - the LUT kernel's x86-64 SIMD loops (SSE2, AVX2) and their run-time pick; host library only, not installed.
 *
 * Each function computes exactly what vsh_kernel_lut (kernel_lut.c, tuned)
 * computes, with the same bits: with a level table attached, per voxel the
 * level table's byte offset masked by the zero-gradient rule, then the word
 * at that offset of the voxel's material row; without one, the LUT's Q1.14
 * N.L, the tuned tail (sides, zero gradient, clamp, rounding) and the word.
 * They expect a shader initialised for VSH_KERNEL_LUT with its light set
 * (no checks, like vsh_kernel_lut).  Defined on x86-64 only.
 *
 *   vshi_kernel_lut_sse2   4 voxels per step: the index arithmetic in SSE2,
 *                          the two table loads scalar (SSE2 has no gather)
 *   vshi_kernel_lut_avx2   8 voxels per step: the arithmetic in AVX2 and both
 *                          loads as _mm256_i32gather_epi32; only on a CPU with
 *                          AVX2 (vshi_lut_x86_has_avx2)
 *   vshi_kernel_lut_x86    the pick, by what measured fastest: the SSE2 loop
 *                          on every x86-64 (AVX2 measured slower than SSE2 on
 *                          Zen 4 with and without the level table).
 *                          vsh_kernel_lut calls it only when no level table
 *                          is attached: with one, kernel_lut.c's portable
 *                          tuned loop measured faster than both SIMD loops.
 */
#ifndef VSH_KERNEL_LUT_X86_H
#define VSH_KERNEL_LUT_X86_H

#include <stddef.h>
#include <stdint.h>

#include "volshade/shade.h"

#ifdef __cplusplus
extern "C" {
#endif

#if defined(__x86_64__)
#define VSHI_HAVE_LUT_X86 1
/* 1 when the CPU running this has AVX2 (__builtin_cpu_supports). */
int vshi_lut_x86_has_avx2(void);
void vshi_kernel_lut_sse2(const vsh_shader *shader, const uint32_t *voxels, uint32_t *rgba, size_t n);
void vshi_kernel_lut_avx2(const vsh_shader *shader, const uint32_t *voxels, uint32_t *rgba, size_t n);
void vshi_kernel_lut_x86(const vsh_shader *shader, const uint32_t *voxels, uint32_t *rgba, size_t n);
#endif

#ifdef __cplusplus
}
#endif

#endif /* VSH_KERNEL_LUT_X86_H */
