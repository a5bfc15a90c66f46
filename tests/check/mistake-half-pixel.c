/* One planted mistake in the worked answer (solution.c). */
#define MISTAKE_HALF_PIXEL
#include "solution.c"
