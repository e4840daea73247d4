/* lanes.h - two 16-bit lanes in a 32-bit word: the plan kernels' colour accumulator.
 *
 * A plan table entry is two words, R | G << 16 and B | A << 16, each lane a
 * colour term in Q2 (quarter output levels, 0 .. 1020 for 0 .. 255).  Terms
 * are summed with plain 32-bit adds: at most 1 ambient + 8 diffuse + 8
 * specular terms of <= 1020 each, 17,340 < 2^15, so a lane never carries
 * into the next and bit 15 stays free for the clamp below.
 */
#ifndef VSH_LANES_H
#define VSH_LANES_H

#include <stdint.h>

#define VSHI_LANE_MAX 1020u /* 255 in Q2 */

/* Clamps both lanes to 1020 (no branch): a lane above 1020 gets bit 15 set
 * by adding 2^15 - 1021, which turns into an all-ones lane mask. */
static inline uint32_t vshi_lanes_clamp(uint32_t x)
{
    uint32_t over = ((x + 0x7C037C03u) >> 15) & 0x00010001u;
    uint32_t mask = (over << 16) - over;
    return (x & ~mask) | (0x03FC03FCu & mask);
}

/* Q2 lanes (<= 1020) to the two bytes lo | hi << 8, rounded half up. */
static inline uint32_t vshi_lanes_bytes(uint32_t x)
{
    x = ((x + 0x00020002u) >> 2) & 0x00FF00FFu;
    return (x | (x >> 8)) & 0xFFFFu;
}

/* The RGBA8 word (voxel.h's layout) of the two accumulated words. */
static inline uint32_t vshi_lanes_rgba(uint32_t rg, uint32_t ba)
{
    return vshi_lanes_bytes(vshi_lanes_clamp(rg)) | (vshi_lanes_bytes(vshi_lanes_clamp(ba)) << 16);
}

#endif /* VSH_LANES_H */
