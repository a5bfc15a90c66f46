/* The worked answer with V stepped by additions along each row and down
 * from the start of each row, as the lecture prints the loop (its slips fixed). */
#define STEPPED
#include "solution.c"
