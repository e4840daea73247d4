/* probe_kernel.h - the known-count probe: exactly XC_PROBE_MULS multiplications per element, C and C++ alike.
 *
 * The includer defines XC_PROBE_MUL(a, b): a plain product for the MIPS
 * object (probe_kernel.c), a counting one for the host's counted build
 * (tools/vsh/crosscheck/crosscheck_probe.cpp).  Every operand is data, never a
 * constant, so no compiler can turn a product into shifts or fold two into
 * one: the MIPS object must hold XC_PROBE_MULS multiply instructions in its
 * loop and execute that many per element.  Inputs come from a xorshift
 * generator (no multiplication) seeded the same way on both sides.
 */
#ifndef XC_PROBE_KERNEL_H
#define XC_PROBE_KERNEL_H

#include <stddef.h>
#include <stdint.h>

#define XC_PROBE_MULS 5u
#define XC_PROBE_SEED 0x2545F491u

static inline uint32_t xc_probe_next(uint32_t *state)
{
    uint32_t x = *state;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    *state = x;
    return x;
}

#ifdef XC_PROBE_MUL
static inline void xc_probe_loop(const uint32_t *a, const uint32_t *b, uint32_t *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        const uint32_t x = a[i], y = b[i];
        const uint32_t p = XC_PROBE_MUL(x, y);
        const uint32_t q = XC_PROBE_MUL(p + 1u, y ^ x);
        const uint32_t r = XC_PROBE_MUL(q, x + q);
        const uint32_t s = XC_PROBE_MUL(r ^ p, q | 1u);
        out[i] = XC_PROBE_MUL(s, x) + r;
    }
}
#endif

#endif /* XC_PROBE_KERNEL_H */
