// test_cache_sim.cpp - the cache simulator against hand-worked access sequences with exact hit, miss, fill and write-back counts.
#include <cstdarg>
#include <cstddef>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

// cmocka.h declares its functions without C linkage for C++.
extern "C" {
#include <cmocka.h>
}

#include "base/error.hpp"
#include "cachesim/cache_sim.hpp"

using vsh::AccessResult;
using vsh::CacheConfig;
using vsh::CacheCounts;
using vsh::CacheSim;
using vsh::WritePolicy;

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

struct Step {
    uint64_t address;
    bool is_write;
    bool hit;           // expected
    uint32_t fills;      // expected
    uint32_t writebacks; // expected
};

// Runs the steps, checking each access's outcome against the hand-worked expectation.
void run(CacheSim &cache, const std::vector<Step> &steps, const char *what)
{
    for (size_t i = 0; i < steps.size(); ++i) {
        const Step &s = steps[i];
        const AccessResult r = cache.access(s.address, 4, s.is_write);
        if (r.hit != s.hit || r.fills != s.fills || r.writebacks != s.writebacks) {
            std::printf("  %s: step %zu (%s %llu): got hit %d fills %u writebacks %u, expected hit %d fills %u writebacks %u\n",
                        what, i, s.is_write ? "store" : "load", static_cast<unsigned long long>(s.address), r.hit, r.fills,
                        r.writebacks, s.hit, s.fills, s.writebacks);
            fail();
        }
    }
}

void expect_counts(const CacheCounts &c, uint64_t loads, uint64_t stores, uint64_t load_misses, uint64_t store_misses,
                   uint64_t fills, uint64_t writebacks)
{
    assert_int_equal(c.loads, loads);
    assert_int_equal(c.stores, stores);
    assert_int_equal(c.load_misses, load_misses);
    assert_int_equal(c.store_misses, store_misses);
    assert_int_equal(c.fills, fills);
    assert_int_equal(c.writebacks, writebacks);
}

// 64 B direct-mapped, 16 B lines: 4 sets, set = (address / 16) mod 4, so 0, 64 and 128 all
// fall into set 0 and evict one another although the cache is mostly empty.
void test_direct_mapped_conflicts(void **)
{
    CacheSim c(geometry(64, 16, 1));
    run(c,
        {
            {0, false, false, 1, 0},   // cold
            {4, false, true, 0, 0},    // same line
            {64, false, false, 1, 0},  // set 0 again: evicts line 0
            {0, false, false, 1, 0},   // conflict miss: evicts line 4
            {128, false, false, 1, 0}, // evicts line 0
            {64, false, false, 1, 0},  // conflict miss
            {16, false, false, 1, 0},  // set 1, cold
            {20, false, true, 0, 0},
            {80, false, false, 1, 0},  // set 1: evicts line 1
        },
        "direct-mapped");
    expect_counts(c.counts(), 9, 0, 7, 0, 7, 0);
    assert_true(c.contains(64));
    assert_false(c.contains(0));
    assert_false(c.contains(128));
    assert_true(c.contains(80));
    assert_false(c.contains(16));
    assert_false(c.contains(32)); // set 2 never touched
}

// 64 B 2-way, 16 B lines: 2 sets; lines 0, 2 and 4 (addresses 0, 32, 64) share set 0.
// A B A C: LRU evicts B (FIFO would evict A), so the next A hits and B misses.
void test_two_way_lru_order(void **)
{
    CacheSim c(geometry(64, 16, 2));
    const uint64_t a = 0, b = 32, cc = 64;
    run(c,
        {
            {a, false, false, 1, 0},
            {b, false, false, 1, 0},
            {a, false, true, 0, 0},   // A is now the most recent
            {cc, false, false, 1, 0}, // evicts B, the least recent
            {a, false, true, 0, 0},   // still there (FIFO would have evicted it)
            {b, false, false, 1, 0},  // evicts C (A used at step 5, C at step 4)
            {cc, false, false, 1, 0}, // evicts A (A at 5, B at 6)
        },
        "2-way LRU");
    expect_counts(c.counts(), 7, 0, 5, 0, 5, 0);
    assert_false(c.contains(a));
    assert_true(c.contains(b));
    assert_true(c.contains(cc));
    // Set 1 is independent: its first access misses, a second hits, and set 0 is unchanged.
    run(c, {{16, false, false, 1, 0}, {48, false, false, 1, 0}, {16, false, true, 0, 0}}, "2-way set 1");
    assert_true(c.contains(b));
    assert_true(c.contains(cc));
}

// Write-through, no write-allocate (R3000): stores never bring a line in, never dirty one,
// never write anything back; a store hit just updates the line.
void test_write_through_no_allocate(void **)
{
    CacheSim c(geometry(64, 4, 1));
    run(c,
        {
            {0, true, false, 0, 0},  // store miss: written around, no fill
            {0, false, false, 1, 0}, // so the load misses
            {0, true, true, 0, 0},   // store hit
            {64, true, false, 0, 0}, // store miss to set 0: does not evict line 0
            {0, false, true, 0, 0},  // line 0 survived
            {8, true, false, 0, 0},
            {8, true, false, 0, 0},  // still not allocated
        },
        "write-through");
    expect_counts(c.counts(), 2, 5, 1, 4, 1, 0); // store misses: 0, 64, 8, 8
    assert_true(c.contains(0));
    assert_false(c.dirty(0));
    assert_false(c.contains(64));
    assert_false(c.contains(8));
}

