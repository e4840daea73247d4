/* variant.h - the accuracy variants' common interface: one table of entry points per (angle bits, entry bits).
 *
 * Study code, not part of the library: the accuracy study of `vsh tradeoff`
 * (docs/accuracy.md) needs the library's method at other angle and entry
 * sizes than the one it ships (8 + 8 bits, Q1.14).  The shipped library keeps
 * one format, tuned; this module (tools/variant/) re-derives the method at
 * any size, checked against the library where the sizes coincide
 * (tests/variant/test_variant.c at A = 8, E = 16).
 *
 * It is compiled once per configuration with
 * -DVSHV_ANGLE_BITS=A (6..10) and -DVSHV_ENTRY_BITS=E (8 or 16); every symbol
 * of one build carries the prefix vshv_a<A>e<E>_ (variant_config.h), so all
 * configurations link into one program.  This header does not depend on A or
 * E: a configuration is reached through its vshv_ops table,
 *   VSHV_DECLARE_OPS(a7e16)   ->   extern const vshv_ops vshv_a7e16_ops;
 *
 * Voxel word of an A-bit configuration, defined on the value with shifts:
 *   bits 31..24       material (8 bits), as voxel.h
 *   bits 23..2A       magnitude, M = 24 - 2A bits (A=6: 12, 7: 10, 8: 8,
 *                     9: 6, 10: 4): 0 = zero gradient, else
 *                     round(|grad f| / 2^mag_shift) clamped to 1 .. 2^M - 1
 *   bits 2A-1..A      phi: code p stands for the bin centre (p + 1/2) pi/2^A
 *   bits A-1..0       theta: code t stands for t 2pi/2^A (nearest, mod 2^A)
 * With A = 8 this is exactly voxel.h's word.  The low 2A bits are the
 * normal code the LUT is indexed by.
 *
 * Table entries: E = 16 is Q1.14 (int16, 1.0 = 2^14) as tables.h; E = 8 is
 * Q1.6 (int8, 1.0 = 64).  Every entry is round(2^Q cos(k pi/2^A) cos^2(d pi/2^A)),
 * half away from zero, from the library's integer cosine (vsh_cos_q30; for
 * A = 10 one angle-addition step more).  N.L = F + G is summed in int32 and
 * clamped to [-2^Q, 2^Q], so it never wraps.  With E = 8 each entry is within
 * 1/2 LSB = 2^-7 of exact, so N.L is within 2^-6 = 0.0156 of the entries'
 * exact sum (RMSE about 2^-6 / sqrt(6) = 0.0064 for errors uniform in
 * +-1/2 LSB): the floor of 8-bit entries, far above the angle codes' own.
 */
#ifndef VSHV_VARIANT_H
#define VSHV_VARIANT_H

#include <stddef.h>
#include <stdint.h>

#include "volshade/shade.h"

/* The same numbers as vsh_layout, plus the per-light LUT. */
typedef enum vshv_layout {
    VSHV_LAYOUT_PAPER768 = 1, /* F and G, 3 * 2^A rows of 2^A entries each, no folding */
    VSHV_LAYOUT_PAPER128 = 2, /* one table, (2^A + 1) rows of 2^A */
    VSHV_LAYOUT_QUARTER = 3,  /* one table, (2^(A-1) + 1)^2, phi folded with the sign, delta-theta folded */
    VSHV_LAYOUT_LUT = 4       /* 2^(2A) clamped N.L entries for one light */
} vshv_layout;
#define VSHV_LAYOUT_FIRST VSHV_LAYOUT_PAPER768
#define VSHV_LAYOUT_LAST VSHV_LAYOUT_LUT
#define VSHV_LAYOUTS 4u

/* A bound shader: tables (or the LUT), light codes, materials, sides.
 * Filled by shader_init; treat as read-only. */
