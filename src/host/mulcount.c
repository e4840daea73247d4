/* mulcount.c - the multiplication counter of the counted kernel builds (mulcount.h). */
#include "volshade/mulcount.h"

unsigned long long vsh_mul_count = 0;
