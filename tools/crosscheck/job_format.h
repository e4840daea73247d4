/* job_format.h - the cross-check job file: what the host hands the MIPS trace runners besides the .vshn sample.
 *
 * Written by tools/vsh/crosscheck/crosscheck_job.cpp, read by tools/crosscheck/runner_io.c.
 * Every integer is big-endian and every float is its IEEE-754 single bit
 * pattern as a big-endian 32-bit word, so the file means the same on every
 * target.  Layout, in bytes from the start:
 *
 *   0   4   magic "VXJ1"
 *   4   4   light phi code
 *   8   4   light theta code
 *  12   4   sides (vsh_sides: 0 one-sided, 1 two-sided)
 *  16   4   n_materials, 1 .. 256
 *  20   4   n_voxels, the same count as the .vshn sample beside it
 *  24  12   trad_float light l[3] (vsh_trad_float_shader.l, float bits)
 *  36   8 * n_materials     vsh_material: ka u16, kd u16, r, g, b, a
 *  ..  40 * rows            vsh_trad_float_material rows (rows = power of two
 *                           >= n_materials): ka_col[3], kd_col[3], limit[3]
 *                           (float bits), alpha (u32)
 *  ..   8 * n_voxels        vsh_trad_voxel: n[3] (int16), material, magnitude
 *  ..  16 * n_voxels        vsh_float_voxel: n[3] (float bits), material,
 *                           magnitude, 2 bytes of zero padding
 *
 * The trad normals are the host's own exact-gradient normals of the sampled
 * voxels (vsh_trad_voxels_q15 / vsh_trad_voxels_float), so the target shades
 * exactly what the host shaded and the output checksums must agree bit for bit.
 */
#ifndef XC_JOB_FORMAT_H
#define XC_JOB_FORMAT_H

#define XC_JOB_MAGIC "VXJ1"
#define XC_JOB_HEADER_BYTES 36u
#define XC_JOB_MATERIAL_BYTES 8u
#define XC_JOB_FLOAT_MATERIAL_BYTES 40u
#define XC_JOB_TRAD_VOXEL_BYTES 8u
#define XC_JOB_FLOAT_VOXEL_BYTES 16u

/* The plan job file (`trace_runner plan|plain SAMPLE.vshn JOB`): a scene
 * for vsh_plan_build (plan.h), written by tools/vsh/plan/plan_target.cpp.  The
 * same conventions; signed integers are two's complement.  In bytes:
 *
 *   0   4   magic "VXP1"
 *   4   4   layout (vsh_layout: 1 paper768, 2 paper128, 3 quarter)
 *   8   4   sides (vsh_sides)
 *  12   4   effects (VSH_EFFECT_* switches)
 *  16   4   ambient, UQ1.15
 *  20   4   depth_front, UQ1.15
 *  24   4   depth_back, UQ1.15
 *  28  12   view[3], int32
 *  40   4   n_lights, 0 .. VSH_PLAN_MAX_LIGHTS
 *  44   4   n_materials, 1 .. 256
 *  48   4   n_voxels, the same count as the .vshn sample beside it
 *  52  20 * n_lights      vsh_scene_light: dir[3] int32, colour[3] u16,
 *                         intensity u16
 *  ..  16 * n_materials   vsh_scene_material: ka, kd, ks u16; shininess, r,
 *                         g, b, a, mag_lo, mag_hi u8; 3 bytes of zero
 */
#define XC_PLAN_MAGIC "VXP1"
#define XC_PLAN_HEADER_BYTES 52u
#define XC_PLAN_LIGHT_BYTES 20u
#define XC_PLAN_MATERIAL_BYTES 16u

/* The runner's plan workspace (vsh_plan_workspace_size must not exceed it). */
#define XC_PLAN_WORKSPACE_BYTES (2u * 1024u * 1024u)

/* The runners keep everything in static buffers of this many voxels. */
#define XC_MAX_VOXELS 262144u

/* The known-count probe's elements in `trace_runner probe N`: at most this many. */
#define XC_PROBE_MAX 65536u

#endif /* XC_JOB_FORMAT_H */
