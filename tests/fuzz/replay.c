/*
 * replay.c — tests/fuzz: runs a fuzz target on saved inputs, with no fuzzer.
 *
 *     replay-TARGET FILE...   runs each file through LLVMFuzzerTestOneInput
 *
 * Built with gcc (and the sanitizers under SAN=1) and run by `make test` on
 * each target's saved corpus and on every input that ever made it fail
 * (tests/fuzz/TARGET/ and tests/fuzz/crashes/TARGET/): a fixed finding must
 * stay fixed. Prints one TAP line per file.
 */
#include "fuzz.h"

/* The bytes of the file at path in a new buffer (*n of them), or NULL. */
static unsigned char *slurp(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    size_t cap = 1 << 16;
    unsigned char *buf = malloc(cap);
    *n = 0;
    while (buf) {
        *n += fread(buf + *n, 1, cap - *n, f);
        if (*n < cap)
            break;
        unsigned char *q = realloc(buf, cap * 2);
        if (!q)
            free(buf);
        buf = q;
        cap *= 2;
    }
    if (buf && ferror(f)) {
        free(buf);
        buf = NULL;
    }
    fclose(f);
    return buf;
}

int main(int argc, char **argv)
{
    /* All files are read first: a target may change the working folder. */
    unsigned char **data = calloc((size_t)argc, sizeof *data);
    size_t *size = calloc((size_t)argc, sizeof *size);
    if (!data || !size)
        return 1;
    for (int i = 1; i < argc; i++)
        data[i] = slurp(argv[i], &size[i]);
    int failed = 0;
    for (int i = 1; i < argc; i++) {
        /* each target copies the input into a buffer of its exact size */
        if (data[i])
            LLVMFuzzerTestOneInput(data[i], size[i]);
        failed += !data[i];
        /* standard output may be /dev/null (fuzz_cli): the TAP lines go to stderr */
        fprintf(stderr, "%sok %d - %s\n", data[i] ? "" : "not ", i, argv[i]);
        free(data[i]);
    }
    free(data);
    free(size);
    return failed != 0;
}
