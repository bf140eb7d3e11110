/* vmd.c - MMD morph motion writer (see vmd.h). */
#include "export/vmd.h"

#include <errno.h>
#include <iconv.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "util/binio.h"
#include "util/die.h"

const char *vmd_morph_name(const char *shape)
{
	static const char *const map[][2] = {
		{ "A", "あ" }, { "I", "い" }, { "U", "う" }, { "E", "え" }, { "O", "お" },
	};
	for (size_t i = 0; i < sizeof map / sizeof map[0]; i++)
		if (!strcmp(shape, map[i][0]))
			return map[i][1];
	return shape;
}

/* UTF-8 s in Shift-JIS (code page 932, what MMD reads) into out[size];
 * returns the byte count, or -1 if it does not fit (cut says whether to
 * stop at the last whole character instead), -2 if it has no Shift-JIS
 * form. */
static long to_sjis(const char *s, char *out, size_t size, bool cut)
{
	iconv_t cd = iconv_open("CP932", "UTF-8");
	if (cd == (iconv_t)-1)
		die_errno("cannot convert to Shift-JIS (iconv CP932)");
	char *in = (char *)s, *o = out;
	size_t inleft = strlen(s), outleft = size;
	long r = 0;
	if (iconv(cd, &in, &inleft, &o, &outleft) == (size_t)-1)
		r = errno == E2BIG ? (cut ? 0 : -1) : -2;
	if (r == 0)
		r = (long)(size - outleft);
	iconv_close(cd);
	return r;
}

void vmd_write(FILE *out, const struct key_seq *keys, const char *model)
{
	char names[MAX_SHAPES][16];
	size_t lens[MAX_SHAPES];
	for (int s = 0; s < keys->nshapes; s++) {
		long n = to_sjis(vmd_morph_name(keys->shapes[s]), names[s], 15, false);
		if (n < 0)
			die_input(keys->source, 0, "shape '%s' cannot be an MMD morph name (%s)", keys->shapes[s],
			          n == -1 ? "longer than 15 bytes in Shift-JIS" : "no Shift-JIS form");
		lens[s] = (size_t)n;
	}
	/* the last key on each frame: its weights are that frame's keyframes */
	size_t *last = xmalloc(sizeof *last * keys->count);
	size_t nframes = 0;
	long prev = -1;
	for (size_t k = 0; k < keys->count; k++) {
		long f = lround(keys->keys[k].time * VMD_FPS);
		if (f != prev)
			nframes++;
		last[nframes - 1] = k;
		prev = f;
	}
	put_padded(out, "Vocaloid Motion Data 0002", 25, 30);
	char name[20];
	long n = to_sjis(model ? model : "", name, sizeof name, true);
	put_padded(out, name, n > 0 ? (size_t)n : 0, sizeof name);
	put_u32le(out, 0);                                   /* bone keyframes */
	put_u32le(out, (uint32_t)(nframes * (size_t)keys->nshapes));
	for (size_t i = 0; i < nframes; i++) {
		const struct key *key = &keys->keys[last[i]];
		for (int s = 0; s < keys->nshapes; s++) {
			put_padded(out, names[s], lens[s], 15);
			put_u32le(out, (uint32_t)lround(key->time * VMD_FPS));
			put_f32le(out, (float)key->w[s]);
		}
	}
	put_u32le(out, 0);                                   /* camera */
	put_u32le(out, 0);                                   /* light */
	put_u32le(out, 0);                                   /* self shadow */
	free(last);
}
