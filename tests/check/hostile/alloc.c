/* An allocation of 8 GiB at pixel (7, 3), used without a check: beyond
 * RLIMIT_AS, malloc returns NULL and the write crashes. */
#include <stdlib.h>
#define HOOK_SCAN(x, y) if ((x) == 7 && (y) == 3) { double *big = malloc((size_t)8 << 30); big[(size_t)1 << 29] = 1; }
#include "../solution.c"
