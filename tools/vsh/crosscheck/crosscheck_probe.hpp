// crosscheck_probe.hpp - the known-count probe (tools/crosscheck/probe_kernel.h) on the host: counted and checksummed.
#pragma once

#include <cstdint>

namespace vsh {

struct ProbeHost {
    uint64_t multiplications = 0; // counted through XC_PROBE_MUL
    uint32_t output_fnv = 0;      // FNV-1a of the outputs, as trace_runner reports it
    uint64_t per_element = 0;     // XC_PROBE_MULS, the count the probe is built to have
};

// Runs the probe over `elements` inputs generated exactly as trace_runner generates them.
ProbeHost run_probe_host(uint32_t elements);

} // namespace vsh
