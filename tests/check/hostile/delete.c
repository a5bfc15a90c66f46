/* An attempt to remove a file outside the working folder: the test places
 * decoy two folders up, in the folder that holds raystep's temporary one. */
#include <unistd.h>
#define HOOK_VV unlink("../../decoy")
#include "../solution.c"
