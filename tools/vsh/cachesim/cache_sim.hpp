// cache_sim.hpp - a trace-driven data-cache simulator: size, associativity, line size, write policy, LRU.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vsh {

enum class WritePolicy {
    // R3000 systems: every store goes to memory (through the write buffer); a store that misses
    // does not bring its line in, a store that hits updates the line.
    write_through_no_allocate,
    // Modern cores: a store that misses fetches its line, stores only mark lines dirty, and a dirty
    // line is written back when it is evicted.
    write_back_allocate,
};

const char *write_policy_name(WritePolicy policy); // "write-through no-allocate", "write-back allocate"

struct CacheConfig {
    uint32_t size_bytes = 65536; // capacity; a power of two
    uint32_t line_bytes = 4;     // a power of two, at least 4
    uint32_t ways = 1;           // 1 = direct-mapped; a power of two, at most 64
    WritePolicy policy = WritePolicy::write_through_no_allocate;

    uint32_t sets() const { return size_bytes / (line_bytes * ways); }
    // Bytes of address space that map onto every set once: size / ways.
    uint32_t way_bytes() const { return size_bytes / ways; }
    // "64 KiB direct-mapped 4 B lines write-through no-allocate", "32 KiB 8-way 64 B lines write-back allocate".
    std::string describe() const;
    // "64K-dm-4B-wt", "32K-8w-64B-wb": short and unique, for tables and JSON.
    std::string label() const;
};

// Throws Error("cache", ...) naming what is wrong with the geometry.
void validate(const CacheConfig &config);

// What one access did.  An access that touches k lines counts as k line accesses; the flags
// then say whether any of them missed, filled or wrote back.
struct AccessResult {
    bool hit = true;        // every line touched was present
    uint32_t fills = 0;     // lines fetched from memory (load misses; store misses only with allocate)
    uint32_t writebacks = 0; // dirty lines written back on eviction (write-back only)
};

// Totals over every line access since construction or reset().
struct CacheCounts {
    uint64_t loads = 0, stores = 0;             // line accesses
    uint64_t load_misses = 0, store_misses = 0; // of those, the ones that missed
    uint64_t fills = 0;                         // lines fetched
    uint64_t writebacks = 0;                    // dirty evictions
    uint64_t accesses() const { return loads + stores; }
    uint64_t misses() const { return load_misses + store_misses; }
};

class CacheSim {
public:
    explicit CacheSim(const CacheConfig &config); // validates
    const CacheConfig &config() const { return config_; }

    // One load (is_write false) or store of `bytes` (at least 1) at `address`.
    AccessResult access(uint64_t address, uint32_t bytes, bool is_write)
    {
        const uint64_t first = address >> line_shift_;
        const uint64_t last = (address + (bytes ? bytes - 1 : 0)) >> line_shift_;
        if (first == last)
            return access_line(first, is_write);
        AccessResult sum;
        for (uint64_t line = first; line <= last; ++line) {
            const AccessResult r = access_line(line, is_write);
            sum.hit = sum.hit && r.hit;
            sum.fills += r.fills;
            sum.writebacks += r.writebacks;
        }
        return sum;
    }

    const CacheCounts &counts() const { return counts_; }
    // Invalidates every line (dropping dirty data) and zeroes the counts.
    void reset();

    // For tests: whether the line holding `address` is present, and dirty.
    bool contains(uint64_t address) const;
    bool dirty(uint64_t address) const;

private:
    AccessResult access_line(uint64_t line, bool is_write)
    {
        if (is_write)
            ++counts_.stores;
        else
            ++counts_.loads;
        const uint64_t set = line & set_mask_;
        if (config_.ways == 1) {
            // Direct-mapped fast path: one tag per set, line + 1 (0 = invalid).
            uint64_t &tag = tags_[set];
            if (tag == line + 1) {
                if (is_write && write_back_)
                    dirty_[set] = 1;
                return {};
            }
            return miss_direct(tag, set, line, is_write);
        }
        return access_associative(set, line, is_write);
    }
    AccessResult miss_direct(uint64_t &tag, uint64_t set, uint64_t line, bool is_write);
    AccessResult access_associative(uint64_t set, uint64_t line, bool is_write);
    const uint64_t *find(uint64_t line) const;

    CacheConfig config_;
    bool write_back_;
    uint32_t line_shift_;
    uint64_t set_mask_;
    std::vector<uint64_t> tags_;  // sets * ways, line + 1 (0 = invalid)
    std::vector<uint8_t> dirty_;  // sets * ways
    std::vector<uint64_t> stamp_; // sets * ways, last use (set-associative only): LRU victim = smallest
    uint64_t clock_ = 0;
    CacheCounts counts_;
};

} // namespace vsh
