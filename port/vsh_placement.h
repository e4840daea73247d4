/* vsh_placement.h - the data-cache placement rule, written once: the R3000 firmware places its buffers by it, `vsh cacheprof` / `vsh crosscheck` simulate it.
 *
 * The library allocates nothing: the caller places the material table, the
 * N.L tables (or the LUT / level table) and the voxel and colour buffers a
 * shade call streams.  In a cache whose way is W bytes (size / ways; a
 * direct-mapped cache: its size, VSH_PORT_DCACHE_WAY_BYTES), the byte at
 * address a falls in set offset a mod W; two addresses evict each other
 * only when their set offsets share a line.  The rule keeps the resident
 * regions (material table and tables) apart from the streams:
 *
 *   tables     at some set offset T (wherever they are: ROM or RAM);
 *   materials  immediately before them in set space: at T - R (mod W),
 *              R = the material bytes rounded up to VSH_PLACE_ALIGN;
 *   streams    every voxel word a shade call reads and every colour it
 *              writes in the window [T + Tb, T + W - R) (mod W), Tb = the
 *              table bytes rounded up to VSH_PLACE_ALIGN: the sets neither
 *              resident region uses.  When R + Tb leaves less than
 *              vsh_place_min_window(W) (1 KiB; a quarter of ways under
 *              4 KiB), the window is the last vsh_place_min_window(W) bytes
 *              before the materials, [T + W - R - min, T + W - R): the
 *              streams then evict the tables' tail, not the materials.
 *
 * T and all offsets are multiples of VSH_PLACE_ALIGN (64, the largest line
 * `vsh cacheprof` simulates), so the rule holds for every line size up to
 * it (port/baremetal/sections.ld aligns the ROM tables so).  The cache tool's "aligned" arena is this rule with T = R (materials
 * at a way boundary); its "shipped" arena is the firmware's carving,
 * vsh_place_materials / vsh_place_stream_base below (tools/firmware/
 * demo_main.c).  A translation of every address by a multiple of 64 maps
 * sets one to one, so a cold cache misses the same on both.
 *
 * Overflow: sizes are uint32_t, addresses uintptr_t; W must be a power of
 * two of at least 64 and each size below 2^32 - 64 (vsh_place_round would
 * wrap), sums are formed in 64 bits.  Addresses wrap modulo 2^N like the hardware's, which leaves set
 * offsets (a power-of-two modulus) exact.  C99 and C++17 both, no libc.
 */
#ifndef VSH_PLACEMENT_H
#define VSH_PLACEMENT_H

#include <stddef.h>
#include <stdint.h>

#define VSH_PLACE_ALIGN 64u

static inline uint32_t vsh_place_round(uint32_t bytes)
{
    return (bytes + (VSH_PLACE_ALIGN - 1u)) & ~(VSH_PLACE_ALIGN - 1u);
}

/* The least window for the streams: 1 KiB, or a quarter of a way under 4 KiB. */
static inline uint32_t vsh_place_min_window(uint32_t way)
{
    return way >= 4096u ? 1024u : way / 4u;
}

/* The stream window, relative to the tables' set offset T: `*length` bytes from set offset T + *begin
 * (mod W; 0 <= begin < W, 0 < length <= W).  Returns 1 when both resident regions keep their sets
 * (the window is the whole rest of the way), 0 when they leave less than a least window (the
 * window then overlaps the tables' tail, or the materials' when they alone fill the way). */
static inline int vsh_place_window(uint32_t way, uint32_t material_bytes, uint32_t table_bytes, uint32_t *begin,
                                   uint32_t *length)
{
    const uint64_t r = vsh_place_round(material_bytes), tb = vsh_place_round(table_bytes);
    const uint32_t least = vsh_place_min_window(way);
    if (r + tb < way && way - (r + tb) >= least) {
        *begin = (uint32_t)tb;
        *length = (uint32_t)(way - r - tb);
        return 1;
    }
    *begin = (uint32_t)(0u - (uint32_t)r - least) & (way - 1u);
    *length = least;
    return 0;
}

/* a's set offset relative to `tables`: (a - tables) mod W. */
static inline uint32_t vsh_place_offset(uintptr_t a, uintptr_t tables, uint32_t way)
{
    return (uint32_t)((a - tables) & (uintptr_t)(way - 1u));
}

/* The least address >= a whose set offset relative to `tables` is `rel` (mod W). */
static inline uintptr_t vsh_place_next(uintptr_t a, uintptr_t tables, uint32_t rel, uint32_t way)
{
    return a + (uintptr_t)((rel - vsh_place_offset(a, tables, way)) & (way - 1u));
}

/* Where the material table goes: the least address >= a at set offset T - R. */
static inline uintptr_t vsh_place_materials(uintptr_t a, uintptr_t tables, uint32_t material_bytes, uint32_t way)
{
    return vsh_place_next(a, tables, (uint32_t)(0u - vsh_place_round(material_bytes)), way);
}

/* Where a buffer goes whose stream starts `offset` bytes into it (a workspace whose gather buffer the
 * library carves at some offset): the least address >= a that puts that stream at the window's start. */
static inline uintptr_t vsh_place_stream_base(uintptr_t a, uintptr_t tables, uint32_t offset, uint32_t window_begin,
                                              uint32_t way)
{
    return vsh_place_next(a, tables, window_begin - offset, way);
}

/* Whether [a, a + bytes) lies wholly in the window (`length` bytes from `begin`, relative to the
 * tables, as vsh_place_window gives it) of one way; bytes 0 is in. */
static inline int vsh_place_in_window(uintptr_t a, uint32_t bytes, uintptr_t tables, uint32_t begin, uint32_t length,
                                      uint32_t way)
{
    const uint32_t into = (vsh_place_offset(a, tables, way) - begin) & (way - 1u);
    return bytes == 0u || (uint64_t)into + bytes <= length;
}

#endif /* VSH_PLACEMENT_H */
