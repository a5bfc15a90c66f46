/*
 * msg.h — core: marking messages for translation.
 *
 * The core never translates. It writes its messages in English and marks the
 * ones that are not passed straight to rs_error_set (tables of reasons, kind
 * names) with N_() so that xgettext finds them; the layer that shows a
 * message translates it there (base/i18n.h), and rs_error keeps its format
 * and arguments apart so that an error can be shown in any language
 * (error.h).
 */
#ifndef RS_MSG_H
#define RS_MSG_H

#define N_(msgid) msgid /* a message to extract; translated where it is shown */

/* A message with a context, for short ones that would be ambiguous alone
 * (".": the decimal separator); gettext's msgctxt, joined by U+0004. */
#define RS_C_(ctx, msgid) ctx "\004" msgid

#endif
