/* The scan stops at row 5. */
#define HOOK_SCAN(x, y) if ((y) == 5) return
#include "solution.c"
