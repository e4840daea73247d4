/* mulcount.c - the multiplication counter of the counted kernel builds (mulcount.h). */
#include "vsh_instrument/mulcount.h"

unsigned long long vsh_mul_count = 0;
