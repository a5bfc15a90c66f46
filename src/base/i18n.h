/*
 * i18n.h — base: the UI's language, and its messages through gettext.
 *
 * Used by draw/, app/, lesson/ and front/: every message that a person reads
 * (window, command line, the core's reasons and errors) is written in English
 * in the source and translated through the "raystep" gettext domain
 * (po/README.md says how to write one).
 *
 * Languages are found at start-up: English (the messages as written) is
 * always language 0; every catalogue raystep.mo under the locale directory
 * adds one (po/pt_BR.po gives Brazilian Portuguese, RS_LANG_PT). A third
 * language is one more po/LL.po file: nothing here changes.
 *
 * Why LANGUAGE and C.UTF-8: a fresh Debian has only the C, C.UTF-8 and
 * POSIX locales, GNU gettext ignores LANGUAGE under plain C but honours it
 * under C.UTF-8. So LC_MESSAGES and LC_CTYPE come from the environment,
 * fall back to C.UTF-8, and the language is chosen through LANGUAGE: no
 * locale has to be generated. LC_NUMERIC is never set, so printf and strtod
 * keep the decimal point that scene files and the C listing use.
 */
#ifndef RS_BASE_I18N_H
#define RS_BASE_I18N_H

#include <stddef.h>

#include "core/msg.h"

/* A language: an index into the catalogues found (0 is English). */
typedef int rs_lang;
enum {
    RS_LANG_EN = 0, /* the messages as written in the source */
    RS_LANG_PT = 1  /* Brazilian Portuguese, po/pt_BR.po */
};

/* The message msgid in the current language (rs_lang_set). */
#define _(msgid) rs_tr(msgid)

/* Sets up locale and catalogues once; every function below calls it first,
 * so calling it is optional. The first language is taken from the
 * environment (rs_lang_from_env). */
void rs_i18n_init(void);

const char *rs_tr(const char *msgid);                /* msgid in the current language */
const char *rs_tr_in(rs_lang lang, const char *msgid); /* msgid in language lang */
/* The form of msgid (singular) or plural that language lang uses for a count
 * of n, as ngettext chooses it. */
const char *rs_ntr_in(rs_lang lang, const char *msgid, const char *plural, unsigned long long n);
const char *rs_ntr(const char *msgid, const char *plural, unsigned long long n); /* in the current one */

void rs_lang_set(rs_lang lang);        /* the current language; out-of-range values mean English */
rs_lang rs_lang_current(void);         /* the current language */
int rs_lang_count(void);               /* languages found, English included (≥ 1) */
const char *rs_lang_code(rs_lang lang); /* "en", "pt_BR": the catalogue's name */
/* NULL if lang's messages can be shown (English always can); else the
 * directory where its catalogue was looked for and not found, so that the
 * messages stay in English. */
const char *rs_lang_missing(rs_lang lang);

/* "en", "pt", "pt_BR", "pt_BR.UTF-8"...: the language it names, −1 if no
 * catalogue matches. A bare language ("pt") matches its first country. */
int rs_lang_parse(const char *name);

/* The language the environment asks for: the first of LANGUAGE, LC_ALL,
 * LC_MESSAGES and LANG that is set and non-empty (the first entry of a
 * LANGUAGE list that names a known catalogue); English otherwise. */
rs_lang rs_lang_from_env(void);

/* Numbers in language lang: the decimal separator ("," in Portuguese) and
 * the separator of a vector's components ("; " where the comma is taken). */
const char *rs_lang_decimal(rs_lang lang);
const char *rs_lang_list_sep(rs_lang lang);

/* Rewrites the plain number text s (as printf writes it, with '.') in place
 * for language lang: the decimal point becomes rs_lang_decimal(lang). n is
 * the size of s's buffer. */
void rs_lang_localize_number(rs_lang lang, char *s, size_t n);

#endif
