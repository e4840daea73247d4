/* frame_scene.h - the R3000 frame's scene, one definition for the MIPS frame runner and the host's `vsh framecost`.
 *
 * The 128^3 sphere of tools/vsh/io/generate.cpp (make_sphere: radius 44, edge
 * width 24, centre 63.5, value lround(255 clamp((44 - r) / 24 + 0.5))),
 * computed here in integers so the no-libc runner makes the same bytes (the
 * host checks them against make_sphere).  With d2 = sum (2x - 127)^2 (so
 * r = sqrt(d2) / 2), value >= k exactly when 65025 d2 <= (28584 - 48 k)^2
 * (k = 1 .. 255; both sides below 2^32), so the value is the largest such k.
 *
 * Classification: material = value >> 5 (8 rows); opacity table =
 * value ramp (alpha_m = round(255 m / 7)) x gradient ramp (min(g, 8) / 8,
 * g the magnitude code), rounded; entries below 13 (0.05 of 255) are 0, so
 * they are not kept.  The flat inside of the ball (g = 0) and the empty
 * outside are dropped: what is kept is the soft shell.  The shader (quarter
 * kernel) composites with the material's alpha_m.
 *
 * View: direction (3, 2, 8) (principal axis z), up (0, 1, 0), 128 x 128,
 * ray termination at 0.95 (Q16 62259).  Light: polar code 64, azimuth
 * code round(256 f / 36) for frame f: the light orbit's 10 degree steps.
 *
 * C99 and C++17 both: static inline functions, no libc.
 */
#ifndef XC_FRAME_SCENE_H
#define XC_FRAME_SCENE_H

#include <stddef.h>
#include <stdint.h>

#include "volshade.h"

#define XC_FRAME_N 128u
#define XC_FRAME_VOXELS (XC_FRAME_N * XC_FRAME_N * XC_FRAME_N)
#define XC_FRAME_WIDTH 128u
#define XC_FRAME_MATERIALS 8u
#define XC_FRAME_MIN_OPACITY 13u /* 0.05 of 255, rounded up */
#define XC_FRAME_ERT 62259u     /* 0.95 in Q16 */
#define XC_FRAME_LIGHT_PHI 64u
#define XC_FRAME_ORBIT_STEPS 36u

/* The sphere's value at (x, y, z), bit for bit make_sphere's. */
static inline uint8_t xc_frame_sphere_value(uint32_t x, uint32_t y, uint32_t z)
{
    const int32_t dx = 2 * (int32_t)x - 127, dy = 2 * (int32_t)y - 127, dz = 2 * (int32_t)z - 127;
    const uint32_t lhs = 65025u * (uint32_t)(dx * dx + dy * dy + dz * dz); /* <= 65025 * 48387 < 2^32 */
    uint32_t lo = 0, hi = 255;  /* the answer is in lo .. hi */
    while (lo < hi) {           /* (28584 - 48 k)^2 falls as k rises */
        const uint32_t k = (lo + hi + 1u) / 2u, t = 28584u - 48u * k;
        if (lhs <= t * t)
            lo = k;
        else
            hi = k - 1u;
    }
    return (uint8_t)lo;
}

static inline void xc_frame_sphere(uint8_t *out)
{
    uint32_t x, y, z, i = 0;
    for (z = 0; z < XC_FRAME_N; ++z)
        for (y = 0; y < XC_FRAME_N; ++y)
            for (x = 0; x < XC_FRAME_N; ++x)
                out[i++] = xc_frame_sphere_value(x, y, z);
}

/* The classification map: value >> 5. */
static inline void xc_frame_classify_map(uint8_t map[256])
{
    uint32_t i;
    for (i = 0; i < 256u; ++i)
        map[i] = (uint8_t)(i >> 5);
}

static inline uint32_t xc_frame_value_alpha(uint32_t material)
{
    return (255u * material + 3u) / 7u;
}

/* rows x 256 bytes (rows = XC_FRAME_MATERIALS): value ramp x gradient ramp. */
static inline void xc_frame_opacity(uint8_t *opacity)
{
    uint32_t m, g;
    for (m = 0; m < XC_FRAME_MATERIALS; ++m)
        for (g = 0; g < 256u; ++g) {
            const uint32_t ramp = g < 8u ? g : 8u;
            const uint32_t a = (xc_frame_value_alpha(m) * ramp + 4u) / 8u;
            opacity[m * 256u + g] = (uint8_t)(a < XC_FRAME_MIN_OPACITY ? 0u : a);
        }
}

/* Eight materials: warm to pale, mostly diffuse. */
static inline void xc_frame_materials(vsh_material *m)
{
    uint32_t i;
    for (i = 0; i < XC_FRAME_MATERIALS; ++i) {
        m[i].ka = (vsh_uq15)(VSH_UQ15_ONE / 8u);
        m[i].kd = (vsh_uq15)(VSH_UQ15_ONE - VSH_UQ15_ONE / 8u);
        m[i].r = (uint8_t)(255u - 10u * i);
        m[i].g = (uint8_t)(120u + 15u * i);
        m[i].b = (uint8_t)(60u + 20u * i);
        m[i].a = (uint8_t)xc_frame_value_alpha(i);
    }
}

static inline void xc_frame_view_params(vsh_render_params *p)
{
    p->nx = p->ny = p->nz = XC_FRAME_N;
    p->spacing[0] = p->spacing[1] = p->spacing[2] = 256; /* 1.0 in UQ8.8 */
    p->dir[0] = 3;
    p->dir[1] = 2;
    p->dir[2] = 8;
    p->up[0] = 0;
    p->up[1] = 1;
    p->up[2] = 0;
    p->width = p->height = XC_FRAME_WIDTH;
    p->ert_threshold = XC_FRAME_ERT;
}

/* Frame f's light: one step of the orbit per frame. */
static inline vsh_status xc_frame_light(uint32_t frame, vsh_light *light)
{
    const uint32_t theta = (256u * (frame % XC_FRAME_ORBIT_STEPS) + XC_FRAME_ORBIT_STEPS / 2u) / XC_FRAME_ORBIT_STEPS;
    return vsh_light_from_codes(XC_FRAME_LIGHT_PHI, theta & 255u, light);
}

#endif /* XC_FRAME_SCENE_H */
