/* runner_io.h - what both MIPS trace runners share: files, big-endian fields, the job file, the report lines. */
#ifndef XC_RUNNER_IO_H
#define XC_RUNNER_IO_H

#include <stddef.h>
#include <stdint.h>

#include "volshade/host.h"
#include "volshade/plan.h"
#include "job_format.h"

/* Reads the whole file into buf (at most cap bytes); returns its size, or
 * stops the runner with a message when it cannot be opened or is larger. */
size_t xc_read_file(const char *path, uint8_t *buf, size_t cap);

/* 1 when the strings are equal (the runners have no libc strcmp). */
int xc_same(const char *a, const char *b);

uint32_t xc_be32(const uint8_t *p);
uint32_t xc_be16(const uint8_t *p);
uint32_t xc_parse_u32(const char *text);

/* FNV-1a over words, each fed most significant byte first (nvol.h's order). */
uint32_t xc_fnv_words(uint32_t hash, const uint32_t *words, size_t n);

/* A parsed job file (job_format.h); the pointers point into the caller's buffer. */
typedef struct xc_job {
    uint32_t light_phi, light_theta, sides;
    uint32_t n_materials, material_rows, n_voxels;
    const uint8_t *float_light;     /* 3 float words */
    const uint8_t *materials;       /* n_materials records */
    const uint8_t *float_materials; /* material_rows records */
    const uint8_t *trad_voxels;     /* n_voxels records */
    const uint8_t *float_voxels;    /* n_voxels records */
} xc_job;

/* Checks the magic, the counts and the size; stops the runner on a bad file. */
void xc_job_parse(const uint8_t *buf, size_t bytes, xc_job *job);
void xc_job_materials(const xc_job *job, vsh_material *out);
void xc_job_trad_voxels(const xc_job *job, vsh_trad_voxel *out);
void xc_job_float_shader(const xc_job *job, vsh_trad_float_material *materials, vsh_trad_float_shader *shader);
void xc_job_float_voxels(const xc_job *job, vsh_float_voxel *out);

/* A parsed plan job file (job_format.h); the pointers point into the caller's buffer. */
typedef struct xc_plan_job {
    uint32_t layout, sides, effects, ambient, depth_front, depth_back;
    int32_t view[3];
    uint32_t n_lights, n_materials, n_voxels;
    const uint8_t *lights;    /* n_lights records */
    const uint8_t *materials; /* n_materials records */
} xc_plan_job;

/* Checks the magic, the counts and the size; stops the runner on a bad file. */
void xc_plan_job_parse(const uint8_t *buf, size_t bytes, xc_plan_job *job);
/* The scene of the job, its lights and materials decoded into the caller's
 * arrays (VSH_PLAN_MAX_LIGHTS and 256 entries); the tables are left to the
 * caller. */
void xc_plan_job_scene(const xc_plan_job *job, vsh_scene_light *lights, vsh_scene_material *materials,
                       vsh_scene *scene);

/* Report lines "xc KEY VALUE" on stdout, which the host parses. */
void xc_report_u32(const char *key, uint32_t value);
void xc_report_hex(const char *key, uint32_t value);

/* "xc error MESSAGE DETAIL" and exit status 2. */
void xc_fail(const char *message, const char *detail);

#endif /* XC_RUNNER_IO_H */
