/* test_nvol.c - the normalized-volume file format (.vshn): header bytes, FNV-1a, byte orders, parse errors. */
#include "support/testutil.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "volshade.h"
#include "volshade/nvol.h"

/* FNV-1a, 32 bits, over bytes: the published algorithm, written out. */
static uint32_t fnv1a_bytes(uint32_t h, const uint8_t *p, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        h ^= p[i];
        h *= 16777619u;
    }
    return h;
}

static uint32_t ref_hash_words(const uint32_t *w, size_t n)
{
    uint32_t h = 2166136261u;
    for (size_t i = 0; i < n; i++) {
        uint8_t b[4] = {(uint8_t)(w[i] >> 24), (uint8_t)(w[i] >> 16), (uint8_t)(w[i] >> 8), (uint8_t)w[i]};
        h = fnv1a_bytes(h, b, 4);
    }
    return h;
}

static uint32_t be32(const uint8_t *p)
{
    return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
}

static void test_fnv(void **state)
{
    (void)state;
    /* the oracle itself, on the published test vectors */
    assert_int_equal(fnv1a_bytes(2166136261u, (const uint8_t *)"", 0), 0x811C9DC5u);
    assert_int_equal(fnv1a_bytes(2166136261u, (const uint8_t *)"a", 1), 0xE40C292Cu);
    assert_int_equal(fnv1a_bytes(2166136261u, (const uint8_t *)"foobar", 6), 0xBF9CF968u);
    assert_int_equal(VSH_FNV_OFFSET, 2166136261u);
    tu_rng r;
    tu_seed(&r, 0x666E76u);
    uint32_t w[1000];
    for (int i = 0; i < 1000; i++) w[i] = (uint32_t)tu_next(&r);
    assert_int_equal(vsh_fnv1a_words(VSH_FNV_OFFSET, w, 0), VSH_FNV_OFFSET);
    for (size_t n = 0; n <= 1000; n += 37) {
        assert_int_equal(vsh_fnv1a_words(VSH_FNV_OFFSET, w, n), ref_hash_words(w, n));
        /* continuation */
        uint32_t h = vsh_fnv1a_words(VSH_FNV_OFFSET, w, n / 3);
        assert_int_equal(vsh_fnv1a_words(h, w + n / 3, n - n / 3), ref_hash_words(w, n));
    }
    /* "abcd" as one word, most significant byte first */
    uint32_t abcd = 0x61626364u;
    assert_int_equal(vsh_fnv1a_words(VSH_FNV_OFFSET, &abcd, 1), fnv1a_bytes(2166136261u, (const uint8_t *)"abcd", 4));
}

