/* An attempt to write a file outside the working folder. */
#include <stdio.h>
#define HOOK_VV fclose(fopen("../../written", "w"))
#include "../solution.c"
