/* kernel_paper128.c - table shading kernel over one table T[257][256], phi folded by evenness and
 * periodicity, G read as F shifted by pi in delta-theta (131,584 bytes).
 *
 * in: packed voxels (voxel.h); tables: Q1.14 entries, |E| <= 2^14;
 * accumulator: F + G in int32 (cannot wrap: |F + G| <= 2^15), clamped to
 * [-2^14, 2^14]; out: RGBA8 words from the material table.  No
 * multiplication per voxel: VSH_MUL appears nowhere in the kernel.
 */
#include "volshade/shade.h"
#include "internal.h"
#include "shade_word.h"
#include "table_index.h"

VSHI_DEFINE_KERNEL(vsh_kernel_paper128,
                   const vsh_q14 *tables = s->tables;
                   const uint32_t pl = s->light.phi;
                   const uint32_t tl = s->light.theta;,
                   vshi_nl_paper128(tables, pl, tl, vsh_voxel_phi(w), vsh_voxel_theta(w)))
