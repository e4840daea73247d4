/* mem.c - memcpy, memmove and memset for the bare-metal images: GCC may emit calls to them even in freestanding code. */
#include <stddef.h>

void *memcpy(void *dst, const void *src, size_t n);
void *memmove(void *dst, const void *src, size_t n);
void *memset(void *dst, int c, size_t n);

void *memcpy(void *dst, const void *src, size_t n)
{
    return memmove(dst, src, n);
}

void *memmove(void *dst, const void *src, size_t n)
{
    unsigned char *to = dst;
    const unsigned char *from = src;
    size_t i;
    if (to < from) {
        for (i = 0; i < n; ++i)
            to[i] = from[i];
    } else {
        for (i = n; i > 0; --i)
            to[i - 1] = from[i - 1];
    }
    return dst;
}

void *memset(void *dst, int c, size_t n)
{
    unsigned char *to = dst;
    size_t i;
    for (i = 0; i < n; ++i)
        to[i] = (unsigned char)c;
    return dst;
}
