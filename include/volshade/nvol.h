/* nvol.h - the normalized-volume file format (.vshn): host prepares, firmware reads.
 *
 * A 32-byte header, then nx * ny * nz voxel words (voxel.h):
 *
 *   offset  bytes  field
 *        0      8  magic "VSHNVOL" followed by the version byte 0x01
 *        8      1  payload byte order: 0 = big-endian, 1 = little-endian
 *        9      1  voxel format: 1 = the 32-bit word of voxel.h
 *       10      2  reserved, 0
 *       12      4  nx   \
 *       16      4  ny    | header integers are always big-endian
 *       20      4  nz   /
 *       24      4  FNV-1a (32-bit) of the payload's voxel values, each fed
 *                  as 4 bytes most significant first (independent of order)
 *       28      4  reserved, 0
 *       32  4*n    the words, in the payload byte order
 *
 * Everything is read and written byte by byte with shifts, so the format is
 * the same on every target whatever its own byte order.
 */
#ifndef VSH_NVOL_H
#define VSH_NVOL_H

#include "volshade/types.h"

#define VSH_NVOL_HEADER_BYTES 32u
#define VSH_NVOL_BIG_ENDIAN 0u
#define VSH_NVOL_LITTLE_ENDIAN 1u

typedef struct vsh_nvol_info {
    uint32_t nx, ny, nz;
    uint32_t byte_order; /* VSH_NVOL_BIG_ENDIAN or VSH_NVOL_LITTLE_ENDIAN */
    uint32_t checksum;   /* FNV-1a of the payload, as stored */
    size_t voxels;       /* nx * ny * nz, checked */
} vsh_nvol_info;

/* FNV-1a over words (each as 4 bytes, most significant first); pass
 * VSH_FNV_OFFSET to start, or a previous result to continue.  Cannot fail:
 * n = 0 returns hash (words may then be NULL). */
#define VSH_FNV_OFFSET 2166136261u
uint32_t vsh_fnv1a_words(uint32_t hash, const uint32_t *words, size_t n);

/* Parses and checks a header.  file_bytes is the size of the whole file (or
 * of the buffer holding it): it must be exactly header + payload.  Errors:
 * NULL, RANGE (bad magic, version, order, format, reserved bytes, a zero
 * dimension), OVERFLOW (the byte count does not fit size_t), SIZE (file_bytes
 * does not match the dimensions). */
vsh_status vsh_nvol_parse_header(const uint8_t header[VSH_NVOL_HEADER_BYTES], size_t file_bytes,
                                 vsh_nvol_info *info);

/* Decodes count words starting at word `first` of a payload into out.
 * Errors: NULL (info, payload, out), RANGE (first + count beyond the
 * volume's words); nothing is written on an error. */
vsh_status vsh_nvol_decode(const vsh_nvol_info *info, const uint8_t *payload, size_t first, size_t count,
                           uint32_t *out);

/* Writes a header for words (computing their checksum into the header).
 * Errors: NULL, RANGE (byte order not 0 or 1, a zero dimension), OVERFLOW
 * (the byte count does not fit size_t); nothing is written on an error. */
vsh_status vsh_nvol_make_header(uint32_t nx, uint32_t ny, uint32_t nz, uint32_t byte_order,
                                const uint32_t *words, uint8_t header[VSH_NVOL_HEADER_BYTES]);

/* Encodes count words into 4 * count bytes in the given byte order.
 * Errors: NULL, RANGE (byte order not 0 or 1); nothing is written on an
 * error. */
vsh_status vsh_nvol_encode(uint32_t byte_order, const uint32_t *words, size_t count, uint8_t *out);

#endif /* VSH_NVOL_H */
