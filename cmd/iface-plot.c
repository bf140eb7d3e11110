/* iface-plot - draw key streams as weight curves over time, like the
 * paper's Figs. 4-5, so that tuning Cut/Power/Decay is a matter of looking.
 * See man/iface-plot.1. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "anim/plot.h"
#include "render/render.h"
#include "streams/keys.h"
#include "util/cli.h"
#include "util/die.h"

static const char usage[] =
"usage: iface-plot [-o OUT.png] [--size WxH] [--fps FPS] [--from S] [--to S]\n"
"                  [KEYS...]\n"
"\n"
"Draw each key stream (iface-keys 1; '-' or none: standard input) as a\n"
"panel of mouth-shape weight curves over time, with grey bars at the keys.\n"
"Panels are stacked in the order given: compare a stream before and after\n"
"iface-stylize by giving both.\n"
"\n"
"  -o, --output OUT.png  write the PNG there (default: standard output)\n"
"      --size WxH        picture size (default 1200 x 320 per panel)\n"
"      --fps FPS         frame rate of the frame axis (default 30)\n"
"      --from S, --to S  time range in seconds (default: all)\n"
"  -h, --help            show this help\n"
"      --version         show the version\n";

int main(int argc, char **argv)
{
	enum { OPT_SIZE = CLI_OPT_LONG, OPT_FPS, OPT_FROM, OPT_TO };
	static const struct option options[] = {
		{ "output", required_argument, 0, 'o' },
		{ "size", required_argument, 0, OPT_SIZE },
		{ "fps", required_argument, 0, OPT_FPS },
		{ "from", required_argument, 0, OPT_FROM },
		{ "to", required_argument, 0, OPT_TO },
		CLI_OPTIONS_END,
	};
	struct plot_options opt = { .fps = RENDER_DEFAULT_FPS };
	const char *out_path = "-";
	cli_start(argc, argv);
	for (int c; (c = getopt_long(argc, argv, "o:h", options, NULL)) != -1;) {
		switch (c) {
		case 'o': out_path = optarg; break;
		case OPT_SIZE: cli_size("--size", optarg, 200, 100, 16384, 16384, &opt.width, &opt.height); break;
		case OPT_FPS: opt.fps = cli_number("--fps", optarg, 1, 1000); break;
		case OPT_FROM: opt.from = cli_number("--from", optarg, 0, 1e6); break;
		case OPT_TO: opt.to = cli_number("--to", optarg, 0, 1e6); break;
		CLI_OPTIONS_CASES(usage, argv);
		}
	}
	int count = argc - optind > 0 ? argc - optind : 1;
	if (count > 16)
		die_usage("at most 16 streams in one picture");
	struct key_seq streams[16];
	const char *titles[16];
	char title_buf[16][512];
	for (int i = 0; i < count; i++) {
		const char *path = optind + i < argc ? argv[optind + i] : "-";
		keys_read(&streams[i], path);
		snprintf(title_buf[i], sizeof title_buf[i], "%s%s%s", streams[i].source,
		         streams[i].meta_count ? "   " : "", streams[i].meta_count ? streams[i].meta[streams[i].meta_count - 1] : "");
		titles[i] = title_buf[i];
	}
	if (!opt.width) {
		opt.width = 1200;
		opt.height = 320 * count;
	}
	plot_keys_png(streams, titles, count, &opt, out_path);
	for (int i = 0; i < count; i++)
		keys_free(&streams[i]);
	return 0;
}
