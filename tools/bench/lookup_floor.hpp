// lookup_floor.hpp - the lookup floor: the least work any table kernel does per voxel (voxel load, table load, output-table load, store).
#pragma once

#include <cstddef>
#include <cstdint>

namespace vsh::bench {

// out[i] = the word `offsets[in[i] & 0xFFFF]` bytes into `words`, for i < n: one load of the voxel,
// one load from a 65,536-entry table of 16-bit byte offsets, one load from the output table, one
// store.  Nothing else: no material row, no zero-gradient rule, no clamp; unrolled by 4, so it is
// the bound every table kernel (lut_levels does exactly these loads plus its arithmetic) is held
// against.  Every offset must be a multiple of 4 inside `words`.
void lookup_floor_pass(const uint32_t *in, uint32_t *out, size_t n, const uint16_t *offsets, const uint32_t *words);

} // namespace vsh::bench
