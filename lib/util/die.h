/* die.h - the one error-reporting idiom of every iFACe program.
 *
 * Messages go to stderr as one line, "prog: file:line: message".
 * Exit status 2 means bad usage or bad input (the user can fix it),
 * exit status 1 means a failure of the system (out of memory, I/O error).
 * They leave by quick_exit (other threads may be running): a module that
 * must act on the way out registers with at_quick_exit as well as atexit.
 */
#ifndef IFACE_DIE_H
#define IFACE_DIE_H

#include <stddef.h>
#include <stdnoreturn.h>

enum { EXIT_BAD_INPUT = 2, EXIT_FAILED = 1 };

/* Remember the program name (basename of argv[0]) for every message. */
void set_progname(const char *argv0);
const char *progname(void);

/* "prog: file:line: message", exit 2.  line <= 0 leaves out the line. */
noreturn void die_input(const char *file, long line, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* "prog: message", exit 2: a bad option or a bad combination of options. */
noreturn void die_usage(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* "prog: message: strerror(errno)", exit 1. */
noreturn void die_errno(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* "prog: message", exit 1. */
noreturn void die(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* "prog: warning: message", and go on. */
void warn(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

/* Allocation that never returns NULL (dies with exit 1 instead). */
void *xmalloc(size_t n);
void *xcalloc(size_t count, size_t size);
void *xrealloc(void *p, size_t n);
char *xstrdup(const char *s);
/* Grow *array (of *cap elements of size elem) so that it holds need elements. */
void grow_array(void **array, size_t *cap, size_t need, size_t elem);
#define GROW(array, cap, need) grow_array((void **)&(array), &(cap), (need), sizeof *(array))

#endif
