/* stack_paint.c - the stack's high-water mark: paint the unused stack once, later find the deepest overwritten word.
 *
 * The stack is [__stack_bottom, __stack_top) of the linker script, growing
 * down.  bm_stack_paint (called by crt0 before bm_main) fills everything
 * below its own frame, less a margin, with a pattern; bm_stack_used scans up
 * from __stack_bottom for the first word that no longer holds it.  A frame
 * that reserves words it never writes is under-counted by those words; the
 * margin (the painter's own frame and the calls that leave it) is counted as
 * used.
 */
#include "bm_runtime.h"

extern uint32_t __stack_bottom[];
extern uint32_t __stack_top[];

#define BM_STACK_PATTERN 0x5afec0deu
#define BM_PAINT_MARGIN_WORDS 16u

void bm_stack_paint(void)
{
    volatile uint32_t *word = __stack_bottom;
    volatile uint32_t *const end = (volatile uint32_t *)__builtin_frame_address(0) - BM_PAINT_MARGIN_WORDS;
    while (word < end)
        *word++ = BM_STACK_PATTERN;
}

uint32_t bm_stack_used(void)
{
    const volatile uint32_t *word = __stack_bottom;
    while (word < __stack_top && *word == BM_STACK_PATTERN)
        ++word;
    return (uint32_t)((uintptr_t)__stack_top - (uintptr_t)word);
}

uint32_t bm_stack_size(void)
{
    return (uint32_t)((uintptr_t)__stack_top - (uintptr_t)__stack_bottom);
}
