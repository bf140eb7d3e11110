/* export_keys.c - key streams as JSON and as Moho switch data (see
 * export_keys.h). */
#include "export/export_keys.h"

#include <stdlib.h>
#include <string.h>

#include "export/mouth.h"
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

/* The Preston Blair name of a key's mouth (the table in export_keys.h). */
static const char *moho_mouth(const struct key_seq *keys, const struct key *k, void *ctx)
{
	static const char *const names[] = {
		[MOUTH_LIPS_CLOSED] = "MBP", [MOUTH_LIP_TEETH] = "FV", [MOUTH_ROUNDED] = "WQ",
		[MOUTH_TONGUE] = "L", [MOUTH_REST] = "rest", [MOUTH_CONSONANT] = "etc",
	};
	static const struct { const char *shape, *mouth; } vowel[] = {
		{ "A", "AI" }, { "I", "E" }, { "U", "U" }, { "E", "E" }, { "O", "O" },
	};
	struct mouth_choice c = mouth_of_key(keys, k);
	if (c.mouth != MOUTH_SHAPE)
		return names[c.mouth];
	for (size_t v = 0; v < sizeof vowel / sizeof vowel[0]; v++)
		if (!strcmp(keys->shapes[c.shape], vowel[v].shape))
			return vowel[v].mouth;
	return keys->shapes[c.shape];
}

void keys_write_moho(FILE *out, const struct key_seq *keys, double fps)
{
	size_t n;
	struct mouth_switch *sw = mouth_track(keys, fps, 0, "rest", moho_mouth, NULL, &n);
	fputs("MohoSwitch1\n", out);
	for (size_t i = 0; i < n; i++)
		fprintf(out, "%ld %s\n", sw[i].tick + 1, sw[i].name);
	free(sw);
}
