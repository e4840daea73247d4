/* nvol.c - the normalized-volume file format (nvol.h), byte by byte. */
#include "volshade/nvol.h"
#include "internal.h"

static const uint8_t magic[7] = { 'V', 'S', 'H', 'N', 'V', 'O', 'L' };

uint32_t vsh_fnv1a_words(uint32_t hash, const uint32_t *words, size_t n)
{
    size_t i;
    int b;
    for (i = 0; i < n; ++i)
        for (b = 24; b >= 0; b -= 8) {
            hash ^= (words[i] >> b) & 0xFFu;
            hash *= 16777619u;
        }
    return hash;
}

static uint32_t get_be32(const uint8_t *p)
{
    return ((uint32_t)p[0] << 24) | ((uint32_t)p[1] << 16) | ((uint32_t)p[2] << 8) | (uint32_t)p[3];
}

static uint16_t get_be16(const uint8_t *p)
{
    return (uint16_t)(((uint32_t)p[0] << 8) | (uint32_t)p[1]);
}

static void put_be16(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)(v >> 8);
    p[1] = (uint8_t)v;
}

static void put_be32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)(v >> 24);
    p[1] = (uint8_t)(v >> 16);
    p[2] = (uint8_t)(v >> 8);
    p[3] = (uint8_t)v;
}

static vsh_status count_voxels(uint32_t nx, uint32_t ny, uint32_t nz, size_t *voxels)
{
    size_t n;
    if (nx == 0u || ny == 0u || nz == 0u)
        return VSH_ERR_RANGE;
    n = nx;
    if (ny > SIZE_MAX / n)
        return VSH_ERR_OVERFLOW;
    n *= ny;
    if (nz > SIZE_MAX / n)
        return VSH_ERR_OVERFLOW;
    n *= nz;
    if (n > (SIZE_MAX - VSH_NVOL_HEADER_BYTES) / 4u)
        return VSH_ERR_OVERFLOW;
    *voxels = n;
    return VSH_OK;
}

vsh_status vsh_nvol_parse_header(const uint8_t header[VSH_NVOL_HEADER_BYTES], size_t file_bytes,
                                 vsh_nvol_info *info)
{
    vsh_nvol_info in;
    vsh_status st;
    int i;
    if (header == NULL || info == NULL)
        return VSH_ERR_NULL;
    if (file_bytes < VSH_NVOL_HEADER_BYTES)
        return VSH_ERR_SIZE;
    for (i = 0; i < 7; ++i)
        if (header[i] != magic[i])
            return VSH_ERR_RANGE;
    if ((header[7] != 1u && header[7] != 2u) || header[8] > 1u || header[9] != 1u)
        return VSH_ERR_RANGE;
    in.version = header[7];
    in.spacing[0] = get_be16(header + 10);
    in.spacing[1] = get_be16(header + 28);
    in.spacing[2] = get_be16(header + 30);
    for (i = 0; i < 3; ++i)
        if ((in.version == 1u) != (in.spacing[i] == 0u)) /* version 1: reserved zeros; 2: every spacing set */
            return VSH_ERR_RANGE;
    in.byte_order = header[8];
    in.nx = get_be32(header + 12);
    in.ny = get_be32(header + 16);
    in.nz = get_be32(header + 20);
    in.checksum = get_be32(header + 24);
    st = count_voxels(in.nx, in.ny, in.nz, &in.voxels);
    if (st != VSH_OK)
        return st;
    if (file_bytes - VSH_NVOL_HEADER_BYTES != in.voxels * 4u)
        return VSH_ERR_SIZE;
    *info = in;
    return VSH_OK;
}

