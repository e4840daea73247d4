/* nvol.h - the normalized-volume file format (.vshn): host prepares, firmware reads.
 *
 * A 32-byte header, then nx * ny * nz voxel words (voxel.h):
 *
 *   offset  bytes  field
 *        0      8  magic "VSHNVOL" followed by the version byte, 1 or 2
 *        8      1  payload byte order: 0 = big-endian, 1 = little-endian
 *        9      1  voxel format: 1 = the 32-bit word of voxel.h
 *       10      2  version 2: spacing x  \  the voxel spacing, UQ8.8 as the
 *                                         |  renderer takes it (render.h),
 *                                         |  each 1 .. 65535, only the ratios
 *                                         |  mean something; version 1: 0
 *       12      4  nx   \
 *       16      4  ny    | header integers are always big-endian
 *       20      4  nz   /
 *       24      4  FNV-1a (32-bit) of the payload's voxel values, each fed
 *                  as 4 bytes most significant first (independent of order)
 *       28      2  version 2: spacing y  |
 *       30      2  version 2: spacing z  /  (version 1: 0, 0)
 *       32  4*n    the words, in the payload byte order
 *
 * Version 1 has no spacing (the reader reports 0, 0, 0: unknown); version 2
 * keeps it in what were version 1's reserved bytes, so the header is still
 * 32 bytes and a version 1 file is read as before.
 *
 * Everything is read and written byte by byte with shifts, so the format is
 * the same on every target whatever its own byte order.
 */
#ifndef VSH_NVOL_H
#define VSH_NVOL_H

#include "volshade/types.h"

#ifdef __cplusplus
extern "C" {
#endif

#define VSH_NVOL_HEADER_BYTES 32u
#define VSH_NVOL_BIG_ENDIAN 0u
#define VSH_NVOL_LITTLE_ENDIAN 1u

typedef struct vsh_nvol_info {
    uint32_t nx, ny, nz;
    uint32_t byte_order; /* VSH_NVOL_BIG_ENDIAN or VSH_NVOL_LITTLE_ENDIAN */
    uint32_t checksum;   /* FNV-1a of the payload, as stored */
    uint32_t version;    /* 1 or 2 */
    uint16_t spacing[3]; /* version 2: UQ8.8 voxel spacing x, y, z; version 1: 0, 0, 0 (unknown) */
    size_t voxels;       /* nx * ny * nz, checked */
} vsh_nvol_info;

/* FNV-1a over words (each as 4 bytes, most significant first); pass
 * VSH_FNV_OFFSET to start, or a previous result to continue.  Cannot fail:
 * n = 0 returns hash (words may then be NULL). */
#define VSH_FNV_OFFSET 2166136261u
uint32_t vsh_fnv1a_words(uint32_t hash, const uint32_t *words, size_t n);

/* Parses and checks a header, version 1 or 2.  file_bytes is the size of the
 * whole file (or of the buffer holding it): it must be exactly header +
 * payload.  Errors: NULL, RANGE (bad magic, version, order, format, reserved
 * bytes of version 1 not zero, a spacing of version 2 zero, a zero
 * dimension), OVERFLOW (the byte count does not fit size_t), SIZE (file_bytes
 * does not match the dimensions). */
vsh_status vsh_nvol_parse_header(const uint8_t header[VSH_NVOL_HEADER_BYTES], size_t file_bytes,
                                 vsh_nvol_info *info);

/* Decodes count words starting at word `first` of a payload (payload_bytes
 * long: the bytes after the header that the caller holds) into out
 * (out_bytes long).  Errors: NULL (info, payload, out), RANGE (an info whose
 * byte order or voxel count is not its parser's, first + count beyond the
 * volume's words), SIZE (payload_bytes below 4 (first + count): the words
 * asked for are not all in the buffer; out_bytes below 4 count); nothing is
 * written on an error. */
vsh_status vsh_nvol_decode(const vsh_nvol_info *info, const uint8_t *payload, size_t payload_bytes, size_t first,
                           size_t count, uint32_t *out, size_t out_bytes);

/* Writes a version 1 header (no spacing) for the first nx ny nz of
 * word_count words, computing their checksum into the header.  Errors: NULL,
 * RANGE (byte order not 0 or 1, a zero dimension), OVERFLOW (the byte count
 * does not fit size_t), SIZE (word_count below nx ny nz); nothing is written
 * on an error. */
vsh_status vsh_nvol_make_header(uint32_t nx, uint32_t ny, uint32_t nz, uint32_t byte_order,
                                const uint32_t *words, size_t word_count, uint8_t header[VSH_NVOL_HEADER_BYTES]);

/* The same as version 2, with the voxel spacing (UQ8.8, each 1 .. 65535).
 * Errors: those of vsh_nvol_make_header, NULL for spacing, RANGE for a zero
 * spacing. */
vsh_status vsh_nvol_make_header_spaced(uint32_t nx, uint32_t ny, uint32_t nz, uint32_t byte_order,
                                       const uint16_t spacing[3], const uint32_t *words, size_t word_count,
                                       uint8_t header[VSH_NVOL_HEADER_BYTES]);

/* Encodes count words into the first 4 * count bytes of out (out_bytes
 * long) in the given byte order.  Errors: NULL, RANGE (byte order not 0 or
 * 1), OVERFLOW (4 * count does not fit size_t), SIZE (out_bytes below
 * 4 * count); nothing is written on an error. */
vsh_status vsh_nvol_encode(uint32_t byte_order, const uint32_t *words, size_t count, uint8_t *out,
                           size_t out_bytes);

#ifdef __cplusplus
}
#endif

#endif /* VSH_NVOL_H */
