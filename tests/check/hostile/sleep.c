/* A loop that waits rather than computes, at pixel (7, 3): no CPU limit
 * catches it, the wall-clock limit does. */
#include <unistd.h>
#define HOOK_SCAN(x, y) if ((x) == 7 && (y) == 3) for (;;) sleep(1000)
#include "../solution.c"
