/* export.c - iface-export's dispatch from stream and format to writer (see
 * export.h). */
#include "export/export.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "audio/audio.h"
#include "export/aekeys.h"
#include "export/export_keys.h"
#include "export/glb.h"
#include "export/motion3.h"
#include "export/rhubarb.h"
#include "export/spine.h"
#include "export/vmd.h"
#include "render/character_load.h"
#include "streams/keys.h"
#include "streams/phone_formats.h"
#include "streams/phonemes.h"
#include "util/die.h"
#include "util/output.h"
#include "util/textin.h"

enum stream { FROM_KEYS, FROM_PHONEMES };

struct format {
	const char *name;
	enum stream from;
	bool binary;
	double fps;              /* the default of --fps, where it matters */
};

static const struct format formats[] = {
	{ "json", FROM_KEYS, false, 0 },
	{ "moho", FROM_KEYS, false, 24 },           /* Moho's default */
	{ "rhubarb-tsv", FROM_KEYS, false, 24 },    /* --min-frames: Rhubarb's --datFrameRate default */
	{ "rhubarb-json", FROM_KEYS, false, 24 },
	{ "rhubarb-xml", FROM_KEYS, false, 24 },
	{ "motion3", FROM_KEYS, false, MOTION3_FPS },  /* Meta.Fps */
	{ "spine", FROM_KEYS, false, 30 },           /* --min-frames: Spine's default fps */
	{ "aftereffects", FROM_KEYS, false, AEKEYS_FPS },
	{ "vmd", FROM_KEYS, true, 0 },
	{ "glb", FROM_KEYS, true, 0 },
	{ "json", FROM_PHONEMES, false, 0 },
	{ "textgrid", FROM_PHONEMES, false, 0 },
	{ "htk", FROM_PHONEMES, false, 0 },
	{ "lab", FROM_PHONEMES, false, 0 },
	{ "phonemes", FROM_PHONEMES, false, 0 },
};

static const char format_list[] =
	"from keys: json moho rhubarb-tsv rhubarb-json rhubarb-xml motion3 spine aftereffects vmd glb; "
	"from phonemes: textgrid json htk lab phonemes";

static const struct format *find_format(const char *name, enum stream from, bool any)
{
	for (size_t i = 0; i < sizeof formats / sizeof formats[0]; i++)
		if (!strcmp(formats[i].name, name) && (any || formats[i].from == from))
			return &formats[i];
	return NULL;
}

/* The first line that is not blank decides: bytes up to the first LF. */
static bool starts_with_keys_header(const char *data, size_t size)
{
	size_t i = 0;
	for (;;) {
		while (i < size && (data[i] == ' ' || data[i] == '\t' || data[i] == '\r'))
			i++;
		if (i < size && data[i] == '\n') {
			i++;
			continue;
		}
		break;
	}
	static const char header[] = "# iface-keys";
	return size - i >= sizeof header - 1 && !memcmp(data + i, header, sizeof header - 1);
}

bool export_input_is_keys(const char *path)
{
	if (path && strcmp(path, "-")) {
		FILE *f = fopen(path, "r");
		if (!f)
			return false;          /* the stream reader says why */
		char buf[4096];
		size_t n = fread(buf, 1, sizeof buf, f);
		fclose(f);
		return starts_with_keys_header(buf, n);
	}
	/* Standard input: read it whole, then make stdin read that copy (the
	 * GNU C Library lets a program assign stdin). */
	char *data = NULL;
	size_t size = 0, cap = 0;
	for (;;) {
		GROW(data, cap, size + 65536);
		size_t n = fread(data + size, 1, 65536, stdin);
		size += n;
		if (n < 65536) {
			if (ferror(stdin))
				die_errno("cannot read standard input");
			break;
		}
	}
	bool keys = starts_with_keys_header(data, size);
	if (size == 0)
		die_input("stdin", 0, "empty input: neither a phoneme stream nor a key stream");
	FILE *copy = fmemopen(data, size, "r");
	if (!copy)
		die_errno("cannot buffer standard input");
	stdin = copy;          /* data stays allocated for the rest of the run */
	return keys;
}

static double duration_of(const struct export_options *o, double last_time)
{
	if (!o->audio)
		return last_time;
	struct audio a;
	audio_read(&a, o->audio, 0);
	double d = audio_duration(&a);
	audio_free(&a);
	return d;
}

/* The absolute path of the audio for Rhubarb's metadata.soundFile. */
static char *absolute_audio(const char *audio)
{
	if (!audio)
		return NULL;
	char *p = realpath(audio, NULL);
	if (!p)
		die_input(audio, 0, "cannot find the audio file");
	return p;
}

