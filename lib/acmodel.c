/* acmodel.c - choosing a model reader and attaching logical lists (see acmodel.h). */
#include "acmodel.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "binhmm.h"
#include "die.h"
#include "textin.h"

void acmodel_read_list(struct hmm_set *set, const char *list)
{
	struct textin in;
	textin_open(&in, list);
	char *line;
	while ((line = textin_next(&in))) {
		char *f[3];
		int n = split_fields(line, f, 3);
		if (n == 0)
			continue;
		if (n > 2)
			die_input(in.name, in.line, "expected \"logical [physical]\"");
		if (!hmm_add_logical(set, f[0], f[n - 1]))
			die_input(in.name, in.line, "'%s' is not an HMM of %s", f[n - 1], set->source);
	}
	textin_close(&in);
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
	FILE *f = fopen(path, "rb");
	if (!f)
		die_input(path, 0, "cannot open acoustic model: %s", strerror(errno));
	fclose(f);
	if (binhmm_sniff(path))
		binhmm_read(set, path);
	else
		die_input(path, 0, "not an acoustic model this program reads");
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
