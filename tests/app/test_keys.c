/*
 * test_keys.c — the key table (rs_keys), the key-help overlay's table and
 * the README's key table say the same: every binding of the window is
 * documented in both, and every key the help names is bound.
 *
 * The help and the README group keys ("Alt+0…9", "Shift+arrows", "1–4"),
 * and print arrows as → ← ↑ ↓ (help) or as words (README); a binding's name
 * is looked for as it is, then as the group that stands for it.
 */
#include <criterion/criterion.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/keys.h"
#include "draw/layout.h"

/* The names a binding may be documented under, NULL-terminated. */
static void spellings(const char *name, const char *out[8])
{
    static char buf[8][48];
    int n = 0;
    out[n++] = name;
    static const char *const arrows[][2] = {{"Right", "→"}, {"Left", "←"}, {"Up", "↑"}, {"Down", "↓"}};
    for (int i = 0; i < 4; i++)
        if (strcmp(name, arrows[i][0]) == 0)
            out[n++] = arrows[i][1];
    for (int i = 0; i < 4; i++) { /* Shift+Left → Shift+arrows, Ctrl+Left → Ctrl+arrows */
        const char *plus = strchr(name, '+');
        if (plus && strcmp(plus + 1, arrows[i][0]) == 0) {
            snprintf(buf[n], sizeof buf[n], "%.*sarrows", (int)(plus + 1 - name), name);
            out[n] = buf[n];
            n++;
        }
    }
    if (strncmp(name, "Alt+", 4) == 0 && name[4] >= '0' && name[4] <= '9' && !name[5]) {
        out[n++] = "Alt+0…9";
        out[n++] = "Alt+0..9";
    }
    if (name[0] >= '1' && name[0] <= '4' && !name[1]) {
        out[n++] = "1  2  3  4";
        out[n++] = "1–4";
    }
    static const char *const same[][2] = {
        {"=", "+"}, {"Keypad+", "+"}, {"Keypad-", "-"}, {"Ctrl++", "Ctrl+="},
        {"Ctrl+Keypad+", "Ctrl+="}, {"Ctrl+Keypad-", "Ctrl+-"},
    };
    for (size_t i = 0; i < sizeof same / sizeof same[0]; i++)
        if (strcmp(name, same[i][0]) == 0)
            out[n++] = same[i][1];
    out[n] = NULL;
}

/* 1 if `key` appears in text as a whole key: bounded by the start or end,
 * spaces, commas, slashes, backticks or "or". */
static int names(const char *text, const char *key)
{
    const size_t len = strlen(key);
    for (const char *p = strstr(text, key); p; p = strstr(p + 1, key)) {
        const char before = p == text ? ' ' : p[-1], after = p[len];
        if (strchr(" ,/`|", before) && (after == '\0' || strchr(" ,/`|", after)))
            return 1;
    }
    return 0;
}

static int in_help(const char *name)
{
    const char *sp[8];
    spellings(name, sp);
    for (int i = 0; i < rs_key_help_count; i++)
        for (int k = 0; sp[k] && rs_key_help_table[i].keys; k++)
            if (strstr(rs_key_help_table[i].keys, sp[k]) &&
                (names(rs_key_help_table[i].keys, sp[k]) || strchr(sp[k], ' ')))
                return 1;
    return 0;
}

/* The keys column of the README's key table, one row per line. */
static char *readme_keys(void)
{
    FILE *f = fopen("README.md", "r");
    cr_assert_not_null(f, "README.md from the top of the tree");
    static char out[16384];
    char line[1024];
    int in = 0;
    out[0] = '\0';
    while (fgets(line, sizeof line, f)) {
        if (strncmp(line, "| keys | what they do |", 23) == 0)
            in = 1;
        else if (in && line[0] != '|')
            break;
        else if (in) {
            char *bar = strchr(line + 1, '|');
            if (bar)
                strncat(out, line + 1, (size_t)(bar - line - 1) < sizeof out - strlen(out) - 2
                                          ? (size_t)(bar - line - 1) : 0);
            strcat(out, "|");
        }
    }
    fclose(f);
    return out;
}

Test(keys, every_binding_is_in_the_help_and_the_readme)
{
    const char *readme = readme_keys();
    cr_assert_gt(strlen(readme), 100, "the README has its key table");
    for (int i = 0; i < rs_nkeys; i++) {
        const char *name = rs_keys[i].name, *sp[8];
        cr_expect(in_help(name), "%s is bound but not in the key help", name);
        spellings(name, sp);
        int found = 0;
        for (int k = 0; sp[k] && !found; k++)
            found = names(readme, sp[k]) || (strchr(sp[k], ' ') == NULL && strstr(readme, sp[k]) && strlen(sp[k]) > 3);
        cr_expect(found, "%s is bound but not in the README's key table", name);
    }
}

/* Every key the help names is a binding (or a mouse gesture). */
Test(keys, every_key_in_the_help_is_bound)
{
    static const char *const mouse[] = {"click", "right", "wheel", "drag", "arrows", "0…9", NULL};
    for (int i = 0; i < rs_key_help_count; i++) {
        const char *keys = rs_key_help_table[i].keys;
        if (!keys)
            continue;
        char copy[128];
        snprintf(copy, sizeof copy, "%s", keys);
        for (char *tok = strtok(copy, " "); tok; tok = strtok(NULL, " ")) {
            int ok = 0;
            for (int m = 0; mouse[m] && !ok; m++)
                ok = strstr(tok, mouse[m]) != NULL;
            for (int k = 0; k < rs_nkeys && !ok; k++) {
                const char *sp[8];
                spellings(rs_keys[k].name, sp);
                for (int s = 0; sp[s] && !ok; s++)
                    ok = strcmp(sp[s], tok) == 0 || (strchr(sp[s], ' ') && strstr(sp[s], tok));
            }
            cr_expect(ok, "the help names '%s' (row \"%s\"), which is not bound", tok, keys);
        }
    }
}
