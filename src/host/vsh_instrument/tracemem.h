/* tracemem.h - address-traced builds of the kernels (host tools and tests only; not public API, not installed).
 *
 * Each kernel source is compiled once more with VSH_TRACE_MEM: every load and
 * store the kernel makes (packed voxels or trad voxels, table entries, the
 * tuned quarter loop's fold words, LUT entries, material-table words, output
 * words) is reported, in program order, to vsh_trace_access, which the
 * program linking a traced kernel must define.  The traced kernels carry the
 * suffix _traced and are the shipped portable C loops compiled again: the same
 * blocks (VSH_OPT_*_UNROLL voxels: the block's voxel words, then each voxel's
 * table reads and material word in turn, then the block's stores) and the same
 * one-voxel tail, so the recorded stream is the shipped loop's in source order
 * (tests/test_tracemem.c checks it access for access).  On x86-64 hosts the
 * plain vsh_kernel_lut is an SSE2 loop (src/host/kernel_lut_x86.c); the traced
 * and counted builds, like the MIPS targets, run the portable tuned loop.
 * The cache profiler feeds the stream to its simulator.
 */
#ifndef VSH_TRACEMEM_H
#define VSH_TRACEMEM_H

#include "volshade/host.h"
#include "volshade/plan.h"
#include "volshade/shade.h"
#include "volshade/trad.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Defined by the program: one call per access, is_write 0 for a load. */
void vsh_trace_access(const void *address, uint32_t bytes, uint32_t is_write);

void vsh_kernel_paper768_traced(const vsh_shader *shader, const uint32_t *voxels, uint32_t *rgba, size_t n);
void vsh_kernel_paper128_traced(const vsh_shader *shader, const uint32_t *voxels, uint32_t *rgba, size_t n);
void vsh_kernel_quarter_traced(const vsh_shader *shader, const uint32_t *voxels, uint32_t *rgba, size_t n);
void vsh_kernel_lut_traced(const vsh_shader *shader, const uint32_t *voxels, uint32_t *rgba, size_t n);
vsh_status vsh_shade_trad_fixed_traced(const vsh_trad_shader *shader, const vsh_trad_voxel *voxels,
                                       uint32_t *rgba, size_t n);
vsh_status vsh_shade_trad_float_traced(const vsh_trad_float_shader *shader, const vsh_float_voxel *voxels,
                                       uint32_t *rgba, size_t n);

vsh_status vsh_plan_shade_traced(const vsh_plan *plan, const uint32_t *voxels, uint32_t *rgba, size_t n);

/* The constant fold table the tuned quarter loop reads (its fold loads land in it) and its bytes
 * (767 words); NULL and 0 when VSH_OPT_TUNED = 0, whose reference loop reads none. */
const uint32_t *vsh_trace_quarter_folds(size_t *bytes);

#ifdef __cplusplus
}
#endif

#endif /* VSH_TRACEMEM_H */
