/* plan.h - shading plans: a scene's effects, and a kernel specialised for exactly those.
 *
 * A plan is built once from a scene (lights, materials, view, effect
 * switches).  It works out which effects the scene really needs and binds a
 * kernel compiled for exactly that set, so a scene pays for what it uses and
 * nothing else:
 *
 *   ambient   every material with Kd = Ks = 0 (or no light): one table read
 *             per voxel, no normal lookup at all
 *   diffuse   one light: the plain table kernel of shade.h itself, on a
 *             material table with the light's colour folded in - the same
 *             function, so the same instructions per voxel
 *   lights    two to eight: one pass of the light loop per light, each adding
 *             the same fixed work (two F/G reads, one table read, two adds)
 *   specular  Blinn-Phong with H = normalize(L + V), constant for a
 *             directional light and an orthographic view: N.H comes from the
 *             same F/G tables at H's codes, (N.H)^n from a per-material power
 *             table; a kernel without it has no specular code at all
 *   opacity   alpha = table[material][magnitude code]; a voxel it makes fully
 *             transparent is written as 0 before any shading work
 *   sides     one- or two-sided, a separate instantiation each
 *   depth cue for the renderer: attenuation from front to back, per slice
 *
 * No kernel tests a switch per voxel: each combination is its own loop,
 * instantiated from one body with compile-time constant flags.  Per voxel
 * there is no multiplication.
 *
 * Shading (all integer; n_l = N.L of light l after sides, zero gradient
 * -> 0, at VSH_OPT_NL_BITS levels as in shade.h; h_l = N.H likewise at
 * VSH_OPT_SPEC_BITS levels):
 *
 *   out_c = min(255, round( Ka A col_c
 *                 + sum_l  I_l c_lc (Kd col_c n_l + Ks 255 h_l^shininess) ))
 *
 * with A the ambient intensity, I_l the light's intensity and c_lc its colour
 * (all UQ1.15 in [0, 1]), col_c the material's colour (0 .. 255).
 * With one light and no specular the sum is one term, rounded exactly (an
 * RGBA8 table as in material.h, clamped at 255).  Otherwise each term is
 * kept in Q2 (quarter levels) in 16-bit lanes, two words per table entry
 * (R | G << 16, B), summed, clamped to 255 and rounded: at most 1/8 level per
 * term from the lanes, stated and tested against a double reference.
 */
#ifndef VSH_PLAN_H
#define VSH_PLAN_H

#include "volshade/shade.h"

