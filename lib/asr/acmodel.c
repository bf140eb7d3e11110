/* acmodel.c - choosing a model reader and attaching logical lists (see acmodel.h). */
#include "asr/acmodel.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "asr/binhmm.h"
#include "asr/htkmmf.h"
#include "asr/sphinxmodel.h"
#include "util/die.h"
#include "util/textin.h"

void acmodel_read_list(struct hmm_set *set, const char *list)
{
	struct textin in;
	textin_open(&in, list);
	/* look the physical names up in the finished (sorted) set first, add after */
	char **names = NULL;
	int *models = NULL;
	size_t n_new = 0, cap_names = 0, cap_models = 0;
	char *line;
	while ((line = textin_next(&in))) {
		char *f[3];
		int n = split_fields(line, f, 3);
		if (n == 0)
			continue;
		if (n > 2)
			die_input(in.name, in.line, "expected \"logical [physical]\"");
		int m = hmm_find(set, f[n - 1]);
		if (m < 0 || strcmp(set->models[m].name, f[n - 1]) != 0)
			die_input(in.name, in.line, "'%s' is not an HMM of %s", f[n - 1], set->source);
		if (n == 1)
			continue;  /* a physical name: already there */
		GROW(names, cap_names, n_new + 1);
		GROW(models, cap_models, n_new + 1);
		names[n_new] = xstrdup(f[0]);
		models[n_new++] = m;
	}
	textin_close(&in);
	for (size_t i = 0; i < n_new; i++) {
		hmm_add_logical_index(set, names[i], models[i]);
		free(names[i]);
	}
	free(names);
	free(models);
	hmm_finish(set);
}

static bool has_contexts(const struct hmm_set *set)
{
	for (size_t i = 0; i < set->nmodels; i++)
		if (strpbrk(set->models[i].name, "-+"))
			return true;
	return false;
}

void acmodel_load(struct hmm_set *set, const char *path, const char *list)
{
	if (sphinx_model_is_dir(path)) {   /* a CMU Sphinx model directory */
		sphinx_hmm_load(set, path);
		return;
	}
	FILE *f = fopen(path, "rb");
	if (!f)
		die_input(path, 0, "cannot open acoustic model: %s", strerror(errno));
	fclose(f);
	if (binhmm_sniff(path))
		binhmm_read(set, path);
	else
		htkmmf_read(set, path);
	char *auto_list = NULL;
	if (!list && has_contexts(set)) {
		const char *slash = strrchr(path, '/');
		size_t dir = slash ? (size_t)(slash - path + 1) : 0;
		auto_list = xmalloc(dir + 16);
		memcpy(auto_list, path, dir);
		strcpy(auto_list + dir, "logicalTri");
		if (access(auto_list, R_OK) == 0)
			list = auto_list;
	}
	if (list)
		acmodel_read_list(set, list);
	free(auto_list);
}
