/* spine.c - a lip-sync animation added to a Spine skeleton's JSON (see
 * spine.h). */
#include "export/spine.h"

#include <ctype.h>
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "export/curve.h"
#include "export/rhubarb.h"
#include "util/die.h"
#include "util/json.h"
#include "util/jsonparse.h"
#include "util/mapfile.h"

struct skeleton {
	const char *path;
	struct jp_value *root;
	const struct jp_value *slots;        /* the "slots" array */
};

static void load(struct skeleton *s, const char *path)
{
	struct mapfile m;
	if (!mapfile_open(&m, path))
		die_input(path, 0, "cannot read the skeleton: %s", strerror(errno));
	char err[256];
	s->path = path;
	s->root = jp_parse((const char *)m.data, m.size, err, sizeof err);
	mapfile_close(&m);
	if (!s->root)
		die_input(path, 0, "not a Spine skeleton: %s", err);
	const char *version = jp_string(jp_get(jp_get(s->root, "skeleton"), "spine"));
	if (!version)
		die_input(path, 0, "not a Spine skeleton (JSON export): no skeleton.spine version");
	if (atoi(version) < 4)
		die_input(path, 0, "a Spine %s skeleton: this writes Spine 4 animations (export it from Spine 4)", version);
	s->slots = jp_get(s->root, "slots");
}

static bool has_slot(const struct skeleton *s, const char *name)
{
	for (size_t i = 0; s->slots && i < s->slots->count; i++) {
		const char *slot = jp_string(jp_get(&s->slots->items[i], "name"));
		if (slot && !strcmp(slot, name))
			return true;
	}
	return false;
}

static const char *mouth_slot(const struct skeleton *s, const char *given)
{
	if (given) {
		if (!has_slot(s, given))
			die_input(s->path, 0, "no slot '%s' in the skeleton", given);
		return given;
	}
	for (size_t i = 0; s->slots && i < s->slots->count; i++) {
		const char *name = jp_string(jp_get(&s->slots->items[i], "name"));
		if (name && strcasestr(name, "mouth"))
			return name;
	}
	die_input(s->path, 0, "no slot named like 'mouth': give the mouth slot with --slot NAME");
}

/* Is there an attachment called name in the slot, in any skin? */
static bool has_attachment(const struct skeleton *s, const char *slot, const char *name)
{
	const struct jp_value *skins = jp_get(s->root, "skins");
	for (size_t i = 0; skins && i < skins->count; i++)
		if (jp_get(jp_get(jp_get(&skins->items[i], "attachments"), slot), name))
			return true;
	return false;
}

/* Rhubarb for Spine's naming: PREFIX + letter + SUFFIX, one case. */
struct naming { char prefix[128], suffix[128]; bool upper; };

static bool named(const struct skeleton *s, const char *slot, const struct naming *n, char letter, char *out, size_t size)
{
	snprintf(out, size, "%s%c%s", n->prefix, n->upper ? letter : tolower((unsigned char)letter), n->suffix);
	return has_attachment(s, slot, out);
}

static bool find_naming(const struct skeleton *s, const char *slot, struct naming *n)
{
	const struct jp_value *skins = jp_get(s->root, "skins");
	char name[300];
	for (size_t i = 0; skins && i < skins->count; i++) {
		const struct jp_value *a = jp_get(jp_get(&skins->items[i], "attachments"), slot);
		for (size_t j = 0; a && j < a->count; j++) {
			const char *candidate = a->keys[j];
			size_t len = strlen(candidate);
			for (size_t at = 0; at < len && at < sizeof n->prefix && len - at <= sizeof n->suffix; at++) {
				if (candidate[at] != 'A' && candidate[at] != 'a')
					continue;
				snprintf(n->prefix, sizeof n->prefix, "%.*s", (int)at, candidate);
				snprintf(n->suffix, sizeof n->suffix, "%s", candidate + at + 1);
				n->upper = candidate[at] == 'A';
				bool all = true;
				for (const char *l = "BCDEF"; *l && all; l++)
					all = named(s, slot, n, *l, name, sizeof name);
				if (all)
					return true;
			}
		}
	}
	return false;
}

/* Does some --param give this slot to a shape? (Then it shows that shape,
 * not the one it is named after.) */
static bool slot_given(const struct param_map *m, const char *slot)
{
	for (size_t i = 0; i < m->count; i++)
		if (!strcmp(m->name[i], slot))
			return true;
	return false;
}

static bool is_vowel(const char *shape)
{
	return strlen(shape) == 1 && strchr("AIUEO", shape[0]);
}

/* The keys with the vowel shapes alone: they choose the mouth; other
 * shapes (expressions) only fade their own slots. */
static void vowel_keys(struct key_seq *v, const struct key_seq *keys)
{
	char shapes[MAX_SHAPES][SHAPE_NAME_MAX];
	int index[MAX_SHAPES], n = 0;
	for (int i = 0; i < keys->nshapes; i++)
		if (is_vowel(keys->shapes[i])) {
			strcpy(shapes[n], keys->shapes[i]);
			index[n++] = i;
		}
	keys_init(v, n, shapes);
	v->source = xstrdup(keys->source);
	for (size_t k = 0; k < keys->count; k++) {
		double w[MAX_SHAPES];
		for (int i = 0; i < n; i++)
			w[i] = keys->keys[k].w[index[i]];
		keys_add(v, keys->keys[k].time, w, keys->keys[k].phone);
	}
}

