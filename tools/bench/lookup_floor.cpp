// lookup_floor.cpp - the lookup floor loop: four voxels per iteration, two dependent loads each, a scalar tail.
#include "lookup_floor.hpp"

#include <cstring>

namespace vsh::bench {
namespace {

// The output word `offset` bytes into `words` (memcpy: a plain 32-bit load, no aliasing question).
inline uint32_t word_at(const unsigned char *words, uint32_t offset)
{
    uint32_t v;
    std::memcpy(&v, words + offset, sizeof v);
    return v;
}

} // namespace

void lookup_floor_pass(const uint32_t *in, uint32_t *out, size_t n, const uint16_t *offsets, const uint32_t *words)
{
    const unsigned char *base = reinterpret_cast<const unsigned char *>(words);
    size_t i = 0;
    for (; i + 4 <= n; i += 4) {
        const uint32_t w0 = in[i], w1 = in[i + 1], w2 = in[i + 2], w3 = in[i + 3];
        const uint32_t c0 = word_at(base, offsets[w0 & 0xFFFFu]);
        const uint32_t c1 = word_at(base, offsets[w1 & 0xFFFFu]);
        const uint32_t c2 = word_at(base, offsets[w2 & 0xFFFFu]);
        const uint32_t c3 = word_at(base, offsets[w3 & 0xFFFFu]);
        out[i] = c0;
        out[i + 1] = c1;
        out[i + 2] = c2;
        out[i + 3] = c3;
    }
    for (; i < n; ++i)
        out[i] = word_at(base, offsets[in[i] & 0xFFFFu]);
}

} // namespace vsh::bench
