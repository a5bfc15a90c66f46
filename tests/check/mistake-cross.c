/* One planted mistake in the worked answer (solution.c). */
#define MISTAKE_CROSS
#include "solution.c"
