/*
 * student.h — draw: a student's numbers where they differ from the
 * lecture's, as `raystep check --debug` hands them to the window: plain
 * data, computed beforehand in the contained child (src/front/check_*.c),
 * so the window never runs a student's code.
 */
#ifndef RS_DRAW_STUDENT_H
#define RS_DRAW_STUDENT_H

/* The first quantity of one pixel (or of the camera) that diverged. */
typedef struct rs_student_div {
    int x, y;          /* the pixel; −1, −1 for the camera */
    char name[32];     /* the quantity in the lecture's names: "DYTV", "Δ (object 0)" */
    int dim;           /* numbers in got and exp: 1, 2 (roots) or 3; 0 for a count or a choice */
    double got[3], exp[3];
    int got_n, exp_n;  /* roots found, hit or not, the object chosen: as the quantity says */
    int have_V;        /* 1: V is the student's ray of this pixel */
    double V[3];
    int V_differs;     /* 1: the divergence is V itself */
    int have_s;        /* 1: the divergence is the student's s (nearest_s, intersec), in s */
    double s;
} rs_student_div;

/* Every divergence, one per pixel at most, the camera's first, then the
 * pixels in scan order. */
typedef struct rs_student_view {
    const char *who;          /* the student's file */
    int n;
    const rs_student_div *div;
    int Tx;                   /* the scene's width, for the scan order */
} rs_student_view;

/* The camera's divergence, or NULL. */
const rs_student_div *rs_student_camera(const rs_student_view *s);

/* The divergence at pixel (x, y), or NULL. */
const rs_student_div *rs_student_at(const rs_student_view *s, int x, int y);

/* The first pixel divergence after pixel (x, y) in scan order (x < 0:
 * before the first pixel), wrapping round to the first; NULL if none. Its
 * rank among the pixels (from 1) in *rank when rank is not NULL. */
const rs_student_div *rs_student_next(const rs_student_view *s, int x, int y, int *rank);

/* How many pixels diverge. */
int rs_student_pixels(const rs_student_view *s);

#endif
