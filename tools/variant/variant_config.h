/* variant_config.h - one variant configuration's compile-time constants, entry type and symbol prefix. */
#ifndef VSHV_VARIANT_CONFIG_H
#define VSHV_VARIANT_CONFIG_H

#include "variant.h"
#include "volshade/options.h"

#if !defined(VSHV_ANGLE_BITS) || !defined(VSHV_ENTRY_BITS)
#error "build the variant with -DVSHV_ANGLE_BITS=6..10 -DVSHV_ENTRY_BITS=8|16 (tools/variant/variant.mk)"
#endif
#if VSHV_ANGLE_BITS < 6 || VSHV_ANGLE_BITS > 10
#error "VSHV_ANGLE_BITS must be 6..10: the voxel word holds 2A angle bits and 24 - 2A >= 4 magnitude bits"
#endif
#if VSHV_ENTRY_BITS != 8 && VSHV_ENTRY_BITS != 16
#error "VSHV_ENTRY_BITS must be 8 (Q1.6 entries) or 16 (Q1.14 entries)"
#endif

#define VSHV_A VSHV_ANGLE_BITS
#define VSHV_N (1u << VSHV_A)            /* codes per angle */
#define VSHV_HALF (VSHV_N >> 1)          /* pi/2 in phi steps, pi in theta steps */
#define VSHV_CODE_MASK (VSHV_N - 1u)
#define VSHV_MAG_BITS (24u - 2u * VSHV_A)
#define VSHV_MAG_MAX ((1u << VSHV_MAG_BITS) - 1u)
#define VSHV_MAG_SHIFT (2u * VSHV_A)
#define VSHV_PHI_SHIFT VSHV_A

#if VSHV_ENTRY_BITS == 16
typedef int16_t vshv_entry;
#define VSHV_Q 14
#else
typedef int8_t vshv_entry;
#define VSHV_Q 6
#endif
#define VSHV_ONE (1 << VSHV_Q)

/* vshv_a<A>e<E>_<name> */
#define VSHV_PASTE_(bits_a, bits_e, x) vshv_a##bits_a##e##bits_e##_##x
#define VSHV_PASTE(bits_a, bits_e, x) VSHV_PASTE_(bits_a, bits_e, x)
#define VSHV_NAME(x) VSHV_PASTE(VSHV_ANGLE_BITS, VSHV_ENTRY_BITS, x)
#define VSHV_STR_(bits_a, bits_e) "a" #bits_a "e" #bits_e
#define VSHV_STR(bits_a, bits_e) VSHV_STR_(bits_a, bits_e)
#define VSHV_CONFIG_NAME VSHV_STR(VSHV_ANGLE_BITS, VSHV_ENTRY_BITS)

/* Loads and stores of the kernels; the traced build reports each one and
 * renames the kernels with the suffix _traced. */
#if defined(VSHV_TRACE_MEM)
void vsh_trace_access(const void *address, uint32_t bytes, uint32_t is_write);
#define VSHV_LD(p) (vsh_trace_access((p), (uint32_t)sizeof *(p), 0u), *(p))
#define VSHV_ST(p, v) (*(p) = (v), vsh_trace_access((p), (uint32_t)sizeof *(p), 1u))
#define VSHV_KERNEL_NAME(x) VSHV_NAME(x##_traced)
#else
#define VSHV_LD(p) (*(p))
#define VSHV_ST(p, v) ((void)(*(p) = (v)))
#define VSHV_KERNEL_NAME(x) VSHV_NAME(x)
#endif

#if defined(__GNUC__)
#define VSHV_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define VSHV_ALWAYS_INLINE inline
#endif

#define VSHV_IS_ALIGNED(ptr, a) ((((uintptr_t)(const void *)(ptr)) & ((uintptr_t)(a) - 1u)) == 0u)

/* Functions shared between the configuration's own sources. */
int32_t VSHV_NAME(entry)(int32_t k, int32_t d);
size_t VSHV_NAME(table_bytes)(vshv_layout layout);
vsh_status VSHV_NAME(tables_build)(vshv_layout layout, void *buf, size_t bytes);
vsh_status VSHV_NAME(lut_build)(vshv_layout from, const void *tables, uint32_t pl, uint32_t tl, void *lut,
                                size_t bytes);
vsh_status VSHV_NAME(encode_gradient)(const int32_t g[3], uint32_t mag_shift, uint32_t *magnitude, uint32_t *phi,
                                      uint32_t *theta);
uint32_t VSHV_NAME(pack)(uint32_t material, uint32_t magnitude, uint32_t phi, uint32_t theta);
vsh_status VSHV_NAME(light_from_vector)(int32_t x, int32_t y, int32_t z, uint32_t *phi, uint32_t *theta);
vsh_status VSHV_NAME(shader_init)(vshv_shader *shader, vshv_layout layout, const void *tables, size_t table_bytes,
                                  const uint32_t *materials, size_t material_bytes, uint32_t n_materials,
                                  vsh_sides sides, uint32_t light_phi, uint32_t light_theta);
int32_t VSHV_NAME(code_nl)(const vshv_shader *shader, uint32_t normal_code);
void VSHV_NAME(shade_nl)(const vshv_shader *shader, const uint32_t *voxels, int32_t *nl, size_t n);
void VSHV_KERNEL_NAME(kernel_paper768)(const vshv_shader *s, const uint32_t *in, uint32_t *out, size_t n);
void VSHV_KERNEL_NAME(kernel_paper128)(const vshv_shader *s, const uint32_t *in, uint32_t *out, size_t n);
void VSHV_KERNEL_NAME(kernel_quarter)(const vshv_shader *s, const uint32_t *in, uint32_t *out, size_t n);
void VSHV_KERNEL_NAME(kernel_lut)(const vshv_shader *s, const uint32_t *in, uint32_t *out, size_t n);
extern const vshv_kernel_set VSHV_NAME(kernels);
extern const vshv_kernel_set VSHV_NAME(traced_kernels);
extern const vshv_ops VSHV_NAME(ops);

#endif /* VSHV_VARIANT_CONFIG_H */
