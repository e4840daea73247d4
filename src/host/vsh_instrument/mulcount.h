/* mulcount.h - counted builds of the kernels (host tools and tests only; not public API, not installed).
 *
 * Each kernel source is compiled a second time with VSH_COUNT_MULS defined:
 * every multiplication in it goes through the VSH_MUL macro, which then also
 * adds one to vsh_mul_count.  The counted kernels carry the suffix _counted
 * and are otherwise the same code (the shipped portable C loops, blocks and
 * tail as shipped; on x86-64 the plain vsh_kernel_lut is an SSE2 loop, the
 * counted one the portable tuned loop).  Divide the count by the voxels shaded to
 * get multiplications per voxel.
 */
#ifndef VSH_MULCOUNT_H
#define VSH_MULCOUNT_H

#include "volshade/host.h"
#include "volshade/plan.h"
#include "volshade/shade.h"
#include "volshade/trad.h"

#ifdef __cplusplus
extern "C" {
#endif

extern unsigned long long vsh_mul_count;

void vsh_kernel_paper768_counted(const vsh_shader *shader, const uint32_t *voxels, uint32_t *rgba, size_t n);
void vsh_kernel_paper128_counted(const vsh_shader *shader, const uint32_t *voxels, uint32_t *rgba, size_t n);
void vsh_kernel_quarter_counted(const vsh_shader *shader, const uint32_t *voxels, uint32_t *rgba, size_t n);
void vsh_kernel_lut_counted(const vsh_shader *shader, const uint32_t *voxels, uint32_t *rgba, size_t n);
vsh_status vsh_shade_trad_fixed_counted(const vsh_trad_shader *shader, const vsh_trad_voxel *voxels,
                                        uint32_t *rgba, size_t n);
vsh_status vsh_shade_trad_float_counted(const vsh_trad_float_shader *shader, const vsh_float_voxel *voxels,
                                        uint32_t *rgba, size_t n);

vsh_status vsh_plan_shade_counted(const vsh_plan *plan, const uint32_t *voxels, uint32_t *rgba, size_t n);

#ifdef __cplusplus
}
#endif

#endif /* VSH_MULCOUNT_H */
