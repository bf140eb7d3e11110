/* iface-boothd - the booth as a web page (paper §2, §5.1, Fig. 2): a
 * visitor's touch-screen front end and the animator's tuning page, served
 * on libmicrohttpd.  See man/iface-boothd.1. */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "booth/booth.h"
#include "booth/server.h"
#include "render/render.h"
#include "render/renderjob.h"
#include "util/cli.h"
#include "util/datadir.h"
#include "util/die.h"
#include "util/path.h"
#include "util/textin.h"

static const char usage[] =
"usage: iface-boothd [--listen ADDR:PORT] [--lines FILE] [-c CHARACTER]...\n"
"                    [--out DIR] [--size WxH] [--fps N] [--samples N]\n"
"                    [--threads N] [--web DIR] [--no-tuning]\n"
"\n"
"Serve the booth as a web page: the visitor picks one of the lines, records\n"
"it with the browser's microphone, and watches the character say it while\n"
"the video is rendered; /tune is the animator's page (Cut, Power, Decay).\n"
"Prints the booth's URL on standard output; stops on Ctrl-C or SIGTERM.\n"
"\n"
"      --listen ADDR:PORT  where to listen (default " BOOTH_DEFAULT_LISTEN "; port 0:\n"
"                       any free one; [::1]:PORT for IPv6)\n"
"      --lines FILE     the dialogue lines, one a line, # comments (default:\n"
"                       the installed booth-lines.ja.txt; the first 8)\n"
"  -c, --character DIR  a character to offer (repeatable; the first is the\n"
"                       default; default: the installed ones, woman first)\n"
"      --out DIR        keep every take there (DIR/take-NNNN: the recording,\n"
"                       the streams, take.mp4); default: takes are removed\n"
"      --size WxH       video size (default 1280x720)\n"
"      --fps N          frames per second (default 30)\n"
"      --samples N      multisampling 1, 2 or 4 (default 4)\n"
"      --threads N      renderers drawing at once (default 2 with 2 CPUs)\n"
"      --web DIR        the pages (default: the installed booth-web folder)\n"
"      --no-tuning      no /tune page and no tuning API (a public booth)\n"
"  -v, --verbose        log every request\n"
"  -h, --help           show this help\n"
"      --version        show the version\n";

/* The dialogue lines of path: blank and # lines skipped, the first
 * BOOTH_MAX_LINES kept. */
static void read_lines(struct booth_config *c, const char *path)
{
	struct textin in;
	textin_open(&in, path);
	char *line;
	while ((line = textin_next(&in)) && c->nlines < BOOTH_MAX_LINES) {
		char *t = trim(line);
		if (!*t || *t == '#')
			continue;
		if (strlen(t) > 1000)
			die_input(in.name, in.line, "a line of dialogue longer than 1000 bytes");
		c->lines[c->nlines++] = xstrdup(t);
	}
	textin_close(&in);
	if (!c->nlines)
		die_input(path, 0, "no dialogue lines (one a line; # starts a comment)");
	c->lines_path = xstrdup(path);
}

static int by_name(const void *a, const void *b)
{
	const char *x = *(char *const *)a, *y = *(char *const *)b;
	/* iface run's default character first */
	bool wx = !strcmp(strrchr(x, '/') + 1, BOOTH_DEFAULT_CHARACTER), wy = !strcmp(strrchr(y, '/') + 1, BOOTH_DEFAULT_CHARACTER);
	return wx != wy ? wy - wx : strcmp(x, y);
}

/* Every installed character folder (one with a character.conf). */
static void installed_characters(struct booth_config *c)
{
	char *root = data_path("characters");
	DIR *d = root ? opendir(root) : NULL;
	char *found[BOOTH_MAX_CHARACTERS];
	int n = 0;
	for (struct dirent *e; d && (e = readdir(d)) && c->ncharacters + n < BOOTH_MAX_CHARACTERS;) {
		if (e->d_name[0] == '.')
			continue;
		char *dir = path_join(root, e->d_name), *conf = path_join(dir, "character.conf");
		if (access(conf, R_OK) == 0)
			found[n++] = dir;
		else
			free(dir);
		free(conf);
	}
	if (d)
		closedir(d);
	free(root);
	qsort(found, (size_t)n, sizeof *found, by_name);
	for (int i = 0; i < n; i++)
		c->characters[c->ncharacters++] = found[i];
}

