/*
 * pool.h — core: threads kept waiting between frames, so that a frame on
 * every core does not pay for starting and joining its threads.
 */
#ifndef RS_POOL_H
#define RS_POOL_H

typedef int (*rs_pool_fn)(void *arg);

/* Runs fn(arg[0]) .. fn(arg[n − 1]) side by side and returns when all have
 * returned; the calling thread runs fn(arg[0]) itself. The kept threads run
 * the others; a call made while another is using them, or that needs more
 * than they are, starts threads of its own for that call. A thread that
 * cannot be started leaves its fn not run: the caller's fn must then cover
 * the others' share (render.c's rows come from one shared counter).
 * Returns the number of fn run (1 .. n). */
int rs_pool_run(rs_pool_fn fn, void *const *arg, int n);

#endif
