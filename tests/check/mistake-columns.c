/* The loops the other way round: columns outside, rows inside. */
#define MISTAKE_COLUMNS
#include "solution.c"
