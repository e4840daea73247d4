/* budget.c - the layout that fits the port's cache budget, chosen and checked at compile time (budget.h). */
#include "volshade/budget.h"
#include "volshade/material.h"
#include "internal.h"

#ifndef VSH_PORT_TABLE_BUDGET
#define VSH_PORT_TABLE_BUDGET (VSH_PORT_DCACHE_BYTES - VSH_OPT_BUDGET_MATERIALS * VSH_MATERIAL_ROW_WORDS * 4u)
#endif

#if VSH_PORT_TABLE_BUDGET >= VSH_PAPER768_BYTES
#define BUDGET_LAYOUT VSH_LAYOUT_PAPER768
#define BUDGET_BYTES VSH_PAPER768_BYTES
#elif VSH_PORT_TABLE_BUDGET >= VSH_PAPER128_BYTES
#define BUDGET_LAYOUT VSH_LAYOUT_PAPER128
#define BUDGET_BYTES VSH_PAPER128_BYTES
#elif VSH_PORT_TABLE_BUDGET >= VSH_QUARTER_BYTES
#define BUDGET_LAYOUT VSH_LAYOUT_QUARTER
#define BUDGET_BYTES VSH_QUARTER_BYTES
#else
#error "no table layout fits VSH_PORT_TABLE_BUDGET (the smallest, quarter, needs 33,282 bytes): raise VSH_PORT_DCACHE_BYTES or set VSH_PORT_TABLE_BUDGET in port/<target>/vsh_port_target.h"
#endif

VSH_STATIC_ASSERT(BUDGET_BYTES <= VSH_PORT_TABLE_BUDGET, the_budget_layout_must_fit_VSH_PORT_TABLE_BUDGET);
VSH_STATIC_ASSERT(VSH_PORT_TABLE_BUDGET <= VSH_PORT_DCACHE_BYTES || VSH_PORT_TABLE_BUDGET_BEYOND_CACHE,
                  the_table_budget_must_not_exceed_the_data_cache);

vsh_layout vsh_budget_layout(void)
{
    return BUDGET_LAYOUT;
}

size_t vsh_budget_bytes(void)
{
    return VSH_PORT_TABLE_BUDGET;
}
