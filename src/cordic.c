/* cordic.c - integer atan2 by CORDIC vectoring: shifts and adds only. */
#include "cordic.h"
#include "internal.h"

/* atan(2^-i) as binary angles (2^32 = 2 pi), i = 0 .. 30. */
static const uint32_t atan_brad[31] = {
    536870912u, 316933406u, 167458907u, 85004756u, 42667331u, 21354465u, 10679838u,
    5340245u, 2670163u, 1335087u, 667544u, 333772u, 166886u, 83443u, 41722u, 20861u,
    10430u, 5215u, 2608u, 1304u, 652u, 326u, 163u, 81u, 41u, 20u, 10u, 5u, 3u, 1u, 1u
};

uint32_t vshi_cordic_atan2(int32_t y, int32_t x, int32_t *length)
{
    uint32_t angle = 0;
    int i;
    if (x == 0 && y == 0) {
        *length = 0;
        return 0;
    }
    if (x < 0) { /* start from the half plane x >= 0: rotate by pi */
        x = -x;
        y = -y;
        angle = 0x80000000u;
    }
    for (i = 0; i < 31; ++i) {
        int32_t xs = x >> i;
        int32_t ys = y >> i;
        if (y > 0) {
            x += ys;
            y -= xs;
            angle += atan_brad[i];
        } else {
            x -= ys;
            y += xs;
            angle -= atan_brad[i];
        }
    }
    *length = x;
    return angle;
}
