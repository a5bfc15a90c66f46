/*
 * commands.h — app: the one table of what a user can ask: every key of the
 * debugger window and of the lesson presenter, every word of --actions and of
 * a lesson's action(), and the key help, each read from one row.
 *
 * A row is one command: its word with its arguments ("run-to-pixel:3:4"),
 * its keys ("F10", "Shift+F11"), who takes it (the window, the presenter, a
 * lesson's view), what runs it in the window, and its line of the key help.
 * The debugger's own actions (stepping, running, the reading, breakpoints)
 * are rows too: their words and arguments are the core's (rs_action_parse),
 * their keys and help are here. The window's keys map through this table,
 * --actions parses through it, the help overlay is drawn from it, and
 * tests/app/test_commands.c holds the README's key table to it. The header
 * needs no SDL header, so that the program's entry can hand the table to
 * the lessons (rs_lesson_use_words).
 */
#ifndef RS_APP_COMMANDS_H
#define RS_APP_COMMANDS_H

#include <stddef.h>

#include "core/action.h"
#include "core/error.h"
#include "draw/layout.h"
#include "lesson/lesson.h"

/* What a command does beyond the debugger's actions. */
typedef enum rs_cmd_id {
    RS_CMD_DEBUGGER, /* the row's debugger action (rs_command.act) */
    /* what the window shows */
    RS_CMD_IMAGE_ZOOM,     /* the picture's zoom by `factor` about window point (mx, my) */
    RS_CMD_IMAGE_PAN,      /* the picture moved by (dx, dy) window units */
    RS_CMD_IMAGE_FIT,      /* zoom 1, centred */
    RS_CMD_ORBIT,          /* the schematic turned by dx (yaw) and dy (pitch) radians */
    RS_CMD_SCHEMATIC_ZOOM, /* the schematic's distance by `factor` */
    RS_CMD_VIEW_RESET,     /* the schematic's first preset and a fitted picture */
    RS_CMD_VIEW_PRESET,    /* preset `index`, or the next one if index < 0 */
    RS_CMD_FONT_LARGER,
    RS_CMD_FONT_SMALLER,
    RS_CMD_FONT_RESET,
    RS_CMD_FULLSCREEN,
    RS_CMD_THEME,
    RS_CMD_HELP,
    RS_CMD_LANGUAGE,
    RS_CMD_MAXIMIZE,       /* panel `index` over the whole window, or back; < 0: the one under the pointer */
    RS_CMD_EQ_SCROLL,      /* the equations scrolled by dy lines, + down */
    RS_CMD_EQ_EXPAND,      /* missed objects: one line each, or their equations in full */
    RS_CMD_ERROR_VIEW,     /* the picture, or the heat map of its error against quad */
    RS_CMD_EQ_COMPARE,     /* the pixel's numbers in this precision and another, side by side */
    RS_CMD_BOXES,          /* the hierarchy's boxes the current ray enters, or not */
    RS_CMD_COST_VIEW,      /* the picture, or the heat map of the tests each pixel made */
    /* what the window does itself */
    RS_CMD_AS_WRITTEN,      /* the lecture as printed (rs_reading_as_written), or back to the reading it left */
    RS_CMD_PRECISION,       /* the window in precision `index`, or the next one if index < 0 */
    RS_CMD_NEXT_DIVERGENCE, /* raystep check --debug: the next pixel where the student's numbers differ */
    RS_CMD_NEXT_DIFFERENCE, /* raystep compare: the next pixel where the two columns differ */
    RS_CMD_MARK,            /* this position as one end of the range to export */
    RS_CMD_EXPORT_FRAME,    /* the frame shown, into the export folder */
    RS_CMD_EXPORT_RANGE,    /* the steps from the mark to here */
    RS_CMD_COPY_STATE,      /* this step as a state's line, to the clipboard (app_state.c) */
    RS_CMD_QUIT,            /* index 1 (Esc): close the help, fullscreen, a maximised panel,
                               then ask before quitting a scan under way */
    RS_CMD_TREE,            /* why this colour: the pixel's ray tree in the equations' place, or not */
    RS_CMD_TREE_NODE,       /* to the sub-step that casts ray `index` of the tree (a click on its row) */
    /* the presenter's */
    RS_CMD_NEXT,   /* the lesson's next step */
    RS_CMD_BACK,   /* the step before */
    RS_CMD_FIRST,
    RS_CMD_LAST,
    RS_CMD_INDEX,  /* the lessons' list, or back from it */
    RS_CMD_UP,     /* in the list */
    RS_CMD_DOWN,
    RS_CMD_ENTER,
    RS_CMD_CHOOSE, /* lesson `index` of the list (0 is the tenth); at a question in student
                      mode, choice `index` */
    RS_CMD_STUDENT, /* student mode on or off: a prediction takes the student's answer */
    RS_CMD_ESCAPE, /* close the list, leave fullscreen, then quit */
    RS_CMD_COUNT
} rs_cmd_id;

