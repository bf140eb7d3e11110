/* iface-render - a key stream in, the character speaking out: blendshapes
 * in the vertex shader, toon shading, outlines (paper §4.4, §5).
 * See man/iface-render.1. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "audio/audio.h"
#include "render/character_load.h"
#include "render/encoder.h"
#include "render/model.h"
#include "render/render.h"
#include "render/renderjob.h"
#include "render/timeline.h"
#include "render/video.h"
#include "streams/keys.h"
#include "util/cli.h"
#include "util/clock.h"
#include "util/die.h"
#include "util/progress.h"

static const char usage[] =
"usage: iface-render -c CHARACTER [-o OUT] [--fps N] [--size WxH] [--audio AUDIO]\n"
"                    [--start S] [--end S] [--expression NAME[:W]]... [--no-blink]\n"
"                    [--transparent] [--samples N] [--threads N] [--preset P]\n"
"                    [-q] [-v] [KEYS|-]\n"
"       iface-render [--preset P] --encoder-args\n"
"\n"
"Render a key stream (iface-keys 1) with a character: frame n shows time\n"
"n/fps, weights interpolated linearly between keys; the blendshapes are\n"
"summed in the vertex shader and drawn with toon shading and outlines\n"
"through OSMesa (OpenGL 3.3 core).\n"
"\n"
"  -c, --character DIR  character folder (character.conf, neutral.obj and the\n"
"                       shapes), or a .glb/.gltf/.vrm file\n"
"  -o, --output OUT     - (default): a Y4M stream on stdout; NAME.y4m: the same\n"
"                       in a file; NAME.mp4 (.mkv,\n"
"                       .mov): H.264 through ffmpeg, with --audio muxed in;\n"
"                       frames/%05d.png (.exr .tif .jpg): one image per\n"
"                       frame; NAME.png: a single frame\n"
"      --fps N          frames per second (default " CLI_STR(RENDER_DEFAULT_FPS) ")\n"
"      --size WxH       picture size (default " CLI_STR(RENDER_DEFAULT_WIDTH) "x" CLI_STR(RENDER_DEFAULT_HEIGHT) ", each side 8 to 8192)\n"
"      --audio AUDIO    the sound: the video is exactly as long as it, and\n"
"                       .mp4 output carries it\n"
"      --start S        first time to render, seconds (default 0)\n"
"      --end S          render up to (not including) S seconds (default: the\n"
"                       audio's length, else up to the last key)\n"
"      --expression NAME[:W]  hold an expression (joy anger sorrow surprise)\n"
"                       at weight W (default 1); may be repeated\n"
"      --no-blink       do not blink (default: blink if the character can)\n"
"      --transparent    transparent background (PNG, TIFF, EXR alpha)\n"
"      --samples N      multisampling: 1 (off, twice as fast: previews), 2 or 4\n"
"                       (default " CLI_STR(RENDER_DEFAULT_SAMPLES) ")\n"
"      --threads N      renderers drawing frames at once, each an OpenGL\n"
"                       context in a thread (default 2 with 2 or more CPUs,\n"
"                       else 1; one per 48 frames)\n"
"      --preset P       x264's preset for .mp4 .mkv .mov (default " ENCODER_DEFAULT_PRESET "):\n"
"                       " ENCODER_PRESETS "\n"
"      --encoder-args   print the ffmpeg options of such a file's sound and\n"
"                       picture, one a line, and exit (for scripts that run\n"
"                       ffmpeg themselves)\n"
"  -q, --quiet          no progress line\n"
"  -v, --verbose        print the start-up times, the CPU time per frame, the\n"
"                       frame rate and the first frame's delay at the end\n"
"  -h, --help           show this help\n"
"      --version        show the version\n";

/* What the renderers' threads share: the frames' weights and where the
 * pictures go. */
struct run {
	const struct timeline *tl;
	struct video *video;
	struct progress progress;
	struct progress since_keys;     /* (a clock of wall and CPU time from the end of the keys) */
	double first_wall, first_cpu;   /* the first picture out: seconds after the keys, CPU (-v) */
};