static void test_header_bytes_and_parse(void **state)
{
    (void)state;
    const uint32_t nx = 5, ny = 3, nz = 2;
    const size_t n = nx * ny * nz;
    uint32_t w[30];
    for (size_t i = 0; i < n; i++) w[i] = 0x01020304u * (uint32_t)(i + 1) ^ 0xA5000000u;
    for (uint32_t order = 0; order < 2; order++) {
        uint8_t h[VSH_NVOL_HEADER_BYTES];
        memset(h, 0xEE, sizeof h);
        assert_int_equal(vsh_nvol_make_header(nx, ny, nz, order, w, n, h), VSH_OK);
        assert_memory_equal(h, "VSHNVOL\x01", 8);
        assert_int_equal(h[8], order);
        assert_int_equal(h[9], 1);
        assert_int_equal(h[10], 0);
        assert_int_equal(h[11], 0);
        assert_int_equal(be32(h + 12), nx);
        assert_int_equal(be32(h + 16), ny);
        assert_int_equal(be32(h + 20), nz);
        assert_int_equal(be32(h + 24), ref_hash_words(w, n));
        assert_int_equal(be32(h + 28), 0);
        vsh_nvol_info info;
        assert_int_equal(vsh_nvol_parse_header(h, 32u + 4u * n, &info), VSH_OK);
        assert_int_equal(info.nx, nx);
        assert_int_equal(info.ny, ny);
        assert_int_equal(info.nz, nz);
        assert_int_equal(info.byte_order, order);
        assert_int_equal(info.checksum, ref_hash_words(w, n));
        assert_int_equal(info.voxels, n);
        /* payload: each word in the stated order, and back */
        uint8_t pay[120];
        assert_int_equal(vsh_nvol_encode(order, w, n, pay, 4u * n), VSH_OK);
        for (size_t i = 0; i < n; i++) {
            uint32_t be = be32(pay + 4 * i);
            uint32_t le = (uint32_t)pay[4 * i] | (uint32_t)pay[4 * i + 1] << 8 | (uint32_t)pay[4 * i + 2] << 16 |
                          (uint32_t)pay[4 * i + 3] << 24;
            assert_int_equal(order == VSH_NVOL_BIG_ENDIAN ? be : le, w[i]);
        }
        uint32_t back[30];
        for (size_t first = 0; first < n; first += 7) {
            size_t cnt = n - first < 9 ? n - first : 9;
            memset(back, 0, sizeof back);
            /* the payload cut just after the last word asked for is enough */
            assert_int_equal(vsh_nvol_decode(&info, pay, 4u * (first + cnt), first, cnt, back, 4u * cnt), VSH_OK);
            assert_memory_equal(back, w + first, cnt * 4u);
        }
        assert_int_equal(vsh_nvol_decode(&info, pay, 4u * n, n - 2u, 3, back, sizeof back),
                         VSH_ERR_RANGE); /* past the volume */
        assert_int_equal(vsh_nvol_decode(NULL, pay, 4u * n, 0, 1, back, sizeof back), VSH_ERR_NULL);
        assert_int_equal(vsh_nvol_decode(&info, NULL, 4u * n, 0, 1, back, sizeof back), VSH_ERR_NULL);
        assert_int_equal(vsh_nvol_decode(&info, pay, 4u * n, 0, 1, NULL, sizeof back), VSH_ERR_NULL);
        /* short buffers: SIZE, and guard words around the output keep their value */
        for (size_t cut = 0; cut < 4u * n; cut += 3u) {
            uint32_t guard[32];
            const size_t words_in = n < 30u ? n : 30u;
            for (size_t i = 0; i < 32u; i++)
                guard[i] = 0xC0FFEE00u + (uint32_t)i;
            /* the payload one byte (or more) short of the words asked for */
            assert_int_equal(vsh_nvol_decode(&info, pay, cut, 0, cut / 4u + 1u, guard + 1, 4u * words_in),
                             VSH_ERR_SIZE);
            /* the output one byte short */
            assert_int_equal(vsh_nvol_decode(&info, pay, 4u * n, 0, words_in, guard + 1, 4u * words_in - 1u),
                             VSH_ERR_SIZE);
            for (size_t i = 0; i < 32u; i++)
                assert_int_equal(guard[i], 0xC0FFEE00u + (uint32_t)i);
        }
        {
            uint8_t enc[4 + 120 + 4];
            memset(enc, 0x5A, sizeof enc);
            assert_int_equal(vsh_nvol_encode(order, w, n, enc + 4, 4u * n - 1u), VSH_ERR_SIZE);
            for (size_t i = 0; i < sizeof enc; i++)
                assert_int_equal(enc[i], 0x5A);
            assert_int_equal(vsh_nvol_encode(order, w, n, enc + 4, 4u * n), VSH_OK);
            assert_memory_equal(enc + 4, pay, 4u * n);
            for (size_t i = 4u + 4u * n; i < sizeof enc; i++)
                assert_int_equal(enc[i], 0x5A); /* not a byte past 4 n */
            for (size_t i = 0; i < 4u; i++)
                assert_int_equal(enc[i], 0x5A);
        }

        /* parse errors */
        assert_int_equal(vsh_nvol_parse_header(NULL, 32u + 4u * n, &info), VSH_ERR_NULL);
        assert_int_equal(vsh_nvol_parse_header(h, 32u + 4u * n, NULL), VSH_ERR_NULL);
        assert_int_equal(vsh_nvol_parse_header(h, 32u + 4u * n - 1u, &info), VSH_ERR_SIZE);
        assert_int_equal(vsh_nvol_parse_header(h, 32u + 4u * n + 4u, &info), VSH_ERR_SIZE);
        assert_int_equal(vsh_nvol_parse_header(h, 0, &info), VSH_ERR_SIZE);
        static const struct {
            unsigned at;
            uint8_t value;
        } bad[] = {{0, 'X'}, {6, 'X'}, {7, 0x02}, {7, 0x03}, {7, 0x00}, {8, 2}, {9, 0}, {9, 2}, {10, 1}, {11, 1},
                   {28, 1}, {31, 1}, {15, 0}}; /* 7 = 2: version 2 with zero spacings; the last: nx = 0 (5 was in byte 15) */
        for (unsigned b = 0; b < sizeof bad / sizeof bad[0]; b++) {
            uint8_t hh[VSH_NVOL_HEADER_BYTES];
            memcpy(hh, h, sizeof hh);
            hh[bad[b].at] = bad[b].value;
            vsh_status st = vsh_nvol_parse_header(hh, 32u + 4u * n, &info);
            if (st != VSH_ERR_RANGE) printf("  header byte %u = 0x%02x: status %d\n", bad[b].at, bad[b].value, st);
            assert_int_equal(st, VSH_ERR_RANGE);
        }
    }
}

