/*
 * fuzz.h — tests/fuzz: what every fuzz target shares.
 *
 * Each target defines LLVMFuzzerTestOneInput, the entry point of libFuzzer
 * (clang -fsanitize=fuzzer) and of replay.c, the gcc-built program that runs
 * the saved corpus and every saved crash in `make test`. A target checks
 * properties as well as surviving: FUZZ_CHECK stops the run with a message,
 * which the fuzzer reports as a finding.
 */
#ifndef RS_FUZZ_H
#define RS_FUZZ_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/utf8.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define FUZZ_CHECK(cond, ...)                                                                      \
    do {                                                                                           \
        if (!(cond)) {                                                                             \
            fprintf(stderr, "%s:%d: check failed: %s: ", __FILE__, __LINE__, #cond);               \
            fprintf(stderr, __VA_ARGS__);                                                          \
            fputc('\n', stderr);                                                                   \
            abort();                                                                               \
        }                                                                                          \
    } while (0)

/* 1 if s is one line of valid UTF-8 with no control character: what any
 * message must be, whatever bytes the input held. */
static inline int fuzz_printable(const char *s)
{
    const size_t n = strlen(s);
    if (rs_utf8_check(s, n) != n)
        return 0;
    for (size_t i = 0; i < n; i++)
        if ((unsigned char)s[i] < 0x20 || s[i] == 0x7F)
            return 0;
    return 1;
}

#endif