static void frame_weights(void *ctx, long n, float *w)
{
	const struct run *run = ctx;
	timeline_weights(run->tl, n, w);
}

static void frame_out(void *ctx, long n, const unsigned char *rgba)
{
	struct run *run = ctx;
	video_frame(run->video, n, rgba);
	if (run->progress.done == 0) {
		run->first_wall = wall_seconds() - run->since_keys.start;
		run->first_cpu = progress_cpu_seconds(&run->since_keys);
	}
	progress_step(&run->progress);
}

/* --encoder-args: the sound's options, then the picture's, one a line */
static void print_encoder_args(const char *preset)
{
	const char *args[2 * ENCODER_MAX_ARGS];
	int n = encoder_audio_args(args);
	n += encoder_video_args(preset, args + n);
	for (int i = 0; i < n; i++)
		printf("%s\n", args[i]);
}

int main(int argc, char **argv)
{
	enum { OPT_FPS = CLI_OPT_LONG, OPT_SIZE, OPT_AUDIO, OPT_START, OPT_END, OPT_EXPR, OPT_NOBLINK,
	       OPT_TRANSPARENT, OPT_SAMPLES, OPT_THREADS, OPT_PRESET, OPT_ENCODER_ARGS };
	static const struct option options[] = {
		{ "character", required_argument, 0, 'c' },
		{ "output", required_argument, 0, 'o' },
		{ "fps", required_argument, 0, OPT_FPS },
		{ "size", required_argument, 0, OPT_SIZE },
		{ "audio", required_argument, 0, OPT_AUDIO },
		{ "start", required_argument, 0, OPT_START },
		{ "end", required_argument, 0, OPT_END },
		{ "expression", required_argument, 0, OPT_EXPR },
		{ "no-blink", no_argument, 0, OPT_NOBLINK },
		{ "transparent", no_argument, 0, OPT_TRANSPARENT },
		{ "samples", required_argument, 0, OPT_SAMPLES },
		{ "threads", required_argument, 0, OPT_THREADS },
		{ "preset", required_argument, 0, OPT_PRESET },
		{ "encoder-args", no_argument, 0, OPT_ENCODER_ARGS },
		{ "quiet", no_argument, 0, 'q' },
		{ "verbose", no_argument, 0, 'v' },
		CLI_OPTIONS_END,
	};
	const char *char_dir = NULL, *out_path = "-", *audio_path = NULL, *preset = ENCODER_DEFAULT_PRESET;
	const char *expressions[MAX_SHAPES];
	int nexpr = 0, fps = RENDER_DEFAULT_FPS, threads = render_job_default_threads();
	double start = 0, end = -1;
	bool blink = true, quiet = false, verbose = false, encoder_args = false;
	struct render_options ro = { RENDER_DEFAULT_WIDTH, RENDER_DEFAULT_HEIGHT, RENDER_DEFAULT_SAMPLES, false };
	cli_start(argc, argv);
	for (int c; (c = getopt_long(argc, argv, "c:o:qvh", options, NULL)) != -1;) {
		switch (c) {
		case 'c': char_dir = optarg; break;
		case 'o': out_path = optarg; break;
		case OPT_FPS: fps = (int)cli_integer("--fps", optarg, 1, 240); break;
		case OPT_SIZE: cli_size("--size", optarg, 8, 8, 8192, 8192, &ro.width, &ro.height); break;
		case OPT_AUDIO: audio_path = optarg; break;
		case OPT_START: start = cli_number("--start", optarg, 0, 1e6); break;
		case OPT_END: end = cli_number("--end", optarg, 0, 1e6); break;
		case OPT_EXPR:
			if (nexpr == MAX_SHAPES)
				die_usage("too many --expression options");
			expressions[nexpr++] = optarg;
			break;
		case OPT_NOBLINK: blink = false; break;
		case OPT_TRANSPARENT: ro.transparent = true; break;
		case OPT_SAMPLES: ro.samples = (int)cli_integer("--samples", optarg, 1, 4); break;
		case OPT_THREADS: threads = (int)cli_integer("--threads", optarg, 1, 8); break;
		case OPT_PRESET:
			if (!encoder_preset_known(optarg))
				die_usage("--preset: '%s' is not one of x264's presets (" ENCODER_PRESETS ")", optarg);
			preset = optarg;
			break;
		case OPT_ENCODER_ARGS: encoder_args = true; break;
		case 'q': quiet = true; break;
		case 'v': verbose = true; break;
		CLI_OPTIONS_CASES(usage, argv);
		}
	}
	const char *in_path = cli_one_input(argc, argv);
	if (encoder_args) {
		print_encoder_args(preset);
		return 0;
	}
	if (!char_dir)
		die_usage("no character: use -c characters/NAME (see --help)");

	/* the character and the first renderer (its shaders compiled) before
	 * the key stream: in a pipeline this overlaps the stages before us */
	double t0 = wall_seconds();
	struct character ch;
	character_load(&ch, char_dir);
	double t_char = wall_seconds();
	struct model m;
	model_build(&m, &ch);
	double t_model = wall_seconds();
	struct render_job *job = render_job_open(&ch, &m, &ro);
	if (cli_input_pending(in_path)) {
		/* we would only be waiting: open the other renderers and draw the
		 * character at rest (no key: the expressions and the first frame's
		 * blink), so that the first frames redraw only the mouth */
		float w[MAX_SHAPES];
		timeline_rest_weights(&ch, fps, start, blink, expressions, nexpr, w);
		render_job_prestart(job, threads, w);
	}
	double t_renderer = wall_seconds();
	struct key_seq keys;
	keys_read(&keys, in_path);
	struct progress since_keys;
	progress_start(&since_keys, 0, false);
	double t_keys = since_keys.start;
	double duration = 0;
	if (audio_path) {
		struct audio a;
		audio_read(&a, audio_path, 0);
		duration = audio_duration(&a);
		audio_free(&a);
	}
	struct timeline tl;
	timeline_init(&tl, &ch, &keys, fps, start, end, duration, blink);
	for (int i = 0; i < nexpr; i++)
		timeline_expression(&tl, &ch, expressions[i]);

	long frames = tl.last - tl.first + 1;
	double length = (end >= 0 ? end : duration > 0 ? duration : (tl.last + 1) / (double)fps) - start;
	struct video_options vo = { ro.width, ro.height, fps, frames, ro.transparent, audio_path, length, start, preset };
	struct run run = { &tl, video_open(out_path, &vo), { 0 }, since_keys, 0, 0 };
	if (verbose)
		fprintf(stderr, "%s: start-up: character %.0f ms, model %.0f ms, renderer %.0f ms, then the keys %.0f ms\n",
		        progname(), 1e3 * (t_char - t0), 1e3 * (t_model - t_char), 1e3 * (t_renderer - t_model),
		        1e3 * (t_keys - t_renderer));
	progress_start(&run.progress, frames, !quiet);
	render_job_run(job, threads, tl.first, tl.last, frame_weights, frame_out, &run);
	video_close(run.video);
	double seconds = progress_end(&run.progress);
	if (verbose)
		fprintf(stderr, "%s: %ld frames of %dx%d, %zu triangles, %.0f%% of the pixels redrawn, in %.2f s, "
		        "%.1f ms of CPU per frame: %.1f fps; the first frame out %.0f ms after the end of the keys (%.0f ms of CPU)\n",
		        progname(), frames, ro.width, ro.height, m.nindices / 3, 100 * render_job_redrawn(job), seconds,
		        1e3 * progress_cpu_seconds(&run.progress) / frames, frames / seconds,
		        1e3 * run.first_wall, 1e3 * run.first_cpu);
	render_job_close(job);
	model_free(&m);
	character_free(&ch);
	keys_free(&keys);
	return 0;
}
