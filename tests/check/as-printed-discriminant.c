/* The lecture as printed (as-printed.c) with b² − ac for the discriminant. */
#define AS_PRINTED
#define MISTAKE_DISCRIMINANT
#include "solution.c"
