/* takes.h - where the booth's takes live: one folder per take, take-0001,
 * take-0002, ... (numbered on from the highest already there), holding the
 * recording (take.wav), its line (line.txt), what it was made with
 * (take.info: "character NAME", "expression NAME"), the streams of
 * pipeline.h and, when kept, the video (take.mp4).  With --out DIR they
 * are made there and kept; otherwise in the server's temporary folder,
 * and a visitor's take is removed as soon as the next one is complete
 * (the latest stays for the tuning page) and all of them at exit.  A
 * take that failed is removed at once either way.
 */
#ifndef IFACE_BOOTH_TAKES_H
#define IFACE_BOOTH_TAKES_H

#include <limits.h>
#include <pthread.h>
#include <stdbool.h>
#include <stdio.h>

struct booth_takes {
	char root[PATH_MAX - 64];       /* room for a take's name and its files */
	bool keep;
	int next;
	char latest[PATH_MAX];        /* not kept: the last complete visitor's take */
	pthread_mutex_t lock;
};

/* keep_dir: --out (created if need be), else NULL and the takes go under
 * work_dir.  false with why when the folder cannot be made or read. */
bool takes_init(struct booth_takes *t, const char *keep_dir, const char *work_dir, char *why, size_t why_size);
/* A new, empty take folder (mode 0700) into dir; false (errno) on failure. */
bool takes_new(struct booth_takes *t, char dir[PATH_MAX]);
/* The take is over: removed if it failed; a visitor's take that is not
 * kept replaces the latest one (visitor false: a tuning upload, kept until
 * exit). */
void takes_done(struct booth_takes *t, const char *dir, bool ok, bool visitor);
/* The folder of take id ("take-0007") into dir if it exists and has its
 * keys; false for anything else (no path ever leaves the root). */
bool takes_find(struct booth_takes *t, const char *id, char dir[PATH_MAX]);
/* A JSON array of the takes with keys: [{"id", "line", "character",
 * "expression"}], newest first. */
void takes_list_json(struct booth_takes *t, FILE *out);
/* Remove a take folder and what is in it (flat: no subfolders). */
void takes_remove(const char *dir);

#endif
