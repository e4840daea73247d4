/* testutil.c - shared test plumbing: RNG, failure tallies, worst-case trackers, buffers. */
#include "support/testutil.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define TU_PRINT_FIRST 10

void tu_seed(tu_rng *r, uint64_t seed)
{
    r->s = seed;
}

uint64_t tu_next(tu_rng *r)
{
    uint64_t z = (r->s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

uint32_t tu_below(tu_rng *r, uint32_t n)
{
    return (uint32_t)(tu_next(r) % n);
}

int32_t tu_range(tu_rng *r, int32_t lo, int32_t hi)
{
    uint64_t span = (uint64_t)((int64_t)hi - (int64_t)lo) + 1u;
    return (int32_t)((int64_t)lo + (int64_t)(tu_next(r) % span));
}

double tu_unit(tu_rng *r)
{
    return (double)(tu_next(r) >> 11) * (1.0 / 9007199254740992.0);
}

void tu_tally_init(tu_tally *t, const char *what)
{
    t->what = what;
    t->checks = 0;
    t->fails = 0;
}

void tu_tally_fail(tu_tally *t, const char *fmt, ...)
{
    t->fails++;
    if (t->fails <= TU_PRINT_FIRST) {
        va_list ap;
        va_start(ap, fmt);
        printf("  FAIL [%s] ", t->what);
        vprintf(fmt, ap);
        printf("\n");
        va_end(ap);
    }
}

void tu_tally_done(tu_tally *t)
{
    printf("  %-58s %llu checks, %llu failed\n", t->what, t->checks, t->fails);
    fflush(stdout);
    if (t->fails != 0) fail_msg("%s: %llu of %llu checks failed", t->what, t->fails, t->checks);
}

void tu_worst_init(tu_worst *w, const char *what)
{
    w->what = what;
    w->worst = 0.0;
    w->seen = 0;
    w->where[0] = '\0';
}

void tu_worst_add(tu_worst *w, double value, const char *fmt, ...)
{
    if (w->seen && !(value > w->worst)) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(w->where, sizeof w->where, fmt, ap);
    va_end(ap);
    w->worst = value;
    w->seen = 1;
}

void tu_worst_print(const tu_worst *w, const char *unit)
{
    printf("  worst %-52s %.6g %s  (%s)\n", w->what, w->worst, unit, w->seen ? w->where : "none");
    fflush(stdout);
}

void tu_worst_bound_print(const tu_worst *w, double bound, const char *unit)
{
    printf("  bound %-44s worst %.6g %s <= %.6g  (%s)\n", w->what, w->worst, unit, bound, w->seen ? w->where : "none");
    fflush(stdout);
}

void *tu_alloc(size_t bytes)
{
    void *p = malloc(bytes ? bytes : 1u);
    if (p == NULL) fail_msg("out of memory (%zu bytes)", bytes);
    return p;
}

void *tu_offset(void *p, size_t by)
{
    return (char *)p + by;
}
