/* motion3.c - Live2D Cubism .motion3.json from a key stream (see
 * motion3.h). */
#include "export/motion3.h"

#include <string.h>

#include "export/curve.h"
#include "util/die.h"
#include "util/json.h"

const struct motion3_vowel motion3_vowels[5] = {
	{ "A", 1.0, 0.0 }, { "I", 0.3, 1.0 }, { "U", 0.3, -1.0 }, { "E", 0.6, 0.5 }, { "O", 0.8, -0.6 },
};

static const struct motion3_vowel *vowel_of(const char *shape)
{
	for (size_t v = 0; v < 5; v++)
		if (!strcmp(motion3_vowels[v].shape, shape))
			return &motion3_vowels[v];
	return NULL;
}

static double clamp(double x, double lo, double hi)
{
	return x < lo ? lo : x > hi ? hi : x;
}

/* One curve's value at sample i: which = -1 mouth open, -2 mouth form, a
 * shape index for that shape's weight. */
static double value_at(const struct curve *c, const struct key_seq *keys, int which, size_t i)
{
	const double *w = c->w + i * (size_t)c->nshapes;
	if (which >= 0)
		return w[which];
	double sum = 0;
	for (int s = 0; s < keys->nshapes; s++) {
		const struct motion3_vowel *v = vowel_of(keys->shapes[s]);
		if (v)
			sum += w[s] * (which == -1 ? v->open : v->form);
	}
	return which == -1 ? clamp(sum, 0, 1) : clamp(sum, -1, 1);
}

void motion3_write(FILE *out, const struct key_seq *keys, const struct param_map *params, double duration, double fps)
{
	param_map_check(params, keys, "motion3");
	int which[2 + MAX_SHAPES];
	const char *id[2 + MAX_SHAPES];
	int ncurves = 0;
	which[ncurves] = -1, id[ncurves++] = "ParamMouthOpenY";
	which[ncurves] = -2, id[ncurves++] = "ParamMouthForm";
	for (int s = 0; s < keys->nshapes; s++) {
		const char *name = param_map_name(params, keys->shapes[s]);
		if (name)
			which[ncurves] = s, id[ncurves++] = name;
		else if (!vowel_of(keys->shapes[s]))
			die_input(keys->source, 0, "shape '%s' has no Live2D parameter: give --param %s=PARAMETER_ID "
			          "(the vowels A I U E O drive ParamMouthOpenY and ParamMouthForm)", keys->shapes[s], keys->shapes[s]);
	}
	struct curve c;
	curve_from_keys(&c, keys, duration, MOTION3_JUMP);
	if (c.count == 1) {                  /* the SDK reads a segment after the first point */
		c.t[1] = c.t[0] + 1 / fps;
		for (int i = 0; i < c.nshapes; i++)
			c.w[c.nshapes + i] = c.w[i];
		c.count = 2;
	}
	size_t segments = c.count - 1;
	fputs("{\n\t\"Version\": 3,\n\t\"Meta\": {\n\t\t\"Duration\": ", out);
	json_fixed3(out, duration);
	fputs(",\n\t\t\"Fps\": ", out);
	json_fixed3(out, fps);
	fprintf(out, ",\n\t\t\"FadeInTime\": 0.0,\n\t\t\"FadeOutTime\": 0.0,\n\t\t\"Loop\": false,\n"
	             "\t\t\"AreBeziersRestricted\": true,\n\t\t\"CurveCount\": %d,\n"
	             "\t\t\"TotalSegmentCount\": %zu,\n\t\t\"TotalPointCount\": %zu,\n"
	             "\t\t\"UserDataCount\": 0,\n\t\t\"TotalUserDataSize\": 0\n\t},\n\t\"Curves\": [\n",
	        ncurves, segments * (size_t)ncurves, c.count * (size_t)ncurves);
	for (int k = 0; k < ncurves; k++) {
		fputs("\t\t{\n\t\t\t\"Target\": \"Parameter\",\n\t\t\t\"Id\": ", out);
		json_string(out, id[k]);
		fputs(",\n\t\t\t\"Segments\": [", out);
		for (size_t i = 0; i < c.count; i++) {
			fputs(i ? ", 0, " : "", out);      /* 0: a linear segment to this point */
			json_fixed3(out, c.t[i]);
			fputs(", ", out);
			json_fixed3(out, value_at(&c, keys, which[k], i));
		}
		fprintf(out, "]\n\t\t}%s\n", k + 1 < ncurves ? "," : "");
	}
	fputs("\t]\n}\n", out);
	curve_free(&c);
}
