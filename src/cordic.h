/* cordic.h - integer atan2 and vector length by CORDIC (vectoring mode). */
#ifndef VSH_CORDIC_H
#define VSH_CORDIC_H

#include <stdint.h>

/* CORDIC gain after the 31 iterations, K = prod sqrt(1 + 2^-2i), Q30. */
#define VSHI_CORDIC_GAIN_Q30 1768195363
/* 1 / K^2, Q30. */
#define VSHI_CORDIC_INV_GAIN2_Q30 395948876

/* Rotates (x, y) onto the positive x axis.  Returns atan2(y, x) as a binary
 * angle (2^32 = 2 pi, so the result wraps like an angle) and sets *length to
 * K * sqrt(x^2 + y^2).  Requires |x|, |y| < 2^29 (then no intermediate
 * exceeds 2^31).  (0, 0) gives angle 0 and length 0. */
uint32_t vshi_cordic_atan2(int32_t y, int32_t x, int32_t *length);

#endif /* VSH_CORDIC_H */