/* Version 2: the spacing in bytes 10-11, 28-29, 30-31, big-endian; every one non-zero. */
static void test_version2_spacing(void **state)
{
    (void)state;
    uint32_t w[6] = {9, 8, 7, 6, 5, 4};
    const uint16_t sp[3] = {20906, 0x0102, 32768};
    uint8_t h[VSH_NVOL_HEADER_BYTES], v1[VSH_NVOL_HEADER_BYTES];
    vsh_nvol_info info;
    assert_int_equal(vsh_nvol_make_header_spaced(3, 2, 1, VSH_NVOL_LITTLE_ENDIAN, sp, w, 6, h), VSH_OK);
    assert_memory_equal(h, "VSHNVOL\x02", 8);
    assert_int_equal(h[10], 20906 >> 8);
    assert_int_equal(h[11], 20906 & 0xFF);
    assert_int_equal(h[28], 0x01);
    assert_int_equal(h[29], 0x02);
    assert_int_equal(h[30], 0x80);
    assert_int_equal(h[31], 0x00);
    assert_int_equal(vsh_nvol_parse_header(h, 32u + 24u, &info), VSH_OK);
    assert_int_equal(info.version, 2);
    assert_int_equal(info.spacing[0], 20906);
    assert_int_equal(info.spacing[1], 0x0102);
    assert_int_equal(info.spacing[2], 32768);
    assert_int_equal(info.checksum, ref_hash_words(w, 6));
    /* the rest of the header is version 1's */
    assert_int_equal(vsh_nvol_make_header(3, 2, 1, VSH_NVOL_LITTLE_ENDIAN, w, 6, v1), VSH_OK);
    for (unsigned i = 0; i < VSH_NVOL_HEADER_BYTES; i++)
        if (i != 7 && i != 10 && i != 11 && i < 28) assert_int_equal(h[i], v1[i]);
    assert_int_equal(vsh_nvol_parse_header(v1, 32u + 24u, &info), VSH_OK);
    assert_int_equal(info.version, 1);
    assert_int_equal(info.spacing[0] | info.spacing[1] | info.spacing[2], 0);
    /* a zero spacing in version 2 is refused, writing and reading */
    for (unsigned at = 0; at < 3; at++) {
        uint16_t z[3] = {sp[0], sp[1], sp[2]};
        uint8_t hh[VSH_NVOL_HEADER_BYTES];
        static const unsigned pos[3] = {10, 28, 30};
        z[at] = 0;
        memset(hh, 0x5A, sizeof hh);
        assert_int_equal(vsh_nvol_make_header_spaced(3, 2, 1, 0, z, w, 6, hh), VSH_ERR_RANGE);
        assert_int_equal(hh[0], 0x5A); /* nothing written */
        memcpy(hh, h, sizeof hh);
        hh[pos[at]] = hh[pos[at] + 1] = 0;
        assert_int_equal(vsh_nvol_parse_header(hh, 32u + 24u, &info), VSH_ERR_RANGE);
    }
    assert_int_equal(vsh_nvol_make_header_spaced(3, 2, 1, 0, NULL, w, 6, h), VSH_ERR_NULL);
}

static void test_make_and_overflow_errors(void **state)
{
    (void)state;
    uint32_t w[4] = {1, 2, 3, 4};
    uint8_t h[VSH_NVOL_HEADER_BYTES];
    assert_true(vsh_nvol_make_header(2, 2, 1, 2, w, 4, h) < 0);
    assert_true(vsh_nvol_make_header(0, 2, 1, 0, w, 4, h) < 0);
    assert_true(vsh_nvol_make_header(2, 2, 1, 0, NULL, 4, h) < 0);
    assert_true(vsh_nvol_make_header(2, 2, 1, 0, w, 4, NULL) < 0);
    assert_int_equal(vsh_nvol_encode(2, w, 4, h, sizeof h), VSH_ERR_RANGE);
    assert_int_equal(vsh_nvol_encode(0, NULL, 4, h, sizeof h), VSH_ERR_NULL);
    assert_int_equal(vsh_nvol_encode(0, w, 4, NULL, sizeof h), VSH_ERR_NULL);
    assert_int_equal(vsh_nvol_encode(0, w, 4, h, 15), VSH_ERR_SIZE);
    /* fewer words than the dimensions: SIZE, the header untouched */
    memset(h, 0x5A, sizeof h);
    assert_int_equal(vsh_nvol_make_header(2, 2, 1, 0, w, 3, h), VSH_ERR_SIZE);
    for (size_t i = 0; i < sizeof h; i++)
        assert_int_equal(h[i], 0x5A);
    const uint16_t sp1[3] = {256, 256, 256};
    assert_int_equal(vsh_nvol_make_header_spaced(2, 2, 1, 0, sp1, w, 3, h), VSH_ERR_SIZE);
    assert_int_equal(h[0], 0x5A);
    assert_int_equal(vsh_nvol_make_header(2, 2, 1, 0, w, 4, h), VSH_OK); /* a longer buffer is fine too: */
    uint8_t h5[VSH_NVOL_HEADER_BYTES];
    assert_int_equal(vsh_nvol_make_header(2, 2, 1, 0, w, 5, h5), VSH_OK); /* the first nx ny nz words */
    assert_memory_equal(h, h5, sizeof h);
    /* a header whose payload cannot be addressed */
    assert_int_equal(vsh_nvol_make_header(1, 1, 1, 0, w, 4, h), VSH_OK);
    for (int i = 12; i < 24; i++) h[i] = 0xFF;
    vsh_nvol_info info;
    assert_int_equal(vsh_nvol_parse_header(h, 36, &info), VSH_ERR_OVERFLOW);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fnv),
        cmocka_unit_test(test_header_bytes_and_parse),
        cmocka_unit_test(test_version2_spacing),
        cmocka_unit_test(test_make_and_overflow_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
