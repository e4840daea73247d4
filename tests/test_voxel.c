/* test_voxel.c - the normalized voxel word and the RGBA8 word: field round trips and exact bit positions. */
#include "support/testutil.h"

#include <stdio.h>

#include "volshade.h"

#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
#define HOST_BIG_ENDIAN 1
#else
#define HOST_BIG_ENDIAN 0
#endif

/* Each field alone, every value: it lands in exactly the bits voxel.h draws
 * (material 31..24, magnitude 23..16, phi 15..8, theta 7..0) and reads back. */
static void test_voxel_fields_exhaustive(void **state)
{
    (void)state;
    tu_tally t;
    tu_tally_init(&t, "voxel: each field alone, all 256 values");
    for (uint32_t v = 0; v < 256u; v++) {
        uint32_t w;
        w = vsh_voxel_pack(v, 0, 0, 0);
        TU_CHECK(&t, w == v << 24, "material %u -> 0x%08x", v, w);
        TU_CHECK(&t, vsh_voxel_material(w) == v && vsh_voxel_magnitude(w) == 0 && vsh_voxel_phi(w) == 0
                         && vsh_voxel_theta(w) == 0, "material %u unpack", v);
        w = vsh_voxel_pack(0, v, 0, 0);
        TU_CHECK(&t, w == v << 16, "magnitude %u -> 0x%08x", v, w);
        TU_CHECK(&t, vsh_voxel_magnitude(w) == v && vsh_voxel_material(w) == 0 && vsh_voxel_phi(w) == 0
                         && vsh_voxel_theta(w) == 0, "magnitude %u unpack", v);
        w = vsh_voxel_pack(0, 0, v, 0);
        TU_CHECK(&t, w == v << 8, "phi %u -> 0x%08x", v, w);
        TU_CHECK(&t, vsh_voxel_phi(w) == v && vsh_voxel_material(w) == 0 && vsh_voxel_magnitude(w) == 0
                         && vsh_voxel_theta(w) == 0, "phi %u unpack", v);
        w = vsh_voxel_pack(0, 0, 0, v);
        TU_CHECK(&t, w == v, "theta %u -> 0x%08x", v, w);
        TU_CHECK(&t, vsh_voxel_theta(w) == v && vsh_voxel_material(w) == 0 && vsh_voxel_magnitude(w) == 0
                         && vsh_voxel_phi(w) == 0, "theta %u unpack", v);
    }
    tu_tally_done(&t);
}

/* The documented shift macros agree with the drawing. */
static void test_voxel_shift_constants(void **state)
{
    (void)state;
    assert_int_equal(VSH_VOXEL_MATERIAL_SHIFT, 24);
    assert_int_equal(VSH_VOXEL_MAGNITUDE_SHIFT, 16);
    assert_int_equal(VSH_VOXEL_PHI_SHIFT, 8);
    assert_int_equal(VSH_VOXEL_THETA_SHIFT, 0);
    assert_int_equal(VSH_VOXEL_FIELD_MASK, 0xFFu);
    assert_int_equal(VSH_NORMAL_CODES, 65536u);
}

/* Random combinations round-trip; every word reassembles bit for bit; the
 * normal code is (phi << 8) | theta. */
static void test_voxel_random_combinations(void **state)
{
    (void)state;
    tu_rng r;
    tu_seed(&r, 0x766F78656Cu);
    tu_tally t;
    tu_tally_init(&t, "voxel: 1e6 random words pack(unpack(w)) == w");
    for (int i = 0; i < 1000000; i++) {
        uint32_t w = (uint32_t)tu_next(&r);
        uint32_t m = vsh_voxel_material(w), g = vsh_voxel_magnitude(w);
        uint32_t p = vsh_voxel_phi(w), th = vsh_voxel_theta(w);
        TU_CHECK(&t, m == (w >> 24) && g == ((w >> 16) & 0xFFu) && p == ((w >> 8) & 0xFFu) && th == (w & 0xFFu),
                 "unpack 0x%08x", w);
        TU_CHECK(&t, vsh_voxel_pack(m, g, p, th) == w, "repack 0x%08x", w);
        TU_CHECK(&t, vsh_voxel_normal_code(w) == ((p << 8) | th), "normal code 0x%08x", w);
    }
    tu_tally_done(&t);
}

/* Bits above a field's 8 are masked off, not spilled into the neighbour. */
static void test_voxel_pack_masks_inputs(void **state)
{
    (void)state;
    assert_int_equal(vsh_voxel_pack(0x1FFu, 0, 0, 0), 0xFF000000u);
    assert_int_equal(vsh_voxel_pack(0, 0x1FFu, 0, 0), 0x00FF0000u);
    assert_int_equal(vsh_voxel_pack(0, 0, 0x1FFu, 0), 0x0000FF00u);
    assert_int_equal(vsh_voxel_pack(0, 0, 0, 0x1FFu), 0x000000FFu);
    assert_int_equal(vsh_voxel_pack(0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu), 0xFFFFFFFFu);
    assert_int_equal(vsh_voxel_pack(0x12u, 0x34u, 0x56u, 0x78u), 0x12345678u);
}

/* RGBA: R bits 0..7, G 8..15, B 16..23, A 24..31, on the value. */
static void test_rgba_layout(void **state)
{
    (void)state;
    assert_int_equal(vsh_rgba_pack(0x11u, 0x22u, 0x33u, 0x44u), 0x44332211u);
    assert_int_equal(vsh_rgba_pack(0x1FFu, 0, 0, 0), 0x000000FFu);
    assert_int_equal(vsh_rgba_pack(0, 0, 0, 0x1FFu), 0xFF000000u);
    tu_tally t;
    tu_tally_init(&t, "rgba: every channel value alone and random words");
    for (uint32_t v = 0; v < 256u; v++) {
        TU_CHECK(&t, vsh_rgba_pack(v, 0, 0, 0) == v && vsh_rgba_r(v) == v, "r %u", v);
        TU_CHECK(&t, vsh_rgba_pack(0, v, 0, 0) == v << 8 && vsh_rgba_g(v << 8) == v, "g %u", v);
        TU_CHECK(&t, vsh_rgba_pack(0, 0, v, 0) == v << 16 && vsh_rgba_b(v << 16) == v, "b %u", v);
        TU_CHECK(&t, vsh_rgba_pack(0, 0, 0, v) == v << 24 && vsh_rgba_a(v << 24) == v, "a %u", v);
    }
    tu_rng r;
    tu_seed(&r, 0x72676261u);
    for (int i = 0; i < 100000; i++) {
        uint32_t c = (uint32_t)tu_next(&r);
        TU_CHECK(&t, vsh_rgba_pack(vsh_rgba_r(c), vsh_rgba_g(c), vsh_rgba_b(c), vsh_rgba_a(c)) == c, "0x%08x", c);
    }
    tu_tally_done(&t);
    /* On a little-endian host the bytes in memory read R, G, B, A. */
    uint32_t w = vsh_rgba_pack(1, 2, 3, 4);
    const unsigned char *b = (const unsigned char *)&w;
    if (!HOST_BIG_ENDIAN) {
        assert_int_equal(b[0], 1);
        assert_int_equal(b[1], 2);
        assert_int_equal(b[2], 3);
        assert_int_equal(b[3], 4);
    } else {
        assert_int_equal(b[0], 4);
        assert_int_equal(b[3], 1);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_voxel_fields_exhaustive),
        cmocka_unit_test(test_voxel_shift_constants),
        cmocka_unit_test(test_voxel_random_combinations),
        cmocka_unit_test(test_voxel_pack_masks_inputs),
        cmocka_unit_test(test_rgba_layout),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
