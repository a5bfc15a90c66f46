/* Three children that sleep forever, started in calc_VV. */
#include <unistd.h>
#define HOOK_VV for (int i = 0; i < 3; i++) if (fork() == 0) for (;;) sleep(1000)
#include "../solution.c"
