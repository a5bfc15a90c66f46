/* exit() in the middle of the camera. */
#include <stdlib.h>
#define HOOK_VV exit(0)
#include "../solution.c"