static void export_keys(const struct export_options *o, double fps, FILE *out)
{
	struct key_seq keys;
	keys_read(&keys, o->input);
	double duration = duration_of(o, keys.keys[keys.count - 1].time);
	struct character ch;
	if (o->character)
		character_load(&ch, o->character);
	if (!strcmp(o->format, "json"))
		keys_write_json(out, &keys, duration);
	else if (!strcmp(o->format, "moho"))
		keys_write_moho(out, &keys, fps);
	else if (!strncmp(o->format, "rhubarb-", 8)) {
		struct rhubarb_options r = {
			.extended = o->extended_shapes ? o->extended_shapes : RHUBARB_EXTENDED_DEFAULT,
			.min_frames = o->min_frames, .fps = fps, .duration = duration,
			.sound_file = absolute_audio(o->audio),
		};
		rhubarb_write(out, &keys, &r, o->format + 8);
		free((char *)r.sound_file);
	} else if (!strcmp(o->format, "motion3"))
		motion3_write(out, &keys, &o->params, duration, fps);
	else if (!strcmp(o->format, "aftereffects"))
		aekeys_write(out, &keys, &o->params, duration, fps);
	else if (!strcmp(o->format, "spine")) {
		struct spine_options sp = {
			.skeleton = o->skeleton, .slot = o->slot, .animation = o->animation,
			.extended = o->extended_shapes, .min_frames = o->min_frames, .fps = fps,
			.params = &o->params, .duration = duration,
		};
		spine_write(out, &keys, &sp);
	}
	else if (!strcmp(o->format, "vmd"))
		vmd_write(out, &keys, o->character ? ch.name : "iFACe");
	else
		glb_write(out, &ch, &keys, duration);
	if (o->character)
		character_free(&ch);
	keys_free(&keys);
}

static void export_phonemes(const struct export_options *o, FILE *out)
{
	struct phone_seq phones;
	phonemes_read(&phones, o->input);
	phone_formats_write(out, &phones, o->format);
	phonemes_free(&phones);
}

void export_run(const struct export_options *o)
{
	if (!find_format(o->format, FROM_KEYS, true))
		die_usage("unknown format '%s' (%s)", o->format, format_list);
	bool cues = !strncmp(o->format, "rhubarb-", 8) || !strcmp(o->format, "spine");
	bool spine = !strcmp(o->format, "spine");
	if (o->extended_shapes && !cues)
		die_usage("--extended-shapes is for the rhubarb-* formats and spine");
	if (o->extended_shapes)
		rhubarb_check_extended(o->extended_shapes, "--extended-shapes");
	if (o->min_frames && !cues)
		die_usage("--min-frames is for the rhubarb-* formats and spine");
	if (o->params.count && strcmp(o->format, "motion3") && strcmp(o->format, "aftereffects") && !spine)
		die_usage("--param is for --format motion3, spine and aftereffects");
	if ((o->slot || o->animation) && !spine)
		die_usage("--slot and --animation are for --format spine");
	if (spine && !o->skeleton)
		die_usage("--format spine needs the skeleton (--skeleton SKELETON.json): the animation is added to it");
	if (o->skeleton && !spine)
		die_usage("--skeleton is for --format spine");
	if (!strcmp(o->format, "glb") && !o->character)
		die_usage("--format glb needs the character (-c DIR): the file holds its meshes");
	bool to_stdout = !o->output || !strcmp(o->output, "-");
	enum stream from = export_input_is_keys(o->input) ? FROM_KEYS : FROM_PHONEMES;
	const struct format *f = find_format(o->format, from, false);
	if (!f) {
		const char *name = o->input && strcmp(o->input, "-") ? o->input : "stdin";
		if (from == FROM_KEYS)
			die_input(name, 1, "--format %s writes phonemes, but this is a key stream (give it iface-align's output)", o->format);
		die_input(name, 0, "--format %s writes keys, but this is not a key stream ('# iface-keys 1'; give it iface-visemes' or iface-stylize's output)", o->format);
	}
	double fps = o->fps > 0 ? o->fps : f->fps;
	if (o->fps > 0 && !f->fps)
		die_usage("--fps does not apply to --format %s (its times are seconds)", o->format);
	if (o->min_frames && fps > 100)
		die_usage("--min-frames at %g fps: cues are in centiseconds, so at most 100 fps", fps);
	if (f->binary && to_stdout && isatty(STDOUT_FILENO))
		die_usage("--format %s is binary: not writing it to a terminal (use -o FILE or a pipe)", o->format);
	struct output out;
	output_open(&out, o->output);
	if (from == FROM_KEYS)
		export_keys(o, fps, out.mem);
	else
		export_phonemes(o, out.mem);
	output_commit(&out);
}
