/*
 * fuzz_options.c — tests/fuzz: the reading options (core/options.h).
 *
 * The input is a list of arguments separated by NUL bytes, read the way every
 * command reads them: rs_options_read_arg on each, and a word that is no
 * reading option skipped. Properties checked: an option read moves past
 * exactly one or two words and never past the end, a refused one leaves a
 * printable message, and the slips set are only the lecture's four.
 */
#include "fuzz.h"

#include "core/options.h"

#define ARGS_MAX 64

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    /* one NUL-terminated copy, split in place: each argument is a C string */
    char *buf = malloc(size + 1);
    if (!buf)
        return 0;
    memcpy(buf, data, size);
    buf[size] = '\0';
    char *argv[ARGS_MAX + 1];
    int argc = 0;
    for (size_t i = 0; i <= size && argc < ARGS_MAX;) {
        argv[argc++] = buf + i;
        i += strlen(buf + i) + 1;
    }
    argv[argc] = NULL;

    rs_options o = rs_options_default();
    const unsigned all = rs_reading_as_written().errata;
    for (int i = 0; i < argc;) {
        rs_error e;
        const int before = i;
        rs_option_arg t = rs_options_read_arg(&o, argc, argv, &i, &e);
        if (t == RS_OPTION_OTHER) {
            FUZZ_CHECK(i == before, "a word not taken moved the index");
            i++;
        } else if (t == RS_OPTION_BAD) {
            char line[2048];
            rs_error_format(&e, line, sizeof line);
            FUZZ_CHECK(fuzz_printable(line), "message not printable: %s", line);
            FUZZ_CHECK(strncmp(line, "--", 2) == 0, "message names no option: %s", line);
            i++;
        } else {
            FUZZ_CHECK(i == before + 1 || i == before + 2, "moved from %d to %d", before, i);
            FUZZ_CHECK(i <= argc, "moved past the end");
        }
        FUZZ_CHECK((o.reading.errata & ~all) == 0, "unknown slip bits %#x", o.reading.errata);
        FUZZ_CHECK(o.formula == RS_FORMULA_STABLE || o.formula == RS_FORMULA_NAIVE, "formula");
    }
    free(buf);
    return 0;
}
