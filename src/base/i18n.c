/*
 * i18n.c — base: locale set-up, the languages found, and gettext lookups.
 *
 * The catalogues are looked for, in order, in $RAYSTEP_LOCALEDIR, in
 * locale/ beside the program (the build tree: build/raystep finds
 * build/locale), two levels up from it (the test programs in
 * build/tests/<layer>/), in share/locale beside an installed program's bin/
 * (where.h), and in the compiled-in RS_LOCALEDIR.
 */
#include "base/i18n.h"
#include "base/where.h"

#include <dirent.h>
#include <libintl.h>
#include <limits.h>
#include <locale.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#ifndef RS_LOCALEDIR
#define RS_LOCALEDIR "/usr/local/share/locale"
#endif

#define DOMAIN "raystep"
#define MAX_LANGS 16

/* Module state: the process has one locale, so one table of languages. */
static struct {
    int ready;
    int n;                    /* languages, English included */
    char code[MAX_LANGS][32]; /* "en", "pt_BR", ... */
    rs_lang current;          /* what _() translates into */
    rs_lang active;           /* what LANGUAGE is set to now (−1: not yet) */
    char dir[PATH_MAX];       /* where the catalogues were looked for */
} L;

/* 1 if dir/code/LC_MESSAGES/raystep.mo exists. */
static int has_catalogue(const char *dir, const char *code)
{
    char p[PATH_MAX];
    struct stat sb;
    if (snprintf(p, sizeof p, "%s/%s/LC_MESSAGES/" DOMAIN ".mo", dir, code) >= (int)sizeof p)
        return 0;
    return stat(p, &sb) == 0 && S_ISREG(sb.st_mode);
}

/* The first directory of the search order that holds the Portuguese
 * catalogue (or any, failing that); the installed one when none does. */
static void locale_dir(char *out, size_t n)
{
    char exe[PATH_MAX - 32], cand[5][PATH_MAX];
    int k = 0;
    const char *env = getenv("RAYSTEP_LOCALEDIR");
    if (env && *env)
        snprintf(cand[k++], PATH_MAX, "%.*s", PATH_MAX - 1, env);
    if (rs_exe_dir(exe, sizeof exe)[0]) {
        snprintf(cand[k++], PATH_MAX, "%slocale", exe);
        snprintf(cand[k++], PATH_MAX, "%s../../locale", exe);
        snprintf(cand[k++], PATH_MAX, "%s../share/locale", exe);
    }
    snprintf(cand[k++], PATH_MAX, "%s", RS_LOCALEDIR);
    for (int i = 0; i < k; i++)
        if (has_catalogue(cand[i], "pt_BR")) {
            snprintf(out, n, "%.*s", PATH_MAX - 1, cand[i]);
            return;
        }
    snprintf(out, n, "%.*s", PATH_MAX - 1, env && *env ? cand[0] : RS_LOCALEDIR);
}

static int by_code(const void *a, const void *b) { return strcmp(a, b); }

/* English, Brazilian Portuguese (always, so that RS_LANG_PT holds), then
 * every other catalogue under dir in the order of their names. */
static void find_languages(const char *dir)
{
    snprintf(L.code[0], sizeof L.code[0], "en");
    snprintf(L.code[1], sizeof L.code[1], "pt_BR");
    L.n = 2;
    DIR *d = opendir(dir);
    if (!d)
        return;
    struct dirent *de;
    while ((de = readdir(d)) && L.n < MAX_LANGS) {
        const char *c = de->d_name;
        if (c[0] == '.' || strlen(c) >= sizeof L.code[0] || strcmp(c, "pt_BR") == 0 ||
            strcmp(c, "en") == 0 || !has_catalogue(dir, c))
            continue;
        memcpy(L.code[L.n++], c, strlen(c) + 1); /* it fits: its length was checked */
    }
    closedir(d);
    qsort(L.code[2], (size_t)(L.n - 2), sizeof L.code[0], by_code);
}

/* A locale category from the environment, or C.UTF-8 when the environment
 * names none, plain C, or one this system has not generated. */
static void locale_from_env(int category)
{
    const char *got = setlocale(category, "");
    if (!got || strcmp(got, "C") == 0 || strcmp(got, "POSIX") == 0)
        setlocale(category, "C.UTF-8");
}

void rs_i18n_init(void)
{
    if (L.ready)
        return;
    L.ready = 1;
    L.active = -1;
    locale_from_env(LC_CTYPE);
    locale_from_env(LC_MESSAGES);
    locale_dir(L.dir, sizeof L.dir);
    bindtextdomain(DOMAIN, L.dir);
    bind_textdomain_codeset(DOMAIN, "UTF-8"); /* whatever LC_CTYPE says */
    find_languages(L.dir);
    L.current = rs_lang_from_env();
}

int rs_lang_count(void)
{
    rs_i18n_init();
    return L.n;
}

const char *rs_lang_code(rs_lang lang)
{
    rs_i18n_init();
    return L.code[lang > 0 && lang < L.n ? lang : 0];
}

const char *rs_lang_missing(rs_lang lang)
{
    rs_i18n_init();
    return lang > 0 && lang < L.n && !has_catalogue(L.dir, L.code[lang]) ? L.dir : NULL;
}

