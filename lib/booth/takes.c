/* takes.c - the booth's take folders (takes.h). */
#include "booth/takes.h"

#include <dirent.h>
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "util/conf.h"
#include "util/json.h"

#define PREFIX "take-"

/* The number of a take folder's name, or -1. */
static int take_number(const char *name)
{
	if (strncmp(name, PREFIX, strlen(PREFIX)))
		return -1;
	const char *d = name + strlen(PREFIX);
	if (strlen(d) < 4 || strlen(d) > 9 || strspn(d, "0123456789") != strlen(d))
		return -1;
	return atoi(d);
}

bool takes_init(struct booth_takes *t, const char *keep_dir, const char *work_dir, char *why, size_t why_size)
{
	memset(t, 0, sizeof *t);
	pthread_mutex_init(&t->lock, NULL);
	t->keep = keep_dir != NULL;
	snprintf(t->root, sizeof t->root, "%s", keep_dir ? keep_dir : work_dir);
	if (mkdir(t->root, 0755) != 0 && errno != EEXIST) {
		snprintf(why, why_size, "%s: cannot create: %s", t->root, strerror(errno));
		return false;
	}
	DIR *d = opendir(t->root);
	if (!d) {
		snprintf(why, why_size, "%s: cannot read: %s", t->root, strerror(errno));
		return false;
	}
	int high = 0;
	for (struct dirent *e; (e = readdir(d));) {
		int n = take_number(e->d_name);
		if (n > high)
			high = n;
	}
	closedir(d);
	t->next = high + 1;
	return true;
}

bool takes_new(struct booth_takes *t, char dir[PATH_MAX])
{
	pthread_mutex_lock(&t->lock);
	bool ok = false;
	for (int tries = 0; tries < 100 && !ok; tries++) {
		snprintf(dir, PATH_MAX, "%s/" PREFIX "%04d", t->root, t->next++);
		ok = mkdir(dir, 0700) == 0;
		if (!ok && errno != EEXIST)
			break;
	}
	pthread_mutex_unlock(&t->lock);
	return ok;
}

void takes_remove(const char *dir)
{
	DIR *d = opendir(dir);
	if (d) {
		for (struct dirent *e; (e = readdir(d));) {
			if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, ".."))
				continue;
			char path[PATH_MAX];
			snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
			unlink(path);
		}
		closedir(d);
	}
	rmdir(dir);
}

void takes_done(struct booth_takes *t, const char *dir, bool ok, bool visitor)
{
	if (!ok) {
		takes_remove(dir);
		return;
	}
	if (t->keep || !visitor)
		return;
	pthread_mutex_lock(&t->lock);
	if (t->latest[0] && strcmp(t->latest, dir))
		takes_remove(t->latest);
	snprintf(t->latest, sizeof t->latest, "%s", dir);
	pthread_mutex_unlock(&t->lock);
}

bool takes_find(struct booth_takes *t, const char *id, char dir[PATH_MAX])
{
	if (!id || take_number(id) < 0)
		return false;
	snprintf(dir, PATH_MAX, "%s/%s", t->root, id);
	char keys[PATH_MAX + 16];
	snprintf(keys, sizeof keys, "%s/raw.keys", dir);
	return access(keys, R_OK) == 0;
}

static int newest_first(const void *a, const void *b)
{
	return take_number(*(char *const *)b) - take_number(*(char *const *)a);
}

/* The first line of a take's file, or "". */
static void first_line(const char *dir, const char *name, char *out, size_t size)
{
	char path[PATH_MAX + 32];
	snprintf(path, sizeof path, "%s/%s", dir, name);
	out[0] = '\0';
	FILE *f = fopen(path, "r");
	if (f) {
		if (fgets(out, (int)size, f))
			out[strcspn(out, "\r\n")] = '\0';
		fclose(f);
	}
}

void takes_list_json(struct booth_takes *t, FILE *out)
{
	char **names = NULL;
	size_t n = 0, cap = 0;
	DIR *d = opendir(t->root);
	for (struct dirent *e; d && (e = readdir(d));) {
		if (take_number(e->d_name) < 0)
			continue;
		if (n == cap) {
			cap = cap ? 2 * cap : 16;
			names = realloc(names, cap * sizeof *names);
			if (!names)
				break;
		}
		names[n++] = strdup(e->d_name);
	}
	if (d)
		closedir(d);
	if (names)
		qsort(names, n, sizeof *names, newest_first);
	fputc('[', out);
	bool first = true;
	for (size_t i = 0; i < n; i++) {
		char dir[PATH_MAX];
		if (names[i] && takes_find(t, names[i], dir)) {
			char line[1024], ch[256], ex[64];
			char info[PATH_MAX + 16];
			snprintf(info, sizeof info, "%s/take.info", dir);
			first_line(dir, "line.txt", line, sizeof line);
			if (!conf_peek(info, "character", ch, sizeof ch))
				ch[0] = '\0';
			if (!conf_peek(info, "expression", ex, sizeof ex))
				ex[0] = '\0';
			fprintf(out, "%s{\"id\":", first ? "" : ",");
			json_string(out, names[i]);
			fputs(",\"line\":", out);
			json_string(out, line);
			fputs(",\"character\":", out);
			json_string(out, ch);
			fputs(",\"expression\":", out);
			json_string(out, ex);
			fputc('}', out);
			first = false;
		}
		free(names[i]);
	}
	fputc(']', out);
	free(names);
}
