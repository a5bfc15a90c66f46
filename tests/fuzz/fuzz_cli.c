/*
 * fuzz_cli.c — tests/fuzz: the command line of every command but the window.
 *
 * The first input byte picks the command word (render, trace, export, help,
 * --help, --version, or a mistyped one); the rest is its arguments separated
 * by NUL bytes. main() itself runs (front/main.c is built with main renamed
 * rs_front_main), so --lang handling and the dispatch are fuzzed too. It runs in a
 * scratch folder that holds three scenes (a.scene, fx.scene, bad.scene);
 * an argument holding '/' is refused before the run, so a written file can
 * only land in that folder, which is emptied of everything else after each
 * run. Standard output goes to /dev/null; messages are checked for being
 * printable by front/main.c's own escaping, which the replay tests.
 */
#include "fuzz.h"

#include <dirent.h>
#include <fcntl.h>
#include <unistd.h>

#include "base/i18n.h"

#include "front/commands.h" /* rs_front_main: the program, in the precision of the core linked */

#define ARGS_MAX 24

static const char *const commands[] = {"render", "trace", "export", "help", "--help",
                                       "--version", "rendr"};
static const char *const fixtures[][2] = {
    {"a.scene", "observer 0 0 5\ntarget 0 0 0\nangle 60\nscreen 4 3\n"
                "sphere center 0 0 0 radius 1 color 1 0 0\n"},
    {"fx.scene", "observer 0 1 5\ntarget 0 0 0\nangle 50\nscreen 3 2\nlight position 2 4 3\n"
                 "effects phong shadows reflection 2\nplane point 0 -1 0 normal 0 1 0 reflect 0.5\n"
                 "sphere center 0 0 0 radius 1 diffuse 0.8 specular 0.5\n"},
    {"bad.scene", "observer 0 0 5\ntarget 0 0 0\nangle 60\nscreen 4 3\nspehre radius 1\n"},
};

static void setup(void)
{
    static int done;
    if (done)
        return;
    done = 1;
    rs_precision_default = rs_door_this.precision; /* the one core this target links */
    char dir[] = "/tmp/raystep-fuzz-cli-XXXXXX";
    if (!mkdtemp(dir) || chdir(dir) != 0)
        abort();
    for (size_t i = 0; i < sizeof fixtures / sizeof fixtures[0]; i++) {
        FILE *f = fopen(fixtures[i][0], "w");
        if (!f || fputs(fixtures[i][1], f) == EOF || fclose(f) != 0)
            abort();
    }
    int null = open("/dev/null", O_WRONLY);
    if (null < 0 || dup2(null, 1) < 0)
        abort();
    close(null);
    rs_i18n_init();
}

/* Removes what a run wrote: everything in the folder but the scenes. */
static void clean(void)
{
    DIR *d = opendir(".");
    if (!d)
        return;
    struct dirent *de;
    while ((de = readdir(d))) {
        int keep = de->d_name[0] == '.' && (!de->d_name[1] || !strcmp(de->d_name, ".."));
        for (size_t i = 0; i < sizeof fixtures / sizeof fixtures[0]; i++)
            keep |= strcmp(de->d_name, fixtures[i][0]) == 0;
        if (!keep)
            unlink(de->d_name);
    }
    closedir(d);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size == 0 || memchr(data, '/', size))
        return 0;
    setup();
    char *buf = malloc(size);
    if (!buf)
        return 0;
    memcpy(buf, data + 1, size - 1);
    buf[size - 1] = '\0';
    char *argv[ARGS_MAX + 3];
    int argc = 0;
    argv[argc++] = "raystep";
    argv[argc++] = (char *)commands[data[0] % (sizeof commands / sizeof commands[0])];
    for (size_t i = 0; size > 1 && i < size - 1 && argc < ARGS_MAX + 2;) {
        argv[argc++] = buf + i;
        i += strlen(buf + i) + 1;
    }
    argv[argc] = NULL;
    rs_lang_set(0);
    int status = rs_front_main(argc, argv);
    FUZZ_CHECK(status >= 0 && status <= 2, "exit status %d", status);
    clean();
    free(buf);
    return 0;
}