static void write_attachment_timeline(FILE *out, const struct skeleton *s, const char *slot, const struct naming *n,
                                      const struct rhubarb_cue *cues, size_t count, const char *closed, double duration)
{
	char name[300];
	fputs("\"attachment\":[", out);
	for (size_t i = 0; i <= count; i++) {
		double t = i < count ? cues[i].start : duration;
		named(s, slot, n, (i < count ? cues[i].name : closed)[0], name, sizeof name);
		fputs(i ? ",{\"time\":" : "{\"time\":", out);
		json_fixed3(out, t);
		fputs(",\"name\":", out);
		json_string(out, name);
		fputc('}', out);
	}
	fputc(']', out);
}

static void write_alpha_timeline(FILE *out, const struct curve *c, int shape)
{
	fputs("\"alpha\":[", out);
	for (size_t i = 0; i < c->count; i++) {
		fputs(i ? ",{\"time\":" : "{\"time\":", out);
		json_fixed3(out, c->t[i]);
		fputs(",\"value\":", out);
		json_fixed3(out, c->w[i * (size_t)c->nshapes + (size_t)shape]);
		fputc('}', out);
	}
	fputc(']', out);
}

static void write_animation(FILE *out, const struct skeleton *s, const struct key_seq *keys, const struct spine_options *o)
{
	const char *slot = mouth_slot(s, o->slot);
	struct naming n;
	if (!find_naming(s, slot, &n))
		die_input(s->path, 0, "slot '%s' has no attachments named for Rhubarb's mouths A-F "
		          "(such as mouth_a ... mouth_f, one name with the letter in one case)", slot);
	char extended[4] = "", name[300];
	size_t ne = 0;
	for (const char *l = "GHX"; *l; l++)
		if ((!o->extended || strchr(o->extended, *l)) && named(s, slot, &n, *l, name, sizeof name))
			extended[ne++] = *l;
	extended[ne] = '\0';
	struct rhubarb_options r = { .extended = extended, .min_frames = o->min_frames, .fps = o->fps, .duration = o->duration };
	size_t count;
	struct key_seq vowels;
	vowel_keys(&vowels, keys);
	struct rhubarb_cue *cues = rhubarb_cues(&vowels, &r, &count);
	keys_free(&vowels);
	param_map_check(o->params, keys, "spine");
	fputs("{\"slots\":{", out);
	json_string(out, slot);
	fputs(":{", out);
	write_attachment_timeline(out, s, slot, &n, cues, count, strchr(extended, 'X') ? "X" : "A", o->duration);
	fputc('}', out);
	struct curve c;
	curve_from_keys(&c, keys, o->duration, SPINE_JUMP);
	for (int i = 0; i < keys->nshapes; i++) {
		const char *given = param_map_name(o->params, keys->shapes[i]);
		const char *weight_slot = given ? given
		                        : has_slot(s, keys->shapes[i]) && !slot_given(o->params, keys->shapes[i]) ? keys->shapes[i] : NULL;
		if (!weight_slot && !is_vowel(keys->shapes[i]))
			die_input(keys->source, 0, "shape '%s': no slot of the skeleton shows its weight "
			          "(give --param %s=SLOT; the vowels A I U E O choose the mouth)", keys->shapes[i], keys->shapes[i]);
		if (!weight_slot)
			continue;
		if (!has_slot(s, weight_slot))
			die_input(s->path, 0, "--param %s=%s: no slot '%s' in the skeleton", keys->shapes[i], weight_slot, weight_slot);
		if (!strcmp(weight_slot, slot))
			die_input(s->path, 0, "slot '%s' is the mouth slot: it cannot also show shape %s's weight", slot, keys->shapes[i]);
		fputc(',', out);
		json_string(out, weight_slot);
		fputs(":{", out);
		write_alpha_timeline(out, &c, i);
		fputc('}', out);
	}
	curve_free(&c);
	fputs("}}", out);
	free(cues);
}

void spine_write(FILE *out, const struct key_seq *keys, const struct spine_options *o)
{
	struct skeleton s;
	load(&s, o->skeleton);
	const char *anim = o->animation ? o->animation : SPINE_ANIMATION;
	const struct jp_value *root = s.root;
	if (root->type != JP_OBJECT)
		die_input(s.path, 0, "not a Spine skeleton: the top is not an object");
	bool written = false;
	fputs("{\n", out);
	for (size_t i = 0; i < root->count; i++) {
		fputs(i ? ",\n" : "", out);
		json_string(out, root->keys[i]);
		fputc(':', out);
		const struct jp_value *v = &root->items[i];
		if (strcmp(root->keys[i], "animations") || v->type != JP_OBJECT) {
			json_value(out, v);
			continue;
		}
		fputc('{', out);
		bool any = false;
		for (size_t j = 0; j < v->count; j++) {
			if (!strcmp(v->keys[j], anim))
				continue;                /* replaced by ours */
			fputs(any ? ",\n" : "\n", out);
			json_string(out, v->keys[j]);
			fputc(':', out);
			json_value(out, &v->items[j]);
			any = true;
		}
		fputs(any ? ",\n" : "\n", out);
		json_string(out, anim);
		fputc(':', out);
		write_animation(out, &s, keys, o);
		fputs("\n}", out);
		written = true;
	}
	if (!written) {
		fputs(root->count ? ",\n\"animations\":{\n" : "\"animations\":{\n", out);
		json_string(out, anim);
		fputc(':', out);
		write_animation(out, &s, keys, o);
		fputs("\n}", out);
	}
	fputs("\n}\n", out);
	jp_free(s.root);
}
