/* export_keys.c - key streams as JSON and as Moho switch data (see
 * export_keys.h). */
#include "export/export_keys.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "util/die.h"
#include "util/json.h"

void keys_write_json(FILE *out, const struct key_seq *keys, double duration)
{
	fputs("{\n  \"format\": \"iface-keys\",\n  \"version\": 1,\n  \"shapes\": [", out);
	for (int i = 0; i < keys->nshapes; i++) {
		fputs(i ? ", " : "", out);
		json_string(out, keys->shapes[i]);
	}
	fputs("],\n  \"meta\": [", out);
	for (size_t i = 0; i < keys->meta_count; i++) {
		fputs(i ? ", " : "", out);
		json_string(out, keys->meta[i]);
	}
	fputs("],\n  \"duration\": ", out);
	json_fixed3(out, duration);
	fputs(",\n  \"keys\": [\n", out);
	for (size_t k = 0; k < keys->count; k++) {
		const struct key *key = &keys->keys[k];
		fputs("    {\"time\": ", out);
		json_fixed3(out, key->time);
		fputs(", \"phone\": ", out);
		json_string(out, key->phone);
		fputs(", \"weights\": {", out);
		for (int i = 0; i < keys->nshapes; i++) {
			fputs(i ? ", " : "", out);
			json_string(out, keys->shapes[i]);
			fputs(": ", out);
			json_fixed3(out, key->w[i]);
		}
		fprintf(out, "}%s}%s\n", key->hold ? ", \"hold\": true" : "", k + 1 < keys->count ? "," : "");
	}
	fputs("  ]\n}\n", out);
}

static bool phone_in(const char *phone, const char *const *list)
{
	for (; *list; list++)
		if (!strcmp(phone, *list))
			return true;
	return false;
}

const char *moho_mouth(const struct key_seq *keys, const struct key *k)
{
	static const char *const mbp[] = { "m", "my", "b", "by", "p", "py", NULL };
	static const char *const fv[] = { "f", "v", NULL };
	static const char *const wq[] = { "w", NULL };
	static const char *const l[] = { "r", "ry", NULL };
	static const struct { const char *shape, *mouth; } vowel[] = {
		{ "A", "AI" }, { "I", "E" }, { "U", "U" }, { "E", "E" }, { "O", "O" },
	};
	if (k->hold)
		return "rest";                 /* a silence held closed */
	if (phone_in(k->phone, mbp))
		return "MBP";
	if (phone_in(k->phone, fv))
		return "FV";
	if (phone_in(k->phone, wq))
		return "WQ";
	if (phone_in(k->phone, l))
		return "L";
	int best = -1;
	for (int i = 0; i < keys->nshapes; i++)
		if (k->w[i] >= MOHO_REST_BELOW && (best < 0 || k->w[i] > k->w[best]))
			best = i;
	if (best < 0)
		return "rest";
	if (k->w[best] < MOHO_ETC_BELOW && !strchr("aiueoAIUEO-", k->phone[0]))
		return "etc";
	for (size_t v = 0; v < sizeof vowel / sizeof vowel[0]; v++)
		if (!strcmp(keys->shapes[best], vowel[v].shape))
			return vowel[v].mouth;
	return keys->shapes[best];
}

struct switch_key { long frame; const char *mouth; };

void keys_write_moho(FILE *out, const struct key_seq *keys, double fps)
{
	struct switch_key *sw = xmalloc(sizeof *sw * (keys->count + 1));
	size_t n = 0;
	for (size_t k = 0; k < keys->count; k++) {
		struct switch_key s = { lround(keys->keys[k].time * fps) + 1, moho_mouth(keys, &keys->keys[k]) };
		if (n && sw[n - 1].frame == s.frame)
			n--;                       /* same frame: the later key wins */
		if (n && !strcmp(sw[n - 1].mouth, s.mouth))
			continue;                  /* no change of mouth */
		if (!n && s.frame > 1)
			sw[n++] = (struct switch_key){ 1, "rest" };
		if (n && !strcmp(sw[n - 1].mouth, s.mouth))
			continue;
		sw[n++] = s;
	}
	fputs("MohoSwitch1\n", out);
	for (size_t i = 0; i < n; i++)
		fprintf(out, "%ld %s\n", sw[i].frame, sw[i].mouth);
	free(sw);
}