// Write-back, write-allocate: a store miss fills its line and dirties it; evicting a dirty line
// writes it back, evicting a clean one does not.
void test_write_back_dirty_evictions(void **)
{
    CacheSim c(geometry(64, 16, 1, WritePolicy::write_back_allocate));
    run(c,
        {
            {0, true, false, 1, 0},   // store miss: allocate, dirty
            {4, false, true, 0, 0},
            {64, false, false, 1, 1}, // evicts dirty line 0: one write-back
            {128, false, false, 1, 0}, // evicts clean line 4: none
            {16, true, false, 1, 0},  // set 1
            {20, true, true, 0, 0},
            {80, false, false, 1, 1}, // evicts dirty line 1
        },
        "write-back");
    expect_counts(c.counts(), 4, 3, 3, 2, 5, 2);
    assert_true(c.contains(128));
    assert_false(c.dirty(128));
    assert_true(c.contains(80));
    assert_false(c.dirty(80));
    run(c, {{84, true, true, 0, 0}}, "write-back store hit");
    assert_true(c.dirty(80));
}

// Write-back in a 2-way set: LRU picks the victim, and only a dirty victim is written back.
void test_write_back_lru_victim(void **)
{
    CacheSim c(geometry(64, 16, 2, WritePolicy::write_back_allocate));
    run(c,
        {
            {0, true, false, 1, 0},   // A: dirty
            {32, false, false, 1, 0}, // B
            {0, false, true, 0, 0},   // A most recent
            {64, false, false, 1, 0}, // C evicts clean B
            {32, false, false, 1, 1}, // B evicts A (A at 3, C at 4): dirty, written back
        },
        "write-back 2-way");
    expect_counts(c.counts(), 4, 1, 3, 1, 4, 1);
}

// An access that straddles a line boundary is one line access per line it touches.
void test_access_across_lines(void **)
{
    CacheSim c(geometry(64, 16, 1));
    const AccessResult r = c.access(12, 8, false); // bytes 12..19: lines 0 and 1
    assert_false(r.hit);
    assert_int_equal(r.fills, 2);
    expect_counts(c.counts(), 2, 0, 2, 0, 2, 0);
    const AccessResult again = c.access(14, 4, false);
    assert_true(again.hit);
    assert_int_equal(c.counts().loads, 4);
}

// A sequential sweep of 1 KiB of words through 16 B lines: exactly one compulsory miss per line.
void test_sequential_stream(void **)
{
    CacheSim c(geometry(256, 16, 1));
    for (uint64_t a = 0; a < 1024; a += 4)
        c.access(a, 4, false);
    expect_counts(c.counts(), 256, 0, 64, 0, 64, 0);
    // The cache holds exactly the last 256 bytes swept: reading them again hits every time.
    for (uint64_t a = 768; a < 1024; a += 4)
        c.access(a, 4, false);
    assert_int_equal(c.counts().load_misses, 64);
    c.reset();
    expect_counts(c.counts(), 0, 0, 0, 0, 0, 0);
    assert_false(c.contains(1020));
}

// Modern-core geometry: 32 KiB 8-way 64 B lines has 64 sets; nine lines 4 KiB apart share a set
// and the ninth evicts the first, the least recently used.
void test_eight_way_capacity(void **)
{
    CacheSim c(geometry(32768, 64, 8, WritePolicy::write_back_allocate));
    assert_int_equal(c.config().sets(), 64);
    for (uint64_t k = 0; k < 8; ++k)
        c.access(k * 4096, 4, false);
    for (uint64_t k = 0; k < 8; ++k)
        assert_true(c.contains(k * 4096));
    c.access(8 * 4096, 4, false);
    assert_false(c.contains(0));
    assert_true(c.contains(4096));
    expect_counts(c.counts(), 9, 0, 9, 0, 9, 0);
}

void expect_rejected(const CacheConfig &config, const char *why)
{
    try {
        CacheSim c(config);
    } catch (const vsh::Error &e) {
        assert_string_equal(e.subject().c_str(), "cache");
        return;
    }
    std::printf("  accepted a bad geometry: %s\n", why);
    fail();
}

void test_bad_geometry(void **)
{
    expect_rejected(geometry(64, 2, 1), "2-byte lines");
    expect_rejected(geometry(64, 12, 1), "12-byte lines");
    expect_rejected(geometry(64, 16, 3), "3 ways");
    expect_rejected(geometry(100, 4, 1), "100-byte cache");
    expect_rejected(geometry(64, 32, 4), "4 ways of 32 B in 64 B");
    expect_rejected(geometry(65536, 4, 128), "128 ways");
}

void test_names(void **)
{
    const CacheConfig r3000 = geometry(65536, 4, 1);
    assert_string_equal(r3000.label().c_str(), "64K-dm-4B-wt");
    assert_string_equal(r3000.describe().c_str(), "64 KiB direct-mapped 4 B lines write-through no-allocate");
    const CacheConfig modern = geometry(32768, 64, 8, WritePolicy::write_back_allocate);
    assert_string_equal(modern.label().c_str(), "32K-8w-64B-wb");
    assert_string_equal(modern.describe().c_str(), "32 KiB 8-way 64 B lines write-back allocate");
    assert_int_equal(modern.way_bytes(), 4096);
}

} // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_direct_mapped_conflicts), cmocka_unit_test(test_two_way_lru_order),
        cmocka_unit_test(test_write_through_no_allocate), cmocka_unit_test(test_write_back_dirty_evictions),
        cmocka_unit_test(test_write_back_lru_victim),    cmocka_unit_test(test_access_across_lines),
        cmocka_unit_test(test_sequential_stream),        cmocka_unit_test(test_eight_way_capacity),
        cmocka_unit_test(test_bad_geometry),             cmocka_unit_test(test_names),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
