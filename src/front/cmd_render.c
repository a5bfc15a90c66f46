/*
 * cmd_render.c — front: `raystep render SCENE -o OUT.png [reading options]`.
 *
 * Layer: front (programs). Depends on commands.h, options.h, core/scene.h,
 * core/render.h, core/image.h, draw/png.h.
 *
 * The whole frame at full speed (rs_render, no stepping, no trace), written
 * as a PNG that is either complete or absent.
 */
#include <stdio.h>
#include <string.h>

#include "commands.h"
#include "core/image.h"
#include "core/render.h"
#include "core/scene.h"
#include "draw/png.h"
#include "core/options.h"

/* Reads the command line into *o, *scene and *out. Returns 1, or prints the
 * problem and returns 0. */
static int parse_args(int argc, char **argv, rs_options *o, const char **scene, const char **out)
{
    rs_error msg;
    for (int i = 0; i < argc;) {
        const char *arg = argv[i];
        rs_take t = rs_options_take(o, argc, argv, &i, &msg);
        if (t == RS_TAKE_YES)
            continue;
        if (t == RS_TAKE_ERROR) {
            rs_report_error(&msg);
            return 0;
        }
        if (strcmp(arg, "-o") == 0 || strcmp(arg, "--output") == 0) {
            if (i + 1 >= argc) {
                rs_report("render: %s: missing file name (use -o OUT.png)", arg);
                return 0;
            }
            *out = argv[i + 1];
            i += 2;
            continue;
        }
        if (strncmp(arg, "--output=", 9) == 0) {
            *out = arg + 9;
        } else if (arg[0] == '-' && arg[1] != '\0') {
            rs_report("render: unknown option '%s' (see raystep --help)", arg);
            return 0;
        } else if (*scene) {
            rs_report("render: one scene at a time ('%s' and '%s')", *scene, arg);
            return 0;
        } else {
            *scene = arg;
        }
        i++;
    }
    if (!*scene) {
        rs_report("render: no scene given (usage: raystep render SCENE -o OUT.png)");
        return 0;
    }
    if (!*out || !**out) {
        rs_report("render: no output file given (usage: raystep render SCENE -o OUT.png)");
        return 0;
    }
    return 1;
}

int rs_cmd_render(int argc, char **argv)
{
    rs_options o = rs_options_default();
    const char *scene = NULL, *out = NULL;
    if (!parse_args(argc, argv, &o, &scene, &out))
        return RS_EXIT_INPUT;

    rs_scene s;
    rs_error e;
    if (rs_scene_load(&s, scene, &e) != RS_OK) {
        rs_report_scene_error(&e, scene);
        return RS_EXIT_INPUT;
    }
    rs_camera cam;
    if (rs_scene_camera(&s, o.reading, &cam, &e) != RS_OK) {
        rs_report_scene_error(&e, scene);
        rs_scene_free(&s);
        return RS_EXIT_INPUT;
    }

    int status = RS_EXIT_OK;
    rs_image im;
    if (rs_image_init(&im, cam.d.Tx, cam.d.Ty, &e) != RS_OK) {
        rs_report_error(&e);
        status = RS_EXIT_IO;
    } else {
        rs_render(&s, &cam, o.formula, &im, NULL);
        if (rs_png_write(&im, out, &e) != RS_OK) {
            rs_report_error(&e);
            status = RS_EXIT_IO;
        }
        rs_image_free(&im);
    }
    rs_scene_free(&s);
    return status;
}