/* An installed data file or folder: NAME, or scripts/NAME in the source tree. */
static char *installed(const char *name)
{
	char *p = data_path(name);
	if (!p) {
		char *rel = path_join("scripts", name);
		p = data_path(rel);
		free(rel);
	}
	if (!p)
		die("cannot find %s (is iFACe installed? set IFACE_DATADIR to its data directory)", name);
	return p;
}

int main(int argc, char **argv)
{
	enum { OPT_LISTEN = CLI_OPT_LONG, OPT_LINES, OPT_OUT, OPT_SIZE, OPT_FPS, OPT_SAMPLES, OPT_THREADS, OPT_WEB,
	       OPT_NO_TUNING };
	static const struct option options[] = {
		{ "listen", required_argument, 0, OPT_LISTEN },
		{ "lines", required_argument, 0, OPT_LINES },
		{ "character", required_argument, 0, 'c' },
		{ "out", required_argument, 0, OPT_OUT },
		{ "size", required_argument, 0, OPT_SIZE },
		{ "fps", required_argument, 0, OPT_FPS },
		{ "samples", required_argument, 0, OPT_SAMPLES },
		{ "threads", required_argument, 0, OPT_THREADS },
		{ "web", required_argument, 0, OPT_WEB },
		{ "no-tuning", no_argument, 0, OPT_NO_TUNING },
		{ "verbose", no_argument, 0, 'v' },
		CLI_OPTIONS_END,
	};
	static struct booth_config c;
	c.render = (struct render_options){ RENDER_DEFAULT_WIDTH, RENDER_DEFAULT_HEIGHT, RENDER_DEFAULT_SAMPLES, false };
	c.fps = RENDER_DEFAULT_FPS;
	c.threads = render_job_default_threads();
	c.tuning = true;
	const char *lines = NULL, *web = NULL;
	cli_start(argc, argv);
	booth_parse_listen(&c, "--listen", BOOTH_DEFAULT_LISTEN);
	for (int o; (o = getopt_long(argc, argv, "c:vh", options, NULL)) != -1;) {
		switch (o) {
		case OPT_LISTEN: booth_parse_listen(&c, "--listen", optarg); break;
		case OPT_LINES: lines = optarg; break;
		case 'c':
			if (c.ncharacters == BOOTH_MAX_CHARACTERS)
				die_usage("at most %d characters", BOOTH_MAX_CHARACTERS);
			c.characters[c.ncharacters++] = xstrdup(optarg);
			break;
		case OPT_OUT: c.out_dir = xstrdup(optarg); break;
		case OPT_SIZE:
			cli_size("--size", optarg, 16, 16, 3840, 2160, &c.render.width, &c.render.height);
			if ((c.render.width | c.render.height) & 1)
				die_usage("--size: H.264 needs an even width and height, not %s", optarg);
			break;
		case OPT_FPS: c.fps = (int)cli_integer("--fps", optarg, 1, 60); break;
		case OPT_SAMPLES: c.render.samples = (int)cli_integer("--samples", optarg, 1, 4); break;
		case OPT_THREADS: c.threads = (int)cli_integer("--threads", optarg, 1, 8); break;
		case OPT_WEB: web = optarg; break;
		case OPT_NO_TUNING: c.tuning = false; break;
		case 'v': c.verbose = true; break;
		CLI_OPTIONS_CASES(usage, argv);
		}
	}
	if (optind < argc)
		die_usage("unexpected argument '%s' (see --help)", argv[optind]);
	for (int i = 0; i < c.ncharacters; i++)
		if (access(c.characters[i], R_OK) != 0)
			die_input(c.characters[i], 0, "no such character folder");
	if (c.ncharacters == 0)
		installed_characters(&c);
	if (c.ncharacters == 0)
		die("no characters installed (make characters, or give -c DIR)");
	char *lines_path = lines ? xstrdup(lines) : installed("booth-lines.ja.txt");
	read_lines(&c, lines_path);
	free(lines_path);
	c.web_dir = web ? xstrdup(web) : installed("booth-web");
	char index[4096];
	snprintf(index, sizeof index, "%s/index.html", c.web_dir);
	if (access(index, R_OK) != 0)
		die_input(c.web_dir, 0, "no index.html: not the booth's pages (see --web)");
	const char *tmp = getenv("TMPDIR");
	char work[4096];
	snprintf(work, sizeof work, "%s/iface-boothd.XXXXXX", tmp && *tmp ? tmp : "/tmp");
	if (!mkdtemp(work))
		die_errno("cannot make a temporary folder in %s", tmp && *tmp ? tmp : "/tmp");
	c.work_dir = work;
	booth_serve(&c);
	return 0;
}