/* One thing a user asks, from a key, the mouse or a word. Only the fields
 * the command names are read. */
typedef struct rs_input {
    rs_cmd_id id;
    rs_action act;  /* id RS_CMD_DEBUGGER: the debugger's action */
    int index;      /* preset, panel, precision, lesson; QUIT: 1 for Esc */
    double dx, dy;  /* IMAGE_PAN (window units), ORBIT (radians), EQ_SCROLL (dy, lines) */
    double factor;  /* IMAGE_ZOOM, SCHEMATIC_ZOOM: > 1 enlarges */
    double mx, my;  /* IMAGE_ZOOM: window point kept fixed; < 0: the panel's centre */
} rs_input;

/* The input of a debugger action. */
rs_input rs_input_of(rs_action act);

/* Modifier bits of a key; left and right keys are the same. */
enum { RS_MOD_SHIFT = 1, RS_MOD_CTRL = 2, RS_MOD_ALT = 4 };

/* Who takes a command. */
enum {
    RS_HOST_WINDOW = 1,    /* the debugger window: its keys and --actions */
    RS_HOST_PRESENTER = 2, /* the lesson presenter: its keys and --actions */
    RS_HOST_LESSON = 4     /* a lesson's action(): a command it applies to its view */
};

/* One key of a command, and the argument it gives. */
typedef struct rs_key {
    const char *name; /* as printed on the keyboard, and its --actions word: "Shift+F11";
                         NULL: a key that has no word */
    int sym;          /* the key without modifiers (an SDL_Keycode; 0 ends a row's keys) */
    unsigned mods;    /* RS_MOD_* that must be held (and no others) */
    int index;        /* slip, object, lesson; QUIT: 1 for Esc */
    double dx, dy;    /* IMAGE_PAN, ORBIT, EQ_SCROLL */
    double factor;    /* IMAGE_ZOOM, SCHEMATIC_ZOOM */
} rs_key;

#define RS_COMMAND_KEYS 10 /* keys of one command at most: Alt+0..9 */

struct rs_app;
/* What runs a command in the window (app.c, app_view.c, app_export.c,
 * app_prec.c, app_student.c). */
typedef rs_status (*rs_command_fn)(struct rs_app *a, const rs_input *in);

/* One row of the table. */
typedef struct rs_command {
    const char *topic;    /* the key help's heading this row opens (a message), or NULL */
    rs_cmd_id id;
    rs_action_kind act;   /* RS_CMD_DEBUGGER: the action, its word rs_action_name's */
    const char *word;     /* another command's word, or NULL if it has none */
    int min, max;         /* the word's arguments after colons */
    unsigned hosts;       /* RS_HOST_* */
    rs_command_fn run;    /* in the window; NULL for the presenter's */
    rs_key keys[RS_COMMAND_KEYS]; /* ended by a key with sym 0, or by the last */
    const char *help_keys; /* its keys as the key help prints them (a message when they hold
                              words); NULL: the line above names this one's */
    const char *help;      /* what the help says it does (a message) */
} rs_command;

extern const rs_command rs_commands[]; /* in the key help's order */
extern const int rs_ncommands;

/* The word of row c: its own, or its debugger action's; NULL if none. */
const char *rs_command_word(const rs_command *c);

/* Maps a key press to the command host binds to it. The window matches the
 * modifiers exactly, the presenter (a remote's keys) looks at Ctrl only.
 * Returns 1 and fills *in for a bound key, 0 for any other event. Repeats
 * count, so a held F10 keeps stepping. */
union SDL_Event;
int rs_commands_key(const union SDL_Event *ev, unsigned host, rs_input *in);

/* Parses one key name of host ("Shift+F10", "ctrl+=", "?"): RS_ERR_USAGE if
 * it is not one of its keys. */
rs_status rs_commands_key_name(const char *name, size_t len, unsigned host, rs_input *in,
                               rs_error *e);

/* Parses one command word of the window with its arguments
 * ("run-to-pixel:3:4", "image-zoom:2", "precision:quad"): RS_ERR_USAGE
 * saying what is wrong with it. */
rs_status rs_commands_word(const char *word, size_t len, rs_input *in, rs_error *e);

/* Parses one --actions word of the window: a key name, else a command word. */
rs_status rs_commands_parse_word(const char *word, size_t len, rs_input *in, rs_error *e);

/* The presenter's --actions word: a key name or a word of its rows
 * (either case), or "choose:N". Returns 1 and fills *in, or 0. */
int rs_commands_presenter_word(const char *word, size_t len, rs_input *in);

/* A lesson's action() (rs_lesson_use_words): a debugger action into *a, a
 * view command of the lesson applied to v, or a window command a lesson
 * has no use for. */
rs_status rs_commands_lesson_word(const char *word, size_t len, rs_view *v, rs_action *a,
                                  rs_lesson_word *what, rs_error *e);

/* The key help's lines, from the table (topics and keys); *n their count. */
const rs_key_help *rs_commands_help(int *n);

#endif
