/* One planted mistake in the worked answer (solution.c). */
#define MISTAKE_ROW_RESET
#include "solution.c"
