/* probe_kernel.c - the known-count probe (probe_kernel.h) as a MIPS I object, for the static and dynamic counts. */
#define XC_PROBE_MUL(a, b) ((a) * (b))
#include "probe_kernel.h"

void xc_probe_kernel(const uint32_t *a, const uint32_t *b, uint32_t *out, size_t n);

void xc_probe_kernel(const uint32_t *a, const uint32_t *b, uint32_t *out, size_t n)
{
    xc_probe_loop(a, b, out, n);
}
