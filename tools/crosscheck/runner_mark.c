/* runner_mark.c - the two markers the trace analyzer scopes a measurement by: only what runs between them counts. */

void xc_mark_begin(void);
void xc_mark_end(void);

/* Kept in their own object so no call to them is ever inlined or removed:
 * each is one translation block ("jr ra" and its delay slot) that the qemu
 * exec log names by symbol. */
void xc_mark_begin(void) { __asm__ volatile("" ::: "memory"); }
void xc_mark_end(void) { __asm__ volatile("" ::: "memory"); }
