/*
 * race.c — tests: a data race on purpose, for `make test TSAN=1` to see.
 *
 * Two threads made by thrd_create add to one plain int with no ordering
 * between them. tests/tsan/threads.sh requires ThreadSanitizer to report
 * it: the suite's clean runs mean something only if a race in C11 threads,
 * started the way render.c starts them, is caught.
 */
#include <stdio.h>
#include <threads.h>

static int counter; /* written by both threads, unguarded */

static int add(void *arg)
{
    (void)arg;
    for (int i = 0; i < 1000; i++)
        counter++;
    return 0;
}

int main(void)
{
    thrd_t t;
    if (thrd_create(&t, add, NULL) != thrd_success)
        return 1;
    add(NULL);
    thrd_join(t, NULL);
    printf("%d\n", counter);
    return 0;
}
