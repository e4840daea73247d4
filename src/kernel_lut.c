/* kernel_lut.c - per-light LUT kernel (the VolPack / VTK approach).
 *
 * in: packed voxels; LUT: 65,536 Q1.14 entries of clamped N.L for the current
 * light, indexed by the voxel's low 16 bits (its normal code); out: RGBA8
 * words from the material table.  One lookup per voxel and no
 * multiplication; the price is the LUT rebuild at every light move
 * (vsh_shader_set_light: 65,536 entries, additions only).
 */
#include "volshade/shade.h"
#include "internal.h"
#include "shade_word.h"

VSHI_DEFINE_KERNEL(vsh_kernel_lut,
                   const vsh_q14 *lut = s->lut;,
                   (int32_t)VSH_LD(&lut[vsh_voxel_normal_code(w)]))