typedef struct vshv_shader {
    vshv_layout layout;
    vsh_sides sides;
    const void *tables;        /* the layout's entries (vshv_entry); for LUT the LUT */
    const uint32_t *materials; /* vsh_material_table_build output */
    uint32_t material_mask;
    uint32_t light_phi, light_theta; /* A-bit codes */
} vshv_shader;

/* One shading kernel: n voxel words in, n RGBA8 words out. */
typedef void (*vshv_kernel_fn)(const vshv_shader *shader, const uint32_t *voxels, uint32_t *rgba, size_t n);

/* The kernels of one configuration, indexed by layout - 1. */
typedef struct vshv_kernel_set {
    vshv_kernel_fn kernel[VSHV_LAYOUTS];
} vshv_kernel_set;

typedef struct vshv_ops {
    const char *name;          /* "a7e16" */
    uint32_t angle_bits;       /* A */
    uint32_t entry_bits;       /* E: 8 or 16 */
    uint32_t q_bits;           /* fraction bits of an entry and of N.L: 14 or 6 */
    uint32_t magnitude_bits;   /* M = 24 - 2A */

    /* Bytes of a layout's tables (LUT: of one light's LUT); 0 for an unknown layout. */
    size_t (*table_bytes)(vshv_layout layout);
    /* Fills a table layout (not LUT), integer-only.  Errors: NULL, LAYOUT, SIZE, ALIGN. */
    vsh_status (*tables_build)(vshv_layout layout, void *buf, size_t bytes);
    /* The LUT of light (pl, tl) from tables of layout `from`: additions only.
     * Errors: NULL, LAYOUT, RANGE (a code >= 2^A), SIZE, ALIGN. */
    vsh_status (*lut_build)(vshv_layout from, const void *tables, uint32_t pl, uint32_t tl, void *lut,
                            size_t bytes);
    /* One entry E(k, d) in Q1.Q, any integer k, d. */
    int32_t (*entry)(int32_t k, int32_t d);

    /* The codes of the direction of g (components in [-2^25, 2^25]); the
     * caller passes -grad f for the normal.  Errors: NULL, RANGE. */
    vsh_status (*encode_gradient)(const int32_t g[3], uint32_t mag_shift, uint32_t *magnitude, uint32_t *phi,
                                  uint32_t *theta);
    uint32_t (*pack)(uint32_t material, uint32_t magnitude, uint32_t phi, uint32_t theta);
    /* The light codes of the integer vector (each component in [-2^24, 2^24]).
     * Errors: NULL, ZERO, RANGE. */
    vsh_status (*light_from_vector)(int32_t x, int32_t y, int32_t z, uint32_t *phi, uint32_t *theta);

    /* Binds tables (or a LUT) of `layout`, materials and the light.  Errors:
     * NULL, RANGE (sides, materials, a light code >= 2^A), LAYOUT, SIZE, ALIGN. */
    vsh_status (*shader_init)(vshv_shader *shader, vshv_layout layout, const void *tables, size_t table_bytes,
                              const uint32_t *materials, size_t material_bytes, uint32_t n_materials,
                              vsh_sides sides, uint32_t light_phi, uint32_t light_theta);
    /* Signed clamped N.L (Q1.Q) of one normal code, before sides. */
    int32_t (*code_nl)(const vshv_shader *shader, uint32_t normal_code);
    /* N.L each voxel is shaded with: clamp, sides, zero-gradient rule (Q1.Q). */
    void (*shade_nl)(const vshv_shader *shader, const uint32_t *voxels, int32_t *nl, size_t n);
    /* The kernels, one per layout. */
    const vshv_kernel_set *kernels;
} vshv_ops;

#define VSHV_DECLARE_OPS(cfg) extern const vshv_ops vshv_##cfg##_ops
/* The address-traced kernels (host archive only): every load and store goes
 * to vsh_trace_access (volshade/tracemem.h) - the same code otherwise. */
#define VSHV_DECLARE_TRACED(cfg) extern const vshv_kernel_set vshv_##cfg##_traced_kernels

#endif /* VSHV_VARIANT_H */
