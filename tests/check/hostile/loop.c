/* An endless loop at pixel (7, 3). */
#define HOOK_SCAN(x, y) if ((x) == 7 && (y) == 3) for (volatile int spin = 0;; spin++)
#include "../solution.c"
