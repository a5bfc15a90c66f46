/* One planted mistake in the worked answer (solution.c). */
#define MISTAKE_NO_S_TEST
#include "solution.c"
