/* types.h - volshade's fixed-point types and status codes. */
#ifndef VSH_TYPES_H
#define VSH_TYPES_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Q1.14: signed 16 bits, value = raw / 2^14, range [-2, 2).  Table entries
 * and N.L are in this format: 1.0 is 16384, exactly representable, and the
 * sum of two entries never leaves int32. */
typedef int16_t vsh_q14;
#define VSH_Q14_ONE 16384

/* UQ1.15: unsigned 16 bits, value = raw / 2^15.  Material coefficients Ka
 * and Kd use it, restricted to [0, 1] (0 ... 32768). */
typedef uint16_t vsh_uq15;
#define VSH_UQ15_ONE 32768u

/* Q15 (Q0.15): signed 16 bits, value = raw / 2^15, range [-1, 1 - 2^-15].
 * The traditional fixed-point kernel's unit normal components use it. */
typedef int16_t vsh_q15;

/* Every public entry point that can fail returns one of these: 0 is success,
 * every error is negative.  docs/api.md lists when each is returned. */
typedef enum vsh_status {
    VSH_OK = 0,
    VSH_ERR_NULL = -1,      /* a required pointer argument is NULL */
    VSH_ERR_RANGE = -2,     /* a numeric argument is outside its documented range */
    VSH_ERR_SIZE = -3,      /* a caller buffer is smaller than the size function says */
    VSH_ERR_ALIGN = -4,     /* a caller buffer is not aligned as documented */
    VSH_ERR_LAYOUT = -5,    /* unknown table layout, or tables of another layout */
    VSH_ERR_OVERFLOW = -6,  /* a size (voxel count, byte count) does not fit size_t */
    VSH_ERR_ZERO = -7       /* a direction vector of zero length */
} vsh_status;

/* A short, static English name for a status ("VSH_ERR_SIZE"), for messages. */
const char *vsh_status_name(vsh_status status);

#ifdef __cplusplus
}
#endif

#endif /* VSH_TYPES_H */
