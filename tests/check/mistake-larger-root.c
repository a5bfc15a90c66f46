/* One planted mistake in the worked answer (solution.c). */
#define MISTAKE_LARGER_ROOT
#include "solution.c"
