/* job_format.h - the cross-check job file: what the host hands the MIPS trace runners besides the .vshn sample.
 *
 * Written by tools/vsh/crosscheck_job.cpp, read by tools/crosscheck/runner_io.c.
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

/* The runners keep everything in static buffers of this many voxels. */
#define XC_MAX_VOXELS 262144u

/* The known-count probe's elements in `trace_runner probe N`: at most this many. */
#define XC_PROBE_MAX 65536u

#endif /* XC_JOB_FORMAT_H */