#ifdef __cplusplus
extern "C" {
#endif

#define VSH_PLAN_MAX_LIGHTS 8u

typedef struct vsh_scene_light {
    int32_t dir[3];       /* towards the light, any scale, |component| <= 2^24 */
    vsh_uq15 colour[3];   /* R, G, B, each 0 .. VSH_UQ15_ONE */
    vsh_uq15 intensity;   /* 0 .. VSH_UQ15_ONE */
} vsh_scene_light;

typedef struct vsh_scene_material {
    vsh_uq15 ka, kd, ks;   /* 0 .. VSH_UQ15_ONE each */
    uint8_t shininess;     /* Blinn-Phong exponent, 1 .. 255 (ignored when ks = 0) */
    uint8_t r, g, b, a;    /* colour and opacity */
    /* Opacity by gradient magnitude code: alpha = a * ramp(magnitude), the ramp
     * 0 up to mag_lo, linear to 1 at mag_hi and above.  mag_lo = mag_hi = 0
     * means no ramp (alpha = a for every voxel). */
    uint8_t mag_lo, mag_hi;
} vsh_scene_material;

/* Effect switches: an effect is used when its switch is on *and* the scene
 * needs it (a light, a non-zero coefficient, a ramp).  VSH_EFFECTS_ALL turns
 * all on. */
#define VSH_EFFECT_DIFFUSE 0x01u
#define VSH_EFFECT_SPECULAR 0x02u
#define VSH_EFFECT_OPACITY 0x04u
#define VSH_EFFECT_DEPTH_CUE 0x08u
#define VSH_EFFECTS_ALL 0x0Fu

typedef struct vsh_scene {
    vsh_layout layout;         /* tables' layout */
    const vsh_q14 *tables;     /* vsh_tables_build output or ROM */
    size_t table_bytes;
    const vsh_scene_light *lights;
    uint32_t n_lights;         /* 0 .. VSH_PLAN_MAX_LIGHTS */
    const vsh_scene_material *materials;
    uint32_t n_materials;      /* 1 .. 256 */
    int32_t view[3];           /* from the eye into the volume (specular only) */
    vsh_uq15 ambient;          /* ambient intensity A */
    vsh_sides sides;
    uint32_t effects;          /* VSH_EFFECT_* switches */
    vsh_uq15 depth_front, depth_back; /* depth-cue attenuation at the first and last slice */
} vsh_scene;

/* Which kernel family a plan bound (for reports and tests). */
typedef enum vsh_plan_kernel {
    VSH_PLAN_AMBIENT = 1, /* no normal lookup */
    VSH_PLAN_DIFFUSE1 = 2, /* the plain table kernel of shade.h */
    VSH_PLAN_LANES = 3     /* lights loop / specular / opacity: lane accumulation */
} vsh_plan_kernel;

typedef struct vsh_plan vsh_plan;
typedef void (*vsh_plan_fn)(const vsh_plan *plan, const uint32_t *voxels, uint32_t *rgba, size_t n);

/* Treat as opaque; filled by vsh_plan_build.  Points into the workspace. */
struct vsh_plan {
    uint32_t effects;          /* effects in use (VSH_EFFECT_*) */
    vsh_plan_kernel family;
    vsh_layout layout;
    vsh_sides sides;
    vsh_plan_fn kernel;
    vsh_shader shader;         /* DIFFUSE1: the plain kernel's shader */
    const vsh_q14 *tables;
    uint32_t material_mask;
    uint32_t n_lights;         /* lights shaded (lights with zero intensity dropped) */
    uint8_t light_phi[VSH_PLAN_MAX_LIGHTS], light_theta[VSH_PLAN_MAX_LIGHTS];
    uint8_t half_phi[VSH_PLAN_MAX_LIGHTS], half_theta[VSH_PLAN_MAX_LIGHTS];
    const uint32_t *ambient_lanes;                 /* rows x 2 words */
    const uint32_t *diffuse_lanes[VSH_PLAN_MAX_LIGHTS]; /* rows x levels x 2 */
    const uint32_t *specular_lanes[VSH_PLAN_MAX_LIGHTS];
    const uint32_t *ambient_rgba;                  /* AMBIENT: rows words */
    const uint8_t *opacity;                        /* rows x 256, or NULL */
    uint32_t *table_words;                         /* the workspace, for the report */
    size_t table_bytes;                            /* bytes of plan tables in use */
    uint32_t depth_front, depth_back;              /* UQ1.15, for the renderer */
};

/* Workspace bytes the plan needs for this scene (4-byte aligned).  Errors:
 * NULL (bytes), and those vsh_plan_build gives for the scene itself. */
vsh_status vsh_plan_workspace_size(const vsh_scene *scene, size_t *bytes);

/* Builds the plan (all multiplications happen here, none per voxel).
 * Errors: NULL (plan, scene, workspace, tables, materials, lights when
 * n_lights > 0), RANGE (counts, coefficients above 1, shininess 0 with
 * ks > 0, sides, effect bits, a light or view component beyond 2^24, ramp
 * mag_lo > mag_hi), LAYOUT (unknown layout, or one left out of
 * VSH_OPT_PLAN_LAYOUTS), SIZE (tables or workspace too small), ALIGN
 * (tables not 2-byte or workspace not 4-byte aligned), ZERO (a zero light
 * vector, a zero view or half vector when specular is used).  Nothing is
 * written to the plan or the workspace on an error. */
vsh_status vsh_plan_build(vsh_plan *plan, const vsh_scene *scene, void *workspace, size_t bytes);

/* Replaces a built plan's opacity table (alpha = table[material][magnitude
 * code], rows of 256 bytes, as many rows as the plan's material table) by
 * the caller's, e.g. transfer.h's vsh_tf_opacity_table with a piecewise-linear
 * gradient ramp, which the one-segment mag_lo/mag_hi ramp cannot express.
 * The plan must use the opacity effect (built with a material ramp and
 * VSH_EFFECT_OPACITY); the table is not copied and must outlive the plan's
 * use.  Errors: NULL (plan, table), RANGE (a plan without the opacity
 * effect), SIZE (bytes below rows * 256).  Nothing is changed on an error. */
vsh_status vsh_plan_set_opacity(vsh_plan *plan, const uint8_t *table, size_t bytes);

/* Shades n voxels with the plan's kernel.  Errors: NULL (plan, voxels,
 * rgba, or a plan never built), or vsh_shade's for a DIFFUSE1 plan. */
vsh_status vsh_plan_shade(const vsh_plan *plan, const uint32_t *voxels, uint32_t *rgba, size_t n);

/* Depth-cue factor of slice k of n_slices front to back, UQ1.15 (1.0 without
 * depth cueing): linear from depth_front to depth_back (depth_front for a
 * single slice, or k or n_slices out of range; n_slices at most 65,536). */
vsh_uq15 vsh_plan_depth_factor(const vsh_plan *plan, uint32_t k, uint32_t n_slices);

#ifdef __cplusplus
}
#endif

#endif /* VSH_PLAN_H */
