/* figure.c - building a character in all its poses (figure.h). */
#include "figure.h"

#include <string.h>

#include "body.h"
#include "util/die.h"
#include "eyes.h"
#include "hair.h"
#include "head.h"

static void build(struct mesh *m, const struct spec *s, const struct pose *p,
                  const struct facez *fz, const struct mesh *ref)
{
	struct head_frame f;
	head_frame_init(&f, s);
	mesh_init(m, ref);
	head_build(m, s, p, &f);
	eyes_build(m, s, p, fz);
	hair_build(m, s);
	body_build(m, s);
}

void figure_make(struct figure *md, const struct spec *design)
{
	memset(md, 0, sizeof *md);
	if (npose > MAX_POSES)
		die("internal error: too many poses");
	struct spec *s = &md->spec;
	*s = *design;
	s->torso_extra = s->button_extra = 0;

	/* the face's height field comes from the neutral head */
	struct head_frame f;
	head_frame_init(&f, s);
	struct mesh head;
	mesh_init(&head, NULL);
	head_build(&head, s, &poses[0], &f);
	struct facez fz;
	facez_build(&fz, &head, 0, head.nt);
	mesh_free(&head);

	/* fit: whole torso rings first, then button rim vertices */
	struct mesh trial;
	build(&trial, s, &poses[0], &fz, NULL);
	long need = s->target_triangles - (long)trial.nt;
	mesh_free(&trial);
	long step = 2L * s->torso_k;
	if (need < 0 || need % 2 || (s->buttons == 0 && need % step))
		die("internal error: %s: %ld triangles before fitting cannot reach %ld",
		    s->name, s->target_triangles - need, s->target_triangles);
	s->torso_extra = (int)(need / step);
	s->button_extra = (int)(need % step) / 2;

	for (int i = 0; i < npose; i++) {
		struct mesh *m = &md->mesh[i];
		build(m, s, &poses[i], &fz, i ? &md->mesh[0] : NULL);
		if (i == 0 && (long)m->nt != s->target_triangles)
			die("internal error: %s: fitted to %zu triangles, not %ld", s->name, m->nt, s->target_triangles);
		if (i && (m->nv != md->mesh[0].nv || m->nt != md->mesh[0].nt || m->nparts != md->mesh[0].nparts ||
		          memcmp(m->tri, md->mesh[0].tri, sizeof(int) * 3 * m->nt) ||
		          memcmp(m->mat, md->mesh[0].mat, m->nt)))
			die("internal error: %s: pose %s changes the mesh's topology", s->name, poses[i].name);
		for (size_t v = 0; v < 3 * m->nv; v++)
			if (!isfinite(m->p[v]))
				die("internal error: %s: pose %s has a vertex that is not a number", s->name, poses[i].name);
	}
	facez_free(&fz);
}

void figure_free(struct figure *md)
{
	for (int i = 0; i < npose; i++)
		mesh_free(&md->mesh[i]);
}
