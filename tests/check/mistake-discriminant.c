/* One planted mistake in the worked answer (solution.c). */
#define MISTAKE_DISCRIMINANT
#include "solution.c"
