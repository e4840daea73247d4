// floor_pass.cpp - the floor loop: 16-byte SSE2 loads, an OR, 16-byte stores; a scalar tail.
#include "floor_pass.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace vsh::bench {

void floor_pass(const uint32_t *in, uint32_t *out, size_t n, uint32_t alpha)
{
    size_t i = 0;
#if defined(__SSE2__)
    const __m128i a = _mm_set1_epi32(static_cast<int>(alpha));
    for (; i + 8 <= n; i += 8) {
        const __m128i v0 = _mm_loadu_si128(reinterpret_cast<const __m128i *>(in + i));
        const __m128i v1 = _mm_loadu_si128(reinterpret_cast<const __m128i *>(in + i + 4));
        _mm_storeu_si128(reinterpret_cast<__m128i *>(out + i), _mm_or_si128(v0, a));
        _mm_storeu_si128(reinterpret_cast<__m128i *>(out + i + 4), _mm_or_si128(v1, a));
    }
#endif
    for (; i < n; ++i)
        out[i] = in[i] | alpha;
}

} // namespace vsh::bench
