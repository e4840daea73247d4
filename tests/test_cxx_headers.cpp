// test_cxx_headers.cpp - every public header included from C++ as a user would, with no extern "C" of
// its own: the headers' guards give the C functions C linkage, so these calls link against the C
// library.  (Without the guards the link fails with mangled names.)
#include <cstdint>

#include <volshade.h>
#include <volshade/budget.h>
#include <volshade/host.h>
#include <volshade/nvol.h>
#include <volshade/octa.h>
#include <volshade/plan.h>
#include <volshade/render.h>
#include <volshade/rle.h>
#include <volshade/transfer.h>

// cmocka.h (unlike volshade's headers) declares its functions without C linkage for C++.
extern "C" {
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
}

namespace {

void test_calls_link_and_answer(void **)
{
    assert_string_equal(vsh_status_name(VSH_OK), "VSH_OK");
    assert_string_equal(vsh_layout_name(VSH_LAYOUT_QUARTER), "quarter");
    size_t size = 0;
    assert_int_equal(vsh_tables_size(VSH_LAYOUT_QUARTER, &size), VSH_OK);
    assert_int_equal(size, VSH_QUARTER_ENTRIES * sizeof(vsh_q14));
    assert_int_equal(vsh_material_table_size(1, &size), VSH_OK);
    uint32_t rows = 0;
    assert_int_equal(vsh_material_table_rows(1, &rows), VSH_OK);
    assert_int_equal(size, rows * VSH_MATERIAL_ROW_WORDS * sizeof(uint32_t));
    vsh_light light;
    assert_int_equal(vsh_light_from_vector(0, 0, 1, &light), VSH_OK);
    assert_int_equal(vsh_light_from_vector(0, 0, 0, &light), VSH_ERR_ZERO);
    size_t bytes = 0;
    assert_int_equal(vsh_rle_bound(8, 8, 8, VSH_RLE_BOTH, &bytes), VSH_OK);
    assert_true(bytes > 0);
    assert_true(vsh_budget_bytes() > 0);
    assert_int_equal(vsh_trad_float_materials_size(0, &size), VSH_ERR_RANGE);
}

} // namespace

int main()
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_calls_link_and_answer)};
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
