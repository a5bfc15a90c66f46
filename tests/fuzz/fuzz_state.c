/*
 * fuzz_state.c — tests/fuzz: a state's text (base/state.h) and a figure's
 * bytes that may carry one (base/state_embed.h).
 *
 * The input is read as a state of either form, and as a PNG, SVG or PDF.
 * Properties checked: a refused state says a message that names a field
 * or a position, in printable UTF-8; an accepted one writes a line and a
 * file that read back to the same state, and its scene path, if it may be
 * opened, never climbs out of the state's folder; rs_state_find never
 * reads past the input (the sanitizers' build) and gives a bounded string.
 */
#include "fuzz.h"

#include "base/state.h"
#include "base/state_embed.h"

static rs_state s, again;
static char text[3 * RS_STATE_MAX];

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *buf = malloc(size ? size : 1); /* exactly the input: a read past it is a finding */
    if (!buf)
        return 0;
    memcpy(buf, data, size);
    rs_error e;
    if (rs_state_parse(&s, buf, size, "fuzz.raystep", &e) != RS_OK) {
        char line[2048];
        rs_error_format(&e, line, sizeof line);
        FUZZ_CHECK(fuzz_printable(line), "message not printable: %s", line);
        FUZZ_CHECK(strstr(line, "field") || strstr(line, "state"), "message names no field: %s", line);
        FUZZ_CHECK(e.line > 0 || strstr(line, "bytes"), "message gives no position: %s", line);
    } else {
        for (int form = RS_STATE_LINE; form <= RS_STATE_FILE; form++) {
            const size_t n = rs_state_write(&s, (rs_state_form)form, text, sizeof text);
            FUZZ_CHECK(n < sizeof text, "a state of %zu bytes", n);
            FUZZ_CHECK(rs_state_parse(&again, text, n, NULL, &e) == RS_OK, "written, not read: %s", e.msg);
            FUZZ_CHECK(again.step == s.step && again.hash == s.hash && strcmp(again.scene, s.scene) == 0 &&
                           again.yaw == s.yaw && again.settings.npixel == s.settings.npixel,
                       "read back otherwise");
        }
        char path[4096];
        if (rs_state_scene_path(&s, NULL, "dir/", path, sizeof path, &e) == RS_OK && s.scene[0] != '/')
            FUZZ_CHECK(strncmp(path, "dir/", 4) == 0 && !strstr(path, "/../") && strncmp(path + 4, "../", 3) != 0,
                       "a path out of the folder: %s", path);
    }
    char found[256];
    const long got = rs_state_find(data, size, found, sizeof found);
    FUZZ_CHECK(got <= (long)sizeof found - 1, "found %ld bytes", got);
    free(buf);
    return 0;
}
