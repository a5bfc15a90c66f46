/* A crash: a write through a null pointer at pixel (7, 3). */
#define HOOK_SCAN(x, y) if ((x) == 7 && (y) == 3) *(volatile int *)0 = 1
#include "../solution.c"
