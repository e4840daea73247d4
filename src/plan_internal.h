/* plan_internal.h - what plan.c needs of plan_kernels.c. */
#ifndef VSH_PLAN_INTERNAL_H
#define VSH_PLAN_INTERNAL_H

#include "volshade/plan.h"

/* The lane or ambient kernel for an effect set, or NULL when the layout was
 * left out of VSH_OPT_PLAN_LAYOUTS.  Renamed in the variant builds. */
vsh_plan_fn vshi_plan_kernel(vsh_layout layout, uint32_t effects, int two_sided, int one_light);

#endif /* VSH_PLAN_INTERNAL_H */
