/* conf.c - reading "key value" configuration files (see conf.h). */
#include "util/conf.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "util/die.h"
#include "util/textin.h"

void conf_read(struct conf *c, const char *path, bool optional)
{
	memset(c, 0, sizeof *c);
	c->path = xstrdup(path);
	if (optional && access(path, F_OK) != 0)
		return;
	struct textin in;
	textin_open(&in, path);
	char *line;
	while ((line = textin_next(&in))) {
		char *t = trim(line);
		if (!*t || *t == '#')
			continue;
		size_t klen = strcspn(t, " \t");
		char *value = trim(t + klen);
		t[klen] = '\0';
		for (size_t i = 0; i < c->count; i++)
			if (!strcmp(c->entries[i].key, t))
				die_input(in.name, in.line, "'%s' is set twice (first on line %ld)", t, c->entries[i].line);
		GROW(c->entries, c->cap, c->count + 1);
		c->entries[c->count++] = (struct conf_entry){ xstrdup(t), xstrdup(value), in.line, false };
	}
	textin_close(&in);
}

void conf_free(struct conf *c)
{
	for (size_t i = 0; i < c->count; i++) {
		free(c->entries[i].key);
		free(c->entries[i].value);
	}
	free(c->entries);
	free(c->path);
	memset(c, 0, sizeof *c);
}

static struct conf_entry *find(struct conf *c, const char *key)
{
	for (size_t i = 0; i < c->count; i++)
		if (!strcmp(c->entries[i].key, key)) {
			c->entries[i].used = true;
			return &c->entries[i];
		}
	return NULL;
}

const char *conf_get(struct conf *c, const char *key)
{
	struct conf_entry *e = find(c, key);
	return e ? e->value : NULL;
}

double conf_get_double(struct conf *c, const char *key, double fallback, double min, double max)
{
	struct conf_entry *e = find(c, key);
	if (!e)
		return fallback;
	double v;
	if (!parse_double(e->value, &v))
		die_input(c->path, e->line, "%s: '%s' is not a number", key, e->value);
	if (v < min || v > max)
		die_input(c->path, e->line, "%s: %g is outside [%g, %g]", key, v, min, max);
	return v;
}

bool conf_get_doubles(struct conf *c, const char *key, double *out, int n)
{
	struct conf_entry *e = find(c, key);
	if (!e)
		return false;
	char *copy = xstrdup(e->value), *f[33];
	int got = split_fields(copy, f, 32);
	if (got != n)
		die_input(c->path, e->line, "%s: expected %d numbers, got %d", key, n, got > 32 ? 33 : got);
	for (int i = 0; i < n; i++)
		if (!parse_double(f[i], &out[i]))
			die_input(c->path, e->line, "%s: '%s' is not a number", key, f[i]);
	free(copy);
	return true;
}

bool conf_peek(const char *path, const char *key, char *out, size_t size)
{
	FILE *f = fopen(path, "r");
	if (!f)
		return false;
	char line[4096];
	size_t k = strlen(key);
	bool found = false;
	while (!found && fgets(line, sizeof line, f)) {
		line[strcspn(line, "\r\n")] = '\0';
		char *t = trim(line);
		if (!strncmp(t, key, k) && (t[k] == ' ' || t[k] == '\t' || t[k] == '\0')) {
			snprintf(out, size, "%s", trim(t + k));
			found = true;
		}
	}
	fclose(f);
	return found;
}
