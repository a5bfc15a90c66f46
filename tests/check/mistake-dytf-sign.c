/* One planted mistake in the worked answer (solution.c). */
#define MISTAKE_DYTF_SIGN
#include "solution.c"
