// floor_pass.hpp - the memory floor: read every packed voxel word and write one RGBA word for it, nothing else.
#pragma once

#include <cstddef>
#include <cstdint>

namespace vsh::bench {

// out[i] = in[i] | alpha for i < n: exactly the bytes every shading kernel must move (one 32-bit word
// in, one out), with SSE2 16-byte loads and stores (every x86-64 has them; a plain loop elsewhere).
// `alpha` is a run-time value so the compiler cannot turn the pass into a library memcpy.
void floor_pass(const uint32_t *in, uint32_t *out, size_t n, uint32_t alpha);

} // namespace vsh::bench
