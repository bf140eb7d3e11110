/* acmodel.c - choosing a model reader and attaching logical lists (see acmodel.h). */
#include "asr/acmodel.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "asr/binhmm.h"
#include "asr/hmmimage.h"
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

/* The compiled image of path (hmmimage_path_for), when there is one: the
 * same model without parsing it (refused when it was compiled from
 * another).  Its messages name path, the model the user named. */
static bool load_image_beside(struct hmm_set *set, const char *path)
{
	char *image = hmmimage_path_for(path);
	bool found = strcmp(image, path) != 0 && access(image, R_OK) == 0;
	if (found) {
		hmmimage_read(set, image);
		hmmimage_verify_sources(set, image, path);
		free(set->source);
		set->source = xstrdup(path);
	}
	free(image);
	return found;
}

char *acmodel_load_source(struct hmm_set *set, const char *path, const char *list)
{
	if (binhmm_sniff(path))
		binhmm_read(set, path);
	else
		htkmmf_read(set, path);
	char *used = list ? xstrdup(list) : NULL;
	if (!list && has_contexts(set)) {
		const char *slash = strrchr(path, '/');
		size_t dir = slash ? (size_t)(slash - path + 1) : 0;
		char *auto_list = xmalloc(dir + 16);
		memcpy(auto_list, path, dir);
		strcpy(auto_list + dir, "logicalTri");
		if (access(auto_list, R_OK) == 0)
			used = auto_list;
		else
			free(auto_list);
	}
	if (used)
		acmodel_read_list(set, used);
	return used;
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
	if (hmmimage_sniff(path)) {
		if (list)
			die_usage("%s: a compiled model image has its logical list in it (--hmmlist is for the model it was"
			          " compiled from)", path);
		hmmimage_read(set, path);
		hmmimage_verify_sources(set, path, NULL);
		return;
	}
	if (!list && load_image_beside(set, path))
		return;
	free(acmodel_load_source(set, path, list));
}
