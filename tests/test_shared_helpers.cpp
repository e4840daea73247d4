// test_shared_helpers.cpp - the host tool's helpers written once for several users: file order and folder lists, the library's parameter structs, the thread clock, the MIPS target's flags.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "cli/target_options.hpp"

#include "support/tool_test.hpp"

#include "base/error.hpp"
#include "base/file_order.hpp"
#include "base/library_params.hpp"
#include "base/thread_clock.hpp"

using namespace vsh;

namespace {

// The Error's subject and text of f(); empty subject when nothing is thrown.
std::pair<std::string, std::string> error_of(const std::function<void()> &f)
{
    try {
        f();
    } catch (const Error &e) {
        return {e.subject(), e.what()};
    }
    return {};
}

void touch(const std::string &path)
{
    std::ofstream out(path);
    out << "x";
    assert_true(static_cast<bool>(out));
}

void test_natural_name_less(void **)
{
    // Only the file names are compared: the folders would order these the other way.
    assert_true(natural_name_less("/z/slice2.png", "/a/slice10.png"));
    assert_false(natural_name_less("/a/slice10.png", "/z/slice2.png"));
    assert_true(natural_name_less("b/img_009", "a/img_10"));
    assert_false(natural_name_less("a/same", "b/same"));
    // The same as natural_less of the bare names.
    assert_true(natural_name_less("x/a2", "y/a10") == natural_less("a2", "a10"));
}

void test_list_folder(void **)
{
    vsh_test::TempDir dir("helpers_list");
    for (const char *name : {"s10.dat", "s2.dat", "s1.dat", ".hidden.dat", "note.txt"})
        touch(dir.file(name));
    std::filesystem::create_directory(dir.path / "s3.dat");

    // Every entry but the hidden one, in natural order (s2 before s10, the folder included).
    const std::vector<std::string> all = list_folder(dir.path.string(), [](const auto &) { return true; });
    const std::vector<std::string> want_all = {dir.file("note.txt"), dir.file("s1.dat"), dir.file("s2.dat"),
                                               dir.file("s3.dat"), dir.file("s10.dat")};
    assert_true(all == want_all);

    // keep() decides: regular .dat files only.
    const std::vector<std::string> dat = list_folder(dir.path.string(), [](const std::filesystem::directory_entry &e) {
        std::error_code ec;
        return e.is_regular_file(ec) && e.path().extension() == ".dat";
    });
    const std::vector<std::string> want_dat = {dir.file("s1.dat"), dir.file("s2.dat"), dir.file("s10.dat")};
    assert_true(dat == want_dat);

    // A folder that is not there: an error naming it.
    const std::string missing = dir.file("absent");
    const auto e = error_of([&] { list_folder(missing, [](const auto &) { return true; }); });
    assert_string_equal(e.first.c_str(), missing.c_str());
    assert_non_null(std::strstr(e.second.c_str(), "cannot list the folder"));
}

void test_normalize_params(void **)
{
    const std::vector<uint8_t> classify = {0, 1, 2, 3};
    const std::array<uint16_t, 3> weights = {256, 512, 128};
    const vsh_normalize_params p = normalize_params(classify, 4, weights, 3);
    assert_ptr_equal(p.classify, classify.data());
    assert_int_equal(p.classify_shift, 4);
    assert_int_equal(p.weight_q8[0], 256);
    assert_int_equal(p.weight_q8[1], 512);
    assert_int_equal(p.weight_q8[2], 128);
    assert_int_equal(p.mag_shift, 3);
}

// The UQ1.15 value of k by the definition: nearest multiple of 2^-15 of k clamped to [0, 1].
long uq15_reference(double k)
{
    const double c = k < 0.0 ? 0.0 : k > 1.0 ? 1.0 : k;
    return std::lround(c * 32768.0);
}

void test_library_material(void **)
{
    const double ks[] = {0.0, 0.1, 0.15, 0.5, 0.85, 0.9, 1.0, -0.25, 1.5, 1.0 / 3.0};
    for (double ka : ks)
        for (double kd : ks) {
            const vsh_material m = library_material(ka, kd, 10, 20, 30, 40);
            assert_int_equal(m.ka, uq15_reference(ka));
            assert_int_equal(m.kd, uq15_reference(kd));
            assert_true(m.ka <= VSH_UQ15_ONE && m.kd <= VSH_UQ15_ONE);
            assert_int_equal(m.r, 10);
            assert_int_equal(m.g, 20);
            assert_int_equal(m.b, 30);
            assert_int_equal(m.a, 40);
        }
    // ka + kd above one is kept as given: reducing kd is the caller's choice.
    const vsh_material full = library_material(1.0, 1.0, 0, 0, 0, 0);
    assert_int_equal(full.ka, VSH_UQ15_ONE);
    assert_int_equal(full.kd, VSH_UQ15_ONE);
}

void test_thread_cpu_seconds(void **)
{
    const double t0 = thread_cpu_seconds();
    assert_true(t0 >= 0.0);
    // Busy work until the clock has moved on by at least a millisecond (bounded, so a broken
    // clock fails instead of hanging).
    volatile uint32_t sink = 1;
    double t1 = t0;
    for (long i = 0; i < 2000000000L && t1 - t0 < 1e-3; ++i) {
        sink = sink * 1664525u + 1013904223u;
        if ((i & 0xffff) == 0)
            t1 = thread_cpu_seconds();
    }
    assert_true(t1 - t0 >= 1e-3);
    assert_true(t1 - t0 < 60.0);
}

void test_target_options(void **)
{
    int jobs = 2;
    std::string build = "build", cross = "mips-linux-gnu-", qemu = "qemu-mips";
    CLI::App app("test");
    add_target_options(&app, jobs, build, cross, qemu);
    const char *argv[] = {"test", "--jobs", "5", "--build", "b2", "--cross", "mipsel-", "--qemu", "q"};
    app.parse(int(sizeof argv / sizeof argv[0]), argv);
    assert_int_equal(jobs, 5);
    assert_string_equal(build.c_str(), "b2");
    assert_string_equal(cross.c_str(), "mipsel-");
    assert_string_equal(qemu.c_str(), "q");
    // The help shows each flag with its default.
    const std::string help = app.help();
    for (const char *flag : {"--jobs", "--build", "--cross", "--qemu"})
        assert_non_null(std::strstr(help.c_str(), flag));

    const TargetConfig tc = target_config(build, cross, qemu, jobs);
    assert_string_equal(tc.build.string().c_str(), "b2");
    assert_string_equal(tc.cross.c_str(), "mipsel-");
    assert_string_equal(tc.qemu.c_str(), "q");
    assert_int_equal(tc.jobs, 5);

    check_jobs(1);
    check_jobs(64);
    for (int bad : {0, -1, 65}) {
        const auto e = error_of([&] { check_jobs(bad); });
        assert_string_equal(e.first.c_str(), "--jobs");
        assert_string_equal(e.second.c_str(), ("must be 1 .. 64, got " + std::to_string(bad)).c_str());
    }
}

} // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_natural_name_less), cmocka_unit_test(test_list_folder),
        cmocka_unit_test(test_normalize_params),  cmocka_unit_test(test_library_material),
        cmocka_unit_test(test_thread_cpu_seconds), cmocka_unit_test(test_target_options),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
