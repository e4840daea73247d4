/* octa_internal.h - the octahedral code's integer vector and inverse length, shared by octa_decode.c and octa_lut.c. */
#ifndef VSH_OCTA_INTERNAL_H
#define VSH_OCTA_INTERNAL_H

#include <stdint.h>

/* The exact integer direction of a code (octa.h): |c_x| + |c_y| + |c_z| = 127,
 * each component in -127..127; byte 0 is read as byte 1. */
void vshi_octa_vector(uint32_t code16, int32_t c[3]);

/* floor(2^31 / sqrt(s2)) for the squared length s2 = |c|^2 of such a vector
 * (5,376 <= s2 <= 16,129), exact: a 24-step bisection on w^2 s2 <= 2^62 in
 * uint64 (three 32 x 32 -> 64 multiplications per step).  The result lies in
 * [2^24, 2^25). */
uint32_t vshi_octa_inv_len_q31(uint32_t s2);

#endif /* VSH_OCTA_INTERNAL_H */
