/* textin.h - reading text streams line by line, with the file name and line
 * number that every error message needs, strict UTF-8, and whitespace fields.
 */
#ifndef IFACE_TEXTIN_H
#define IFACE_TEXTIN_H

#include <stdbool.h>
#include <stdio.h>

struct textin {
	FILE *file;
	char *name;     /* for messages: the path, or "stdin" for "-" */
	long line;      /* number of the line last returned */
	char *buf;
	size_t cap;
	bool is_stdin;
};

/* Open path ("-" or NULL is standard input); dies with a clear message. */
void textin_open(struct textin *in, const char *path);
/* The next line without its LF (and CR), or NULL at the end.  Dies on
 * invalid UTF-8 or a NUL byte. */
char *textin_next(struct textin *in);
void textin_close(struct textin *in);

/* Split line in place at blanks into at most max fields; returns the count,
 * or max + 1 when there are more fields than max: then only fields[0..max)
 * are set, and a caller that indexes by the count (fields[n - 1]) must
 * reject n > max first. */
int split_fields(char *line, char **fields, int max);
/* The same for the part of the line before a '#' (cut off in place), for
 * data files whose comments may follow data on a line (OBJ, MTL, viseme
 * tables); 0 for a comment or blank line. */
int split_fields_uncommented(char *line, char **fields, int max);
/* Strict number parsing: the whole token must be a finite number. */
bool parse_double(const char *token, double *out);
bool parse_long(const char *token, long *out);
/* True when the line is empty or only blanks. */
bool is_blank(const char *line);
/* Strip leading and trailing blanks in place. */
char *trim(char *s);
/* Length in bytes of the valid UTF-8 prefix of s (stops at first bad byte). */
size_t utf8_valid_prefix(const char *s, size_t len);

#endif
