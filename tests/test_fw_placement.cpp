// test_fw_placement.cpp - fwcheck's console reader and placement rule (tools/firmware/fw_console.cpp, fw_placement.cpp) on made-up placement lines.
#include <fstream>
#include <functional>
#include <string>

#include "support/tool_test.hpp"

#include "base/error.hpp"
#include "fw_console.hpp"
#include "fw_placement.hpp"

using namespace vsh;

namespace {

// The R3000 ROM image's line of 25 December (docs/firmware-boot.md): quarter tables at T, the 8
// padded material rows 16,384 bytes before them in set space, the streams at the window's start
// T + 33,344 (mod 64 KiB); the window is 15,808 bytes long.
const char *const kWay = "way=65536";
const char *const kTables = "tables=0x80109a00+33282";
const char *const kMaterials = "materials=0x80405a00+16384";

std::string line_with(const std::string &streams, const std::string &calls = "calls=180",
                      const std::string &materials = kMaterials)
{
    return std::string("placement ") + kWay + " " + kTables + " " + materials + " " + streams + " " + calls;
}

// The log of `lines` read back; the Error's text when reading or checking it throws, else the
// pass line's summary prefixed with "ok: ".
std::string verdict(const vsh_test::TempDir &dir, const std::string &lines)
{
    const std::string path = dir.file("console.log");
    {
        std::ofstream out(path);
        out << lines << "\n";
        assert_true(static_cast<bool>(out));
    }
    try {
        const FwConsole c = read_fw_console(path);
        return "ok: " + check_placement(path, c);
    } catch (const Error &e) {
        return e.what();
    }
}

void expect_has(const std::string &got, const std::string &want)
{
    if (got.find(want) == std::string::npos)
        fail_msg("expected \"%s\" in \"%s\"", want.c_str(), got.c_str());
}

void test_the_boots_line_passes(void **)
{
    vsh_test::TempDir dir("fw_placement_ok");
    const std::string v = verdict(dir, line_with("streams=0x80421c40+7800"));
    expect_has(v, "ok: placement checked (materials at -16384, streams of 180 calls: 7800 B in the 15808 B window "
                  "at +33344 of every 65536 B from the tables)");
}

void test_window_edges(void **)
{
    vsh_test::TempDir dir("fw_placement_edges");
    // ending exactly at the window's end (33,344 + 15,808 - 7,800 = 41,352 from T) is in
    expect_has(verdict(dir, line_with("streams=0x80423b88+7800")), "ok: ");
    // 4 bytes further is out, and so is 64 bytes before the window's start
    expect_has(verdict(dir, line_with("streams=0x80423b8c+7800")),
               "the shade streams [set offset 41356 + 7800) from the tables leave the window [33344 + 15808)");
    expect_has(verdict(dir, line_with("streams=0x80421c00+7800")),
               "the shade streams [set offset 33280 + 7800) from the tables leave the window [33344 + 15808)");
    // the same extent one way (64 KiB) later is in the same sets: in
    expect_has(verdict(dir, line_with("streams=0x80431c40+7800")), "ok: ");
    // an extent longer than the window cannot fit anywhere
    expect_has(verdict(dir, line_with("streams=0x80421c40+15812")), "leave the window [33344 + 15808)");
}

void test_rule_breaks(void **)
{
    vsh_test::TempDir dir("fw_placement_rule");
    expect_has(verdict(dir, line_with("streams=0x80421c40+7800", "calls=0")), "placement: no shade call was seen");
    expect_has(verdict(dir, line_with("streams=0x00000000+0", "calls=0")), "placement: no shade call was seen");
    expect_has(verdict(dir, line_with("streams=0x80421c40+7800", "calls=180", "materials=0x80405a40+16384")),
               "the material table is at set offset 49216 from the tables, not 49152 (just before them)");
    expect_has(verdict(dir, "placement way=65000 tables=0x80109a00+33282 materials=0x80405a00+16384 "
                            "streams=0x80421c40+7800 calls=180"),
               "way 65000 is not a power of two");
    expect_has(verdict(dir, "demo ok"), "no placement line");
}

void test_malformed_lines(void **)
{
    vsh_test::TempDir dir("fw_placement_parse");
    const std::string ok = line_with("streams=0x80421c40+7800");
    // no calls= field, something after it, the format before the extent (voxels= / colours=), twice
    const std::string no_calls = std::string("placement ") + kWay + " " + kTables + " " + kMaterials +
                                 " streams=0x80421c40+7800";
    for (const std::string &bad : {no_calls, ok + " moved",
                                   std::string("placement ") + kWay + " " + kTables + " " + kMaterials +
                                       " voxels=0x80421c40+3900 colours=0x80422b80+3900",
                                   ok + "\n" + ok}) {
        const std::string v = verdict(dir, bad);
        if (v.rfind("ok: ", 0) == 0)
            fail_msg("accepted \"%s\"", bad.c_str());
    }
    expect_has(verdict(dir, ok + " moved"), "placement line ends in \"moved\"");
    expect_has(verdict(dir, ok + "\n" + ok), "a second placement line");
}

} // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_the_boots_line_passes),
        cmocka_unit_test(test_window_edges),
        cmocka_unit_test(test_rule_breaks),
        cmocka_unit_test(test_malformed_lines),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
