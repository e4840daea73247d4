// test_cacheprof.cpp - the cache profiler's placements, region accounting and traced runs against exact compulsory-miss counts, and the plot writer.
#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstddef>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <unistd.h>

// cmocka.h declares its functions without C linkage for C++.
extern "C" {
#include <cmocka.h>
}

#include <OpenImageIO/imageio.h>

#include "base/error.hpp"
#include "cachesim/cacheprof.hpp"
#include "cachesim/cacheprof_report.hpp"
#include "image/plot.hpp"

extern "C" {
#include "vsh_placement.h"
}

using namespace vsh;

namespace {

CacheConfig geometry(uint32_t size, uint32_t line, uint32_t ways, WritePolicy policy = WritePolicy::write_through_no_allocate)
{
    CacheConfig c;
    c.size_bytes = size;
    c.line_bytes = line;
    c.ways = ways;
    c.policy = policy;
    return c;
}

RegionBytes quarter_like(uint64_t stream_bytes)
{
    RegionBytes b{};
    b[index_of(Region::tables)] = VSH_QUARTER_BYTES; // 33,282
    b[index_of(Region::materials)] = 2056;
    b[index_of(Region::voxels)] = stream_bytes;
    b[index_of(Region::output)] = stream_bytes;
    return b;
}

// naive: back to back in allocation order, each region 64-byte aligned.
void test_naive_layout(void **)
{
    const ArenaLayout a(Placement::naive, geometry(65536, 4, 1), quarter_like(4000));
    assert_int_equal(a.address(Region::tables, 0), 0);
    assert_int_equal(a.address(Region::tables, 33280), 33280);
    assert_int_equal(a.address(Region::materials, 0), 33344);  // round_up(33282, 64)
    assert_int_equal(a.address(Region::voxels, 0), 35456);     // round_up(33344 + 2056, 64)
    assert_int_equal(a.address(Region::voxels, 3996), 39452);
    assert_int_equal(a.address(Region::output, 0), 39488);     // round_up(35456 + 4000, 64)
}

// aligned on a 64 KiB direct-mapped cache: materials @0, tables @2112, footprint 35,456 B; the
// streams get the window [35456, 65536) in 8 KiB chunks (the largest power of two within half of
// it), chunk k one way (64 KiB) further on.  No stream address may share a set with resident data,
// and no two offsets may share an address.
void test_aligned_layout(void **)
{
    const CacheConfig cache = geometry(65536, 4, 1);
    const uint64_t stream = 100000;
    const ArenaLayout a(Placement::aligned, cache, quarter_like(stream));
    assert_int_equal(a.address(Region::materials, 0), 0);
    assert_int_equal(a.address(Region::tables, 0), 2112);
    assert_int_equal(a.window_begin(), 35456);
    assert_int_equal(a.window_end(), 65536);
    assert_int_equal(a.address(Region::voxels, 0), 65536 + 35456);
    assert_int_equal(a.address(Region::voxels, 8191), 65536 + 35456 + 8191);
    assert_int_equal(a.address(Region::voxels, 8192), 2 * 65536 + 35456);
    const uint64_t voxel_chunks = (stream + 8191) / 8192; // 13
    assert_int_equal(a.address(Region::output, 0), 65536 + voxel_chunks * 65536 + 35456 + 8192);

    std::set<uint64_t> seen;
    for (Region r : {Region::voxels, Region::output})
        for (uint64_t off = 0; off < stream; off += 4) {
            const uint64_t addr = a.address(r, off);
            const uint64_t set_offset = addr % cache.way_bytes();
            if (set_offset < 35456) {
                std::printf("  %s offset %llu lands at way offset %llu, inside the resident data\n", region_name(r),
                            static_cast<unsigned long long>(off), static_cast<unsigned long long>(set_offset));
                fail();
            }
            assert_true(seen.insert(addr).second);
        }
    for (uint64_t off = 0; off < VSH_QUARTER_BYTES; off += 2)
        assert_true(a.address(Region::tables, off) < 35456);
}

// When the resident data is larger than a way, the streams are squeezed into its last 1 KiB.
void test_aligned_layout_too_big(void **)
{
    RegionBytes b{};
    b[index_of(Region::tables)] = VSH_PAPER128_BYTES;
    b[index_of(Region::materials)] = 4112;
    b[index_of(Region::voxels)] = 1 << 20;
    b[index_of(Region::output)] = 1 << 20;
    const ArenaLayout a(Placement::aligned, geometry(65536, 4, 1), b);
    assert_int_equal(a.window_begin(), 65536 - 1024);
    assert_int_equal(a.window_end(), 65536);
    for (uint64_t off = 0; off < (1 << 20); off += 4) {
        assert_true(a.address(Region::voxels, off) % 65536 >= 65536 - 1024);
        assert_true(a.address(Region::output, off) % 65536 >= 65536 - 1024);
    }
}

// shipped (the firmware's carving, port/vsh_placement.h): tables @0 at a way boundary, the
// materials at the next address past them at set offset -round_up(2056, 64) = -2112, i.e. 63424;
// the streams in [33344, 63424): the aligned window translated by -2112, so no stream word shares a
// set with resident data either.
void test_shipped_layout(void **)
{
    const CacheConfig cache = geometry(65536, 4, 1);
    const uint64_t stream = 100000;
    const ArenaLayout s(Placement::shipped, cache, quarter_like(stream));
    assert_int_equal(s.address(Region::tables, 0), 0);
    assert_int_equal(s.address(Region::materials, 0), 65536 - 2112);
    assert_int_equal(s.window_begin(), 33344);
    assert_int_equal(s.window_end(), 65536 - 2112);
    const ArenaLayout a(Placement::aligned, cache, quarter_like(stream));
    assert_int_equal(a.window_end() - a.window_begin(), s.window_end() - s.window_begin());
    for (Region r : {Region::voxels, Region::output})
        for (uint64_t off = 0; off < stream; off += 4) {
            const uint64_t set_offset = s.address(r, off) % 65536;
            assert_true(set_offset >= 33344 && set_offset < 65536 - 2112);
            // one translation in set space maps aligned onto shipped
            assert_int_equal((a.address(r, off) + 65536 - 2112) % 65536, set_offset);
        }
    assert_int_equal((a.address(Region::materials, 0) + 65536 - 2112) % 65536, s.address(Region::materials, 0) % 65536);
    assert_int_equal((a.address(Region::tables, 0) + 65536 - 2112) % 65536, s.address(Region::tables, 0) % 65536);
}

// The header's rule on its own: the window, the squeezed window, the carving helpers and the check.
void test_placement_rule(void **)
{
    uint32_t begin = 0, length = 0;
    assert_int_equal(vsh_place_round(1), 64);
    assert_int_equal(vsh_place_round(64), 64);
    assert_int_equal(vsh_place_window(65536, 8224, VSH_QUARTER_BYTES, &begin, &length), 1);
    assert_int_equal(begin, 33344);                        // round_up(33282, 64)
    assert_int_equal(length, 65536 - 8256 - 33344);        // 23936
    assert_int_equal(vsh_place_window(65536, 8224, VSH_LUT_BYTES, &begin, &length), 0);
    assert_int_equal(begin, 65536 - 8256 - 1024);          // the last 1 KiB before the materials
    assert_int_equal(length, 1024);
    assert_int_equal(vsh_place_window(1024, 0, 4096, &begin, &length), 0);
    assert_int_equal(begin, 1024 - 256);                   // a quarter of a small way
    assert_int_equal(length, 256);
    const uintptr_t tables = 0x80123440u;                  // any set offset
    const uintptr_t m = vsh_place_materials(0x80400004u, tables, 8224, 65536);
    assert_true(m >= 0x80400004u && m < 0x80400004u + 65536);
    assert_int_equal(vsh_place_offset(m, tables, 65536), 65536 - 8256);
    const uintptr_t ws = vsh_place_stream_base(m + 8224, tables, 112, 33344, 65536);
    assert_int_equal(vsh_place_offset(ws + 112, tables, 65536), 33344);
    assert_true(vsh_place_in_window(ws + 112, 23936, tables, 33344, 23936, 65536));
    assert_false(vsh_place_in_window(ws + 112, 23940, tables, 33344, 23936, 65536));   // one word too many
    assert_false(vsh_place_in_window(ws + 108, 4, tables, 33344, 23936, 65536));       // one word before
    assert_true(vsh_place_in_window(ws + 108, 0, tables, 33344, 23936, 65536));        // empty: in
    // a window that wraps past the way's end
    assert_true(vsh_place_in_window(tables + 65536 - 64, 128, tables, 65536 - 64, 1024, 65536));
}

// A hand-fed bank: regions by host address, per-region counts, distinct lines, the `other` region.
void test_bank_accounting(void **)
{
    alignas(64) static uint8_t tables[64];
    alignas(64) static uint8_t out[16];
    static uint8_t stray[4];
    KernelMemory mem;
    mem.base[index_of(Region::tables)] = tables;
    mem.bytes[index_of(Region::tables)] = sizeof tables;
    mem.base[index_of(Region::output)] = out;
    mem.bytes[index_of(Region::output)] = sizeof out;
    // 64 B direct-mapped, 4 B lines: naive puts tables at 0 and output at 64, i.e. onto the same sets,
    // but write-around stores never allocate, so the tables stay.
    SimulatorBank bank(mem, {geometry(64, 4, 1)}, {Placement::naive});
    bank.access(tables + 0, 2, false);  // miss
    bank.access(tables + 2, 2, false);  // hit, same word
    bank.access(tables + 20, 2, false); // miss
    bank.access(out + 0, 4, true);      // write-around
    bank.access(tables + 0, 2, false);  // hit
    bank.access(out + 4, 4, true);      // write-around
    const auto &s = bank.sims().at(0);
    const RegionCounts &t = s.counts[index_of(Region::tables)], &o = s.counts[index_of(Region::output)];
    assert_int_equal(t.loads, 4);
    assert_int_equal(t.load_misses, 2);
    assert_int_equal(t.fills, 2);
    assert_int_equal(o.stores, 2);
    assert_int_equal(o.store_misses, 2);
    assert_int_equal(o.fills, 0);
    assert_int_equal(bank.lines_touched(Region::tables, 4), 2);
    assert_int_equal(bank.lines_touched(Region::tables, 16), 2);
    assert_int_equal(bank.lines_touched(Region::tables, 64), 1);
    assert_int_equal(bank.lines_touched(4), 2);
    assert_int_equal(bank.other_accesses(), 0);
    bank.access(stray, 4, false);
    assert_int_equal(bank.other_accesses(), 1);
    assert_int_equal(bank.accesses(), 7);
}

// A small CT-like test volume: a soft ball in a 64 x 64 x 8 block (32,768 voxels, 128 KiB of
// packed words: twice a 64 KiB cache, so a naive stream wraps over the tables).
Scene small_scene()
{
    Volume v("ball", 64, 64, 8, VSH_SCALAR_U8, {1.0, 1.0, 1.0});
    for (uint32_t z = 0; z < v.nz; ++z)
        for (uint32_t y = 0; y < v.ny; ++y)
            for (uint32_t x = 0; x < v.nx; ++x) {
                const double dx = x - 31.5, dy = y - 31.5, dz = (z - 3.5) * 6.0;
                const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
                v.set(v.index(x, y, z), int32_t(std::lround(std::clamp(255.0 * (28.0 - r) / 12.0, 0.0, 255.0))));
            }
    return make_scene(std::move(v));
}

const ProfileRow &row_for(const std::vector<ProfileRow> &rows, Placement p, const std::string &label)
{
    for (const ProfileRow &r : rows)
        if (r.placement == p && r.cache.label() == label)
            return r;
    std::printf("  no row for %s %s\n", placement_name(p), label.c_str());
    fail();
    return rows.front();
}

uint64_t fills(const ProfileRow &r, Region region) { return r.regions[index_of(region)].fills; }

// With everything resident and no conflicts, the misses are exactly the compulsory ones: one per
// distinct table and material line touched, one per voxel line streamed; output stores are all
// written around.  Naive placement lets the 128 KiB voxel stream sweep the 64 KiB cache and evict
// table lines, so it can only do worse.
void test_quarter_compulsory_misses(void **)
{
    const Scene scene = small_scene();
    const VolumeSample sample = sample_volume(scene, 0);
    const size_t n = sample.voxels();
    assert_int_equal(n, 64 * 64 * 8);
    const LayoutTables tables;
    const LightSetup light = make_light({0.3, 0.5, 0.81}, "test");
    const std::vector<CacheConfig> caches = {geometry(65536, 4, 1), geometry(65536, 16, 1), geometry(262144, 4, 1)};
    const auto rows = profile_layout(sample, "quarter", light, 0, VSH_ONE_SIDED, tables, caches,
                                     {Placement::naive, Placement::aligned, Placement::shipped});
    assert_int_equal(rows.size(), 9);
    for (const ProfileRow &r : rows) {
        // voxel word, (the tuned loop's two fold words,) two table entries, material word, output store
        assert_int_equal(r.accesses(), (VSH_OPT_TUNED ? 7 : 5) * n);
        assert_int_equal(r.write_arounds(), n);
        assert_int_equal(fills(r, Region::output), 0);
        assert_int_equal(r.table_bytes, VSH_QUARTER_BYTES);
    }
    const ProfileRow &a4 = row_for(rows, Placement::aligned, "64K-dm-4B-wt");
    assert_int_equal(fills(a4, Region::voxels), n);
    assert_int_equal(fills(a4, Region::tables) + fills(a4, Region::folds) + fills(a4, Region::materials), a4.lines_touched);
    const ProfileRow &a16 = row_for(rows, Placement::aligned, "64K-dm-16B-wt");
    assert_int_equal(fills(a16, Region::voxels), n / 4);
    assert_int_equal(fills(a16, Region::tables) + fills(a16, Region::folds) + fills(a16, Region::materials), a16.lines_touched);
    const ProfileRow &n4 = row_for(rows, Placement::naive, "64K-dm-4B-wt");
    assert_int_equal(fills(n4, Region::voxels), n);
    assert_true(fills(n4, Region::tables) + fills(n4, Region::folds) + fills(n4, Region::materials) > n4.lines_touched);
    // The firmware's carving is the aligned rule translated in set space: every region's fills equal.
    for (const char *label : {"64K-dm-4B-wt", "64K-dm-16B-wt", "256K-dm-4B-wt"}) {
        const ProfileRow &a = row_for(rows, Placement::aligned, label), &sh = row_for(rows, Placement::shipped, label);
        for (size_t r = 0; r < region_count; ++r)
            assert_int_equal(a.regions[r].fills, sh.regions[r].fills);
    }
    // 256 KiB holds tables, materials and the whole stream: naive and aligned are both compulsory only.
    for (Placement p : {Placement::naive, Placement::aligned}) {
        const ProfileRow &big = row_for(rows, p, "256K-dm-4B-wt");
        assert_int_equal(big.misses(), n + big.lines_touched);
    }
}

// trad_fixed reads two words of each 8-byte voxel and 10 words of its material; the LUT kernel one
// LUT entry.  A write-back cache fetches the output lines it stores to.
void test_trad_and_lut_streams(void **)
{
    const Scene scene = small_scene();
    const VolumeSample sample = sample_volume(scene, 4);
    const size_t n = sample.voxels();
    assert_int_equal(n, 64 * 64 * 4);
    assert_int_equal(sample.slices.size(), 4);
    assert_int_equal(sample.slices[0], 1); // (2i + 1) * 8 / 8
    assert_int_equal(sample.slices[3], 7);
    const LayoutTables tables;
    const LightSetup light = make_light({-0.2, 0.4, 0.9}, "test");
    const CacheConfig wb = geometry(32768, 64, 8, WritePolicy::write_back_allocate);
    const std::vector<CacheConfig> caches = {geometry(65536, 4, 1), wb};

    const auto fixed_rows = profile_layout(sample, "trad_fixed", light, 0, VSH_ONE_SIDED, tables, caches, {Placement::aligned});
    const ProfileRow &f4 = row_for(fixed_rows, Placement::aligned, "64K-dm-4B-wt");
    assert_int_equal(f4.accesses(), 15 * n);
    assert_int_equal(fills(f4, Region::voxels), 2 * n);
    assert_int_equal(fills(f4, Region::materials), f4.lines_touched);
    assert_int_equal(f4.table_bytes, 0);
    const ProfileRow &fw = row_for(fixed_rows, Placement::aligned, wb.label());
    assert_int_equal(fills(fw, Region::output), n * 4 / 64);
    assert_int_equal(fills(fw, Region::voxels), n * 8 / 64);
    assert_true(fw.writebacks() > 0 && fw.writebacks() <= fills(fw, Region::output));
    assert_int_equal(fw.write_arounds(), 0);

    const auto lut_rows = profile_layout(sample, "lut", light, 0, VSH_ONE_SIDED, tables, caches, {Placement::naive});
    const ProfileRow &l4 = row_for(lut_rows, Placement::naive, "64K-dm-4B-wt");
    assert_int_equal(l4.accesses(), 4 * n);
    assert_int_equal(l4.table_bytes, VSH_LUT_BYTES);
    assert_int_equal(l4.regions[index_of(Region::tables)].accesses(), 0);
    assert_int_equal(l4.regions[index_of(Region::lut)].loads, n);

    // The 128 KiB LUT does not fit a 64 KiB way: both coloured placements squeeze the streams into
    // the last 1 KiB before the materials, and still miss alike.
    const auto lut_placed = profile_layout(sample, "lut", light, 0, VSH_ONE_SIDED, tables, {geometry(65536, 4, 1)},
                                           {Placement::aligned, Placement::shipped});
    const ProfileRow &la = row_for(lut_placed, Placement::aligned, "64K-dm-4B-wt");
    const ProfileRow &ls = row_for(lut_placed, Placement::shipped, "64K-dm-4B-wt");
    assert_true(la.misses() > n); // the LUT's lines conflict: more than the voxel stream's
    for (size_t r = 0; r < region_count; ++r)
        assert_int_equal(la.regions[r].fills, ls.regions[r].fills);
}

void test_base_cycles(void **)
{
    auto base = default_base_cycles();
    for (const std::string &l : cacheprof_layouts())
        assert_true(base.count(l) == 1 && base[l] > 0.0);
    parse_base_cycles("paper128=50,quarter=61.5", "--base-cycles", base);
    assert_true(base["paper128"] == 50.0 && base["quarter"] == 61.5);
    for (const char *bad : {"paper128", "paper129=3", "quarter=-1", "lut=x", "lut=3cycles"}) {
        try {
            parse_base_cycles(bad, "--base-cycles", base);
        } catch (const Error &e) {
            assert_string_equal(e.subject().c_str(), "--base-cycles");
            continue;
        }
        std::printf("  accepted '%s'\n", bad);
        fail();
    }
    CycleModel m;
    m.base = base;
    m.miss_penalty = 10.0;
    ProfileRow r;
    r.layout = "quarter";
    r.voxels = 4;
    r.regions[index_of(Region::voxels)].fills = 4;
    r.regions[index_of(Region::tables)].fills = 2;
    assert_true(std::fabs(r.cycles_per_voxel(m) - (61.5 + 1.5 * 10.0)) < 1e-12);
    // A 16-byte line is a 4-word block refill: the first word's penalty plus 3 further words.
    m.refill_word = 2.0;
    r.cache.line_bytes = 16;
    assert_true(std::fabs(m.fill_penalty(16) - 16.0) < 1e-12);
    assert_true(std::fabs(r.cycles_per_voxel(m) - (61.5 + 1.5 * 16.0)) < 1e-12);
    r.cache.line_bytes = 4;
    assert_true(std::fabs(r.cycles_per_voxel(m) - (61.5 + 1.5 * 10.0)) < 1e-12);
}

void test_caches_and_summary(void **)
{
    const auto caches = cacheprof_caches();
    assert_int_equal(caches.size(), 11);
    assert_string_equal(caches.front().label().c_str(), "16K-dm-4B-wt");
    assert_string_equal(caches[9].label().c_str(), "256K-dm-16B-wt");
    assert_string_equal(caches.back().label().c_str(), "32K-8w-64B-wb");

    std::vector<ProfileRow> rows(2);
    for (size_t i = 0; i < 2; ++i) {
        rows[i].volume = "v";
        rows[i].layout = "lut";
        rows[i].cache = caches[2];
        rows[i].light_index = i;
        rows[i].voxels = 100;
        rows[i].regions[index_of(Region::voxels)].loads = 100;
        rows[i].regions[index_of(Region::voxels)].fills = i == 0 ? 100 : 300;
    }
    const auto s = summarize(rows);
    assert_int_equal(s.size(), 1);
    assert_int_equal(s[0].lights, 2);
    assert_true(s[0].misses == 2.0 && s[0].min_misses == 1.0 && s[0].max_misses == 3.0);
    assert_true(s[0].region_misses[index_of(Region::voxels)] == 2.0);
}

void test_plot_png(void **)
{
    assert_true(nice_step(4.3, 5) == 1.0);
    assert_true(nice_step(0.9, 5) == 0.2);
    assert_true(std::fabs(nice_step(0.021, 5) - 0.005) < 1e-15);

    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("vsh_test_cacheprof_plot_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    const std::filesystem::path png = dir / "p.png";
    PlotSpec spec;
    spec.title = "test plot";
    spec.x_label = "x";
    spec.y_label = "y";
    spec.log2_x = true;
    spec.x_ticks = {{16384, "16 KiB"}, {65536, "64 KiB"}};
    spec.columns = 1;
    spec.panel_width = 320;
    spec.panel_height = 240;
    PlotPanel panel;
    panel.title = "one";
    panel.series.push_back({"a", {1.0f, 0.0f, 0.0f}, false, {{16384, 2.0}, {32768, 1.0}, {65536, 0.5}}});
    panel.series.push_back({"b", {0.0f, 0.0f, 1.0f}, true, {{16384, 1.5}, {65536, 1.4}}});
    spec.panels.push_back(panel);
    spec.footnote = "a note long enough to be wrapped onto a second line by the plot writer at this narrow width";
    write_plot_png(png.string(), spec);

    auto in = OIIO::ImageInput::open(png.string());
    assert_non_null(in.get());
    const OIIO::ImageSpec &got = in->spec();
    assert_int_equal(got.width, 320);
    assert_int_equal(got.nchannels, 3);
    std::vector<uint8_t> px(size_t(got.width) * size_t(got.height) * 3);
    assert_true(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, px.data()));
    in->close();
    size_t red = 0, blue = 0;
    for (size_t i = 0; i < px.size(); i += 3) {
        red += px[i] > 200 && px[i + 1] < 60 && px[i + 2] < 60;
        blue += px[i] < 60 && px[i + 1] < 60 && px[i + 2] > 200;
    }
    assert_true(red > 50 && blue > 20);
    size_t files = 0;
    for (const auto &e : std::filesystem::directory_iterator(dir))
        files += e.is_regular_file();
    assert_int_equal(files, 1); // no temporary left behind
    std::filesystem::remove_all(dir);
}

} // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_naive_layout),           cmocka_unit_test(test_aligned_layout),
        cmocka_unit_test(test_aligned_layout_too_big), cmocka_unit_test(test_shipped_layout),
        cmocka_unit_test(test_placement_rule),         cmocka_unit_test(test_bank_accounting),
        cmocka_unit_test(test_quarter_compulsory_misses), cmocka_unit_test(test_trad_and_lut_streams),
        cmocka_unit_test(test_base_cycles),            cmocka_unit_test(test_caches_and_summary),
        cmocka_unit_test(test_plot_png),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