void rs_lang_set(rs_lang lang)
{
    rs_i18n_init();
    L.current = lang > 0 && lang < L.n ? lang : RS_LANG_EN;
}

rs_lang rs_lang_current(void)
{
    rs_i18n_init();
    return L.current;
}

int rs_lang_parse(const char *name)
{
    rs_i18n_init();
    if (!name)
        return -1;
    size_t n = strcspn(name, ".@:"); /* "pt_BR.UTF-8", "pt_BR@euro", a LANGUAGE list */
    size_t ll = strcspn(name, "_.@:");
    if (ll != 2 && ll != 3)
        return -1;
    for (int i = 0; i < L.n; i++) /* exact: "pt_BR" */
        if (strlen(L.code[i]) == n && strncmp(L.code[i], name, n) == 0)
            return i;
    for (int i = 0; i < L.n; i++) /* the language alone: "pt", "en_GB" */
        if (strncmp(L.code[i], name, ll) == 0 && (L.code[i][ll] == '\0' || L.code[i][ll] == '_'))
            return i;
    return -1;
}

rs_lang rs_lang_from_env(void)
{
    rs_i18n_init();
    static const char *const vars[] = {"LANGUAGE", "LC_ALL", "LC_MESSAGES", "LANG"};
    for (size_t i = 0; i < sizeof vars / sizeof vars[0]; i++) {
        const char *v = getenv(vars[i]);
        if (!v || !*v)
            continue;
        if (i == 0) { /* a list: the first entry with a catalogue */
            for (const char *p = v; *p; p += strcspn(p, ":"), p += *p == ':') {
                int l = rs_lang_parse(p);
                if (l >= 0)
                    return l;
            }
            continue;
        }
        int l = rs_lang_parse(v);
        return l >= 0 ? l : RS_LANG_EN;
    }
    return RS_LANG_EN;
}

/* Points gettext at language lang (1 ≤ lang < L.n). */
static void use_lang(rs_lang lang)
{
    if (L.active == lang)
        return;
    /* gettext follows LANGUAGE; setting the locale again tells it that its
     * cached lookups are stale. */
    char list[80];
    snprintf(list, sizeof list, "%s:%.2s", L.code[lang], L.code[lang]);
    setenv("LANGUAGE", list, 1);
    const char *cur = setlocale(LC_MESSAGES, NULL);
    char keep[64];
    snprintf(keep, sizeof keep, "%s", cur ? cur : "C.UTF-8");
    setlocale(LC_MESSAGES, keep);
    L.active = lang;
}

const char *rs_tr_in(rs_lang lang, const char *msgid)
{
    rs_i18n_init();
    if (!msgid || !*msgid || lang <= 0 || lang >= L.n) /* "" would give the catalogue header */
        return msgid;
    use_lang(lang);
    const char *t = dgettext(DOMAIN, msgid);
    /* The system's reasons that messages carry (strerror's "No such file or
     * directory") are the C library's messages: its catalogue has them. */
    return t != msgid ? t : dgettext("libc", msgid);
}

const char *rs_ntr_in(rs_lang lang, const char *msgid, const char *plural, unsigned long long n)
{
    rs_i18n_init();
    if (lang <= 0 || lang >= L.n)
        return n == 1 ? msgid : plural;
    use_lang(lang);
    /* ngettext takes an unsigned long: beyond it, the plural rule's answer
     * for every large count is the same as for ULONG_MAX's. */
    return dngettext(DOMAIN, msgid, plural, n > ULONG_MAX ? ULONG_MAX : (unsigned long)n);
}

const char *rs_tr(const char *msgid) { return rs_tr_in(rs_lang_current(), msgid); }

const char *rs_ntr(const char *msgid, const char *plural, unsigned long long n)
{
    return rs_ntr_in(rs_lang_current(), msgid, plural, n);
}

/* A message with a context (gettext's msgctxt), for one-character messages
 * that would otherwise be ambiguous. */
static const char *tr_ctx(rs_lang lang, const char *ctx_id, const char *id)
{
    const char *t = rs_tr_in(lang, ctx_id);
    return t == ctx_id || strcmp(t, ctx_id) == 0 ? id : t;
}

const char *rs_lang_decimal(rs_lang lang)
{
    /* TRANSLATORS: the decimal separator of the numbers in the window. */
    return tr_ctx(lang, RS_C_("decimal separator", "."), ".");
}

const char *rs_lang_list_sep(rs_lang lang)
{
    /* TRANSLATORS: between a vector's components, "(1.5, 2, 3)"; where the
     * decimal separator is a comma, "; " keeps the components apart. */
    return tr_ctx(lang, RS_C_("vector components", ", "), ", ");
}

void rs_lang_localize_number(rs_lang lang, char *s, size_t n)
{
    const char *d = rs_lang_decimal(lang);
    char *dot = strchr(s, '.');
    size_t dl = strlen(d);
    if (!dot || (dl == 1 && d[0] == '.'))
        return;
    size_t tail = strlen(dot + 1);
    if ((size_t)(dot - s) + dl + tail + 1 > n)
        return; /* no room: the point stays rather than a cut number */
    memmove(dot + dl, dot + 1, tail + 1);
    memcpy(dot, d, dl);
}