vsh_status vsh_nvol_decode(const vsh_nvol_info *info, const uint8_t *payload, size_t payload_bytes, size_t first,
                           size_t count, uint32_t *out, size_t out_bytes)
{
    size_t i, voxels;
    if (info == NULL || payload == NULL || out == NULL)
        return VSH_ERR_NULL;
    /* The info may not come from vsh_nvol_parse_header: its byte order and its voxel count
       (which bounds 4 * (first + count), so the offset cannot wrap) are checked again. */
    if (info->byte_order > 1u)
        return VSH_ERR_RANGE;
    if (count_voxels(info->nx, info->ny, info->nz, &voxels) != VSH_OK || voxels != info->voxels)
        return VSH_ERR_RANGE;
    if (first > info->voxels || count > info->voxels - first)
        return VSH_ERR_RANGE;
    /* compared in words (first + count <= voxels cannot wrap), so no byte count is multiplied */
    if (payload_bytes / 4u < first + count || out_bytes / 4u < count)
        return VSH_ERR_SIZE;
    payload += first * 4u;
    for (i = 0; i < count; ++i, payload += 4) {
        if (info->byte_order == VSH_NVOL_BIG_ENDIAN)
            out[i] = get_be32(payload);
        else
            out[i] = ((uint32_t)payload[3] << 24) | ((uint32_t)payload[2] << 16) | ((uint32_t)payload[1] << 8)
                   | (uint32_t)payload[0];
    }
    return VSH_OK;
}

/* Version 1 with spacing NULL (zeros in its place), else version 2. */
static vsh_status make_header(uint32_t nx, uint32_t ny, uint32_t nz, uint32_t byte_order, const uint16_t *spacing,
                              const uint32_t *words, size_t word_count, uint8_t header[VSH_NVOL_HEADER_BYTES])
{
    size_t voxels;
    vsh_status st;
    int i;
    if (words == NULL || header == NULL)
        return VSH_ERR_NULL;
    if (byte_order > 1u || (spacing != NULL && (spacing[0] == 0u || spacing[1] == 0u || spacing[2] == 0u)))
        return VSH_ERR_RANGE;
    st = count_voxels(nx, ny, nz, &voxels);
    if (st != VSH_OK)
        return st;
    if (word_count < voxels) /* the checksum reads nx ny nz words */
        return VSH_ERR_SIZE;
    for (i = 0; i < 7; ++i)
        header[i] = magic[i];
    header[7] = spacing != NULL ? 2u : 1u;
    header[8] = (uint8_t)byte_order;
    header[9] = 1u;
    put_be16(header + 10, spacing != NULL ? spacing[0] : 0u);
    put_be32(header + 12, nx);
    put_be32(header + 16, ny);
    put_be32(header + 20, nz);
    put_be32(header + 24, vsh_fnv1a_words(VSH_FNV_OFFSET, words, voxels));
    put_be16(header + 28, spacing != NULL ? spacing[1] : 0u);
    put_be16(header + 30, spacing != NULL ? spacing[2] : 0u);
    return VSH_OK;
}

vsh_status vsh_nvol_make_header(uint32_t nx, uint32_t ny, uint32_t nz, uint32_t byte_order,
                                const uint32_t *words, size_t word_count, uint8_t header[VSH_NVOL_HEADER_BYTES])
{
    return make_header(nx, ny, nz, byte_order, NULL, words, word_count, header);
}

vsh_status vsh_nvol_make_header_spaced(uint32_t nx, uint32_t ny, uint32_t nz, uint32_t byte_order,
                                       const uint16_t spacing[3], const uint32_t *words, size_t word_count,
                                       uint8_t header[VSH_NVOL_HEADER_BYTES])
{
    if (spacing == NULL)
        return VSH_ERR_NULL;
    return make_header(nx, ny, nz, byte_order, spacing, words, word_count, header);
}

vsh_status vsh_nvol_encode(uint32_t byte_order, const uint32_t *words, size_t count, uint8_t *out,
                           size_t out_bytes)
{
    size_t i;
    if (words == NULL || out == NULL)
        return VSH_ERR_NULL;
    if (byte_order > 1u)
        return VSH_ERR_RANGE;
    if (count > SIZE_MAX / 4u) /* 4 * count bytes of output must be addressable */
        return VSH_ERR_OVERFLOW;
    if (out_bytes / 4u < count)
        return VSH_ERR_SIZE;
    for (i = 0; i < count; ++i, out += 4) {
        if (byte_order == VSH_NVOL_BIG_ENDIAN) {
            put_be32(out, words[i]);
        } else {
            out[0] = (uint8_t)words[i];
            out[1] = (uint8_t)(words[i] >> 8);
            out[2] = (uint8_t)(words[i] >> 16);
            out[3] = (uint8_t)(words[i] >> 24);
        }
    }
    return VSH_OK;
}
