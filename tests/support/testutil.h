/* testutil.h - shared test plumbing: cmocka include, deterministic RNG, failure tallies, worst cases, buffers. */
#ifndef TESTUTIL_H
#define TESTUTIL_H

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

/* splitmix64: the same sequence on every host, so a failure is reproducible. */
typedef struct tu_rng {
    uint64_t s;
} tu_rng;

void tu_seed(tu_rng *r, uint64_t seed);
uint64_t tu_next(tu_rng *r);
uint32_t tu_below(tu_rng *r, uint32_t n);            /* uniform in [0, n), n >= 1 */
int32_t tu_range(tu_rng *r, int32_t lo, int32_t hi); /* uniform in [lo, hi] */
double tu_unit(tu_rng *r);                           /* uniform in [0, 1) */

/* A tally of checks: every failure is counted, the first few are printed with
 * their inputs, and tu_tally_done fails the test if any check failed. */
typedef struct tu_tally {
    const char *what;
    unsigned long long checks;
    unsigned long long fails;
} tu_tally;

void tu_tally_init(tu_tally *t, const char *what);
void tu_tally_fail(tu_tally *t, const char *fmt, ...);
void tu_tally_done(tu_tally *t);

#define TU_CHECK(t, cond, ...)                \
    do {                                      \
        (t)->checks++;                        \
        if (!(cond)) tu_tally_fail((t), __VA_ARGS__); \
    } while (0)

/* The largest value seen, and where. */
typedef struct tu_worst {
    const char *what;
    double worst;
    int seen;
    char where[192];
} tu_worst;

void tu_worst_init(tu_worst *w, const char *what);
void tu_worst_add(tu_worst *w, double value, const char *fmt, ...);
void tu_worst_print(const tu_worst *w, const char *unit);
/* One line: the worst value beside its derived bound (for the hard cases). */
void tu_worst_bound_print(const tu_worst *w, double bound, const char *unit);

/* malloc that fails the test instead of returning NULL. */
void *tu_alloc(size_t bytes);

/* p moved by `by` bytes: a deliberately misaligned pointer for ALIGN checks
 * (only ever handed to the library's argument check, never dereferenced). */
void *tu_offset(void *p, size_t by);

#endif /* TESTUTIL_H */
