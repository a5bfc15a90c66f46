/*
 * answer.h — app: a student's answer to a lesson's prediction, in the
 * presenter window's student mode (--student, S).
 *
 * At a prediction's question the window offers its choices (keys 1–9 or a
 * click) or a field to type its number into (digits, then Enter), and says
 * at once whether the answer is the one the answer key gives; the class
 * mode, where the teacher goes on to the reveal, offers nothing.
 */
#ifndef RS_APP_ANSWER_H
#define RS_APP_ANSWER_H

#include <cairo.h>

#include "draw/view.h"
#include "lesson/lesson.h"

typedef struct rs_answer {
    int on;         /* student mode */
    char typed[32]; /* the number being typed */
    int picked;     /* the choice given, −1 none */
    int verdict;    /* 0 no answer yet, 1 right, −1 wrong, −2 not a number */
    rs_rect box[RS_LESSON_CHOICES]; /* where each choice was drawn last, for a click */
    int nbox;
} rs_answer;

void rs_answer_reset(rs_answer *a); /* a new step: nothing answered (student mode kept) */

/* The student gives choice i of q (0-based); ignored outside a question
 * with that many choices. */
void rs_answer_pick(rs_answer *a, const rs_lesson_ask *q, int i);

/* Typing into the number field: characters appended (only digits, one
 * point or comma, a leading minus), the last one erased, the whole given. */
void rs_answer_type(rs_answer *a, const char *text);
void rs_answer_erase(rs_answer *a);
void rs_answer_submit(rs_answer *a, const rs_lesson_ask *q);

/* The choice drawn under window point (x, y), or −1. */
int rs_answer_hit(const rs_answer *a, double x, double y);

/* Draws the answer band above the status bar of a w × h window (nothing
 * outside student mode or a question) and remembers its choices' boxes. */
void rs_answer_draw(cairo_t *cr, double w, double h, const rs_view *v, rs_answer *a, const rs_lesson_ask *q);

#endif
