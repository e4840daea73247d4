// crosscheck_probe.cpp - the known-count probe compiled for the host with a counting multiply.
#include "crosscheck/crosscheck_probe.hpp"

#include <vector>

#include "base/vsh_api.hpp"

namespace {
unsigned long long probe_multiplications = 0;
}

#define XC_PROBE_MUL(a, b) (++probe_multiplications, (a) * (b))
extern "C" {
#include "../../crosscheck/probe_kernel.h"
}

namespace vsh {

ProbeHost run_probe_host(uint32_t elements)
{
    std::vector<uint32_t> a(elements), b(elements), out(elements);
    uint32_t state = XC_PROBE_SEED;
    for (uint32_t i = 0; i < elements; ++i) {
        a[i] = xc_probe_next(&state);
        b[i] = xc_probe_next(&state);
    }
    probe_multiplications = 0;
    xc_probe_loop(a.data(), b.data(), out.data(), elements);
    ProbeHost r;
    r.multiplications = probe_multiplications;
    r.output_fnv = vsh_fnv1a_words(VSH_FNV_OFFSET, out.data(), out.size());
    r.per_element = XC_PROBE_MULS;
    return r;
}

} // namespace vsh
