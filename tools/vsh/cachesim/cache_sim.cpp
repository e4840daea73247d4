// cache_sim.cpp - the cache simulator's geometry checks, miss handling, LRU replacement and write policies.
#include "cachesim/cache_sim.hpp"

#include <algorithm>

#include "base/error.hpp"

namespace vsh {
namespace {

bool power_of_two(uint64_t v) { return v != 0 && (v & (v - 1)) == 0; }

uint32_t log2_of(uint64_t v)
{
    uint32_t s = 0;
    while ((uint64_t{1} << s) < v)
        ++s;
    return s;
}

std::string size_text(uint32_t bytes)
{
    if (bytes >= 1024 && bytes % 1024 == 0)
        return std::to_string(bytes / 1024) + " KiB";
    return std::to_string(bytes) + " B";
}

} // namespace

const char *write_policy_name(WritePolicy policy)
{
    switch (policy) {
    case WritePolicy::write_through_no_allocate: return "write-through no-allocate";
    case WritePolicy::write_back_allocate: return "write-back allocate";
    }
    return "?";
}

std::string CacheConfig::describe() const
{
    const std::string assoc = ways == 1 ? "direct-mapped" : std::to_string(ways) + "-way";
    return size_text(size_bytes) + " " + assoc + " " + std::to_string(line_bytes) + " B lines " + write_policy_name(policy);
}

std::string CacheConfig::label() const
{
    const std::string size = size_bytes % 1024 == 0 ? std::to_string(size_bytes / 1024) + "K" : std::to_string(size_bytes);
    const std::string assoc = ways == 1 ? "dm" : std::to_string(ways) + "w";
    const std::string policy_tag = policy == WritePolicy::write_back_allocate ? "wb" : "wt";
    return size + "-" + assoc + "-" + std::to_string(line_bytes) + "B-" + policy_tag;
}

void validate(const CacheConfig &c)
{
    if (!power_of_two(c.line_bytes) || c.line_bytes < 4)
        throw Error("cache", "line size must be a power of two of at least 4 bytes, got " + std::to_string(c.line_bytes));
    if (!power_of_two(c.ways) || c.ways > 64)
        throw Error("cache", "associativity must be a power of two from 1 to 64, got " + std::to_string(c.ways));
    if (!power_of_two(c.size_bytes))
        throw Error("cache", "size must be a power of two, got " + std::to_string(c.size_bytes));
    if (uint64_t{c.line_bytes} * c.ways > c.size_bytes)
        throw Error("cache", "a " + size_text(c.size_bytes) + " cache cannot hold " + std::to_string(c.ways)
                                 + " ways of " + std::to_string(c.line_bytes) + "-byte lines");
}

CacheSim::CacheSim(const CacheConfig &config) : config_(config)
{
    validate(config_);
    write_back_ = config_.policy == WritePolicy::write_back_allocate;
    line_shift_ = log2_of(config_.line_bytes);
    set_mask_ = config_.sets() - 1;
    const size_t slots = size_t{config_.sets()} * config_.ways;
    tags_.assign(slots, 0);
    dirty_.assign(slots, 0);
    if (config_.ways > 1)
        stamp_.assign(slots, 0);
}

void CacheSim::reset()
{
    std::fill(tags_.begin(), tags_.end(), 0);
    std::fill(dirty_.begin(), dirty_.end(), 0);
    std::fill(stamp_.begin(), stamp_.end(), 0);
    clock_ = 0;
    counts_ = CacheCounts{};
}

AccessResult CacheSim::miss_direct(uint64_t &tag, uint64_t set, uint64_t line, bool is_write)
{
    AccessResult r;
    r.hit = false;
    if (is_write) {
        ++counts_.store_misses;
        if (!write_back_)
            return r; // write-around: the line is not brought in, the cache is unchanged
    } else {
        ++counts_.load_misses;
    }
    if (tag != 0 && dirty_[set]) {
        ++r.writebacks;
        ++counts_.writebacks;
    }
    tag = line + 1;
    dirty_[set] = is_write ? 1 : 0;
    ++r.fills;
    ++counts_.fills;
    return r;
}

AccessResult CacheSim::access_associative(uint64_t set, uint64_t line, bool is_write)
{
    const size_t base = static_cast<size_t>(set) * config_.ways;
    ++clock_;
    size_t victim = base;
    for (size_t w = base; w < base + config_.ways; ++w) {
        if (tags_[w] == line + 1) {
            stamp_[w] = clock_;
            if (is_write && write_back_)
                dirty_[w] = 1;
            return {};
        }
        // An invalid way (stamp 0, never used) is always the oldest.
        if (stamp_[w] < stamp_[victim])
            victim = w;
    }
    AccessResult r;
    r.hit = false;
    if (is_write) {
        ++counts_.store_misses;
        if (!write_back_)
            return r;
    } else {
        ++counts_.load_misses;
    }
    if (tags_[victim] != 0 && dirty_[victim]) {
        ++r.writebacks;
        ++counts_.writebacks;
    }
    tags_[victim] = line + 1;
    dirty_[victim] = is_write ? 1 : 0;
    stamp_[victim] = clock_;
    ++r.fills;
    ++counts_.fills;
    return r;
}

const uint64_t *CacheSim::find(uint64_t line) const
{
    const size_t base = static_cast<size_t>(line & set_mask_) * config_.ways;
    for (size_t w = base; w < base + config_.ways; ++w)
        if (tags_[w] == line + 1)
            return &tags_[w];
    return nullptr;
}

bool CacheSim::contains(uint64_t address) const { return find(address >> line_shift_) != nullptr; }

bool CacheSim::dirty(uint64_t address) const
{
    const uint64_t *slot = find(address >> line_shift_);
    return slot && dirty_[static_cast<size_t>(slot - tags_.data())] != 0;
}

} // namespace vsh
