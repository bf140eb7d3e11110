/* video.c - frame sinks: Y4M, FFmpeg pipe, image sequences (see video.h). */
#include "render/video.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "render/encoder.h"
#include "render/imageio.h"
#include "render/mediafile.h"
#include "util/die.h"

enum kind { Y4M_STDOUT, Y4M_FILE, FFMPEG, IMAGES };

struct video {
	enum kind kind;
	struct video_options opt;
	char *path;
	FILE *stream;                /* Y4M: stdout, the temporary file or the pipe to FFmpeg */
	unsigned char *yuv;
	pid_t child;
	int child_err;               /* FFMPEG: what it writes on stderr (a memfd), or -1 */
	const char *format;          /* FFMPEG: its output format */
	bool single;                 /* IMAGES: one file without a pattern */
};

/* What to remove if the run does not complete; read by the signal handler,
 * so fixed-size and updated with signals blocked. */
static char temp_path[PATH_MAX];     /* file being written (ffmpeg's or a frame's) */
static char **done_paths;            /* frames already renamed into place */
static volatile long ndone;
static volatile pid_t cleanup_child;
static bool committed, registered;

static void cleanup(void)
{
	if (committed)
		return;
	if (cleanup_child > 0) {
		kill(cleanup_child, SIGKILL);   /* not TERM: it may wait on our pipe */
		waitpid(cleanup_child, NULL, 0);
		cleanup_child = 0;
	}
	if (temp_path[0])
		unlink(temp_path);
	for (long i = 0; i < ndone; i++)
		unlink(done_paths[i]);
	ndone = 0;
	temp_path[0] = '\0';
}

static void on_signal(int sig)
{
	cleanup();
	committed = true;
	signal(sig, SIG_DFL);
	raise(sig);
}

static void block_signals(sigset_t *old)
{
	sigset_t s;
	sigemptyset(&s);
	sigaddset(&s, SIGINT);
	sigaddset(&s, SIGTERM);
	sigaddset(&s, SIGHUP);
	sigprocmask(SIG_BLOCK, &s, old);
}

static void set_temp(const char *path)
{
	snprintf(temp_path, sizeof temp_path, "%s", path);
}

static void register_cleanup(void)
{
	if (registered)
		return;
	registered = true;
	atexit(cleanup);
	at_quick_exit(cleanup);   /* die()'s way out */
	struct sigaction sa;
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_signal;
	sigaction(SIGINT, &sa, NULL);
	sigaction(SIGTERM, &sa, NULL);
	sigaction(SIGHUP, &sa, NULL);
	signal(SIGPIPE, SIG_IGN);
}

static const char *extension(const char *path)
{
	const char *dot = strrchr(path, '.'), *slash = strrchr(path, '/');
	return dot && (!slash || dot > slash) ? dot + 1 : "";
}

/* The directory of path must take a new file: try one. */
static void check_writable(const char *path)
{
	char probe[PATH_MAX];
	snprintf(probe, sizeof probe, "%s.tmp.%ld", path, (long)getpid());
	int fd = open(probe, O_WRONLY | O_CREAT | O_EXCL, 0666);
	if (fd < 0)
		die_input(path, 0, "cannot write: %s", strerror(errno));
	close(fd);
	unlink(probe);
}

/* A printf pattern with exactly one integer conversion (%d, %05d, %i)? */
static bool is_pattern(const char *path, bool *ok)
{
	int conversions = 0;
	*ok = true;
	for (const char *p = path; *p; p++) {
		if (*p != '%')
			continue;
		if (p[1] == '%') {
			p++;
			continue;
		}
		p++;
		while (*p == '0' || *p == '-' || *p == ' ' || *p == '+')
			p++;
		while (*p >= '0' && *p <= '9')
			p++;
		if (*p != 'd' && *p != 'i')
			*ok = false;
		if (!*p)
			break;
		conversions++;
	}
	if (conversions > 1)
		*ok = false;
	return conversions > 0;
}

static char *frame_name(const struct video *v, long n)
{
	char buf[PATH_MAX];
	if (v->single)
		return xstrdup(v->path);
	snprintf(buf, sizeof buf, v->path, (int)n);
	return xstrdup(buf);
}

static void write_y4m_header(struct video *v)
{
	fprintf(v->stream, "YUV4MPEG2 W%d H%d F%d:1 Ip A1:1 C420jpeg\n", v->opt.width, v->opt.height, v->opt.fps);
}

/* A .y4m file: the stream into a temporary name beside it, renamed by
 * video_close. */
static void open_y4m_file(struct video *v)
{
	char tmp[PATH_MAX];
	snprintf(tmp, sizeof tmp, "%s.tmp.%ld", v->path, (long)getpid());
	sigset_t old;
	block_signals(&old);
	int fd = open(tmp, O_WRONLY | O_CREAT | O_EXCL, 0666);
	if (fd >= 0)
		set_temp(tmp);
	sigprocmask(SIG_SETMASK, &old, NULL);
	if (fd < 0 || !(v->stream = fdopen(fd, "w")))
		die_input(v->path, 0, "cannot write: %s", strerror(errno));
	setvbuf(v->stream, NULL, _IOFBF, 1 << 20);
}

static void start_ffmpeg(struct video *v)
{
	const char *ext = extension(v->path);
	const char *format = !strcasecmp(ext, "mkv") ? "matroska" : !strcasecmp(ext, "mov") ? "mov" : "mp4";
	v->format = format;
	char tmp[PATH_MAX];
	snprintf(tmp, sizeof tmp, "%s.tmp.%ld", v->path, (long)getpid());
	int fd = open(tmp, O_WRONLY | O_CREAT | O_EXCL, 0666);
	if (fd < 0)
		die_input(v->path, 0, "cannot write: %s", strerror(errno));
	close(fd);
	set_temp(tmp);
	char duration[32];
	snprintf(duration, sizeof duration, "%.6f", v->opt.duration);
	const char *argv[48];
	int n = 0;
	argv[n++] = "ffmpeg";
	argv[n++] = "-hide_banner";
	argv[n++] = "-loglevel";
	argv[n++] = "error";
	argv[n++] = "-nostdin";
	argv[n++] = "-y";
	argv[n++] = "-f";
	argv[n++] = "yuv4mpegpipe";
	argv[n++] = "-i";
	argv[n++] = "pipe:0";
	char offset[32];
	snprintf(offset, sizeof offset, "%.6f", v->opt.audio_start);
	if (v->opt.audio) {
		argv[n++] = "-ss";
		argv[n++] = offset;
		argv[n++] = "-i";
		argv[n++] = v->opt.audio;
		argv[n++] = "-map";
		argv[n++] = "0:v:0";
		argv[n++] = "-map";
		argv[n++] = "1:a:0";
		n += encoder_audio_args(argv + n);
		argv[n++] = "-t";
		argv[n++] = duration;
	}
	n += encoder_video_args(v->opt.preset, argv + n);
	if (!strcmp(format, "mp4") || !strcmp(format, "mov")) {
		argv[n++] = "-movflags";
		argv[n++] = "+faststart";
	}
	argv[n++] = "-f";
	argv[n++] = format;
	argv[n++] = tmp;
	argv[n] = NULL;
	int p[2];
	if (pipe(p) < 0)
		die_errno("cannot make a pipe to ffmpeg");
	/* its errors kept, to tell with the file whether it wrote it all */
	v->child_err = memfd_create("ffmpeg-stderr", MFD_CLOEXEC);
	sigset_t old;
	block_signals(&old);
	pid_t pid = fork();
	if (pid < 0)
		die_errno("cannot start ffmpeg");
	if (pid == 0) {
		sigprocmask(SIG_SETMASK, &old, NULL);
		signal(SIGINT, SIG_IGN);   /* the renderer stops it */
		signal(SIGPIPE, SIG_DFL);
		dup2(p[0], 0);
		close(p[0]);
		close(p[1]);
		if (v->child_err >= 0)
			dup2(v->child_err, 2);
		execvp("ffmpeg", (char *const *)argv);
		fprintf(stderr, "%s: cannot run ffmpeg: %s\n", progname(), strerror(errno));
		_exit(127);
	}
	v->child = pid;
	cleanup_child = pid;
	sigprocmask(SIG_SETMASK, &old, NULL);
	close(p[0]);
	fcntl(p[1], F_SETFD, FD_CLOEXEC);
	v->stream = fdopen(p[1], "w");
	if (!v->stream)
		die_errno("cannot open the pipe to ffmpeg");
	setvbuf(v->stream, NULL, _IOFBF, 1 << 20);
}

struct video *video_open(const char *path, const struct video_options *opt)
{
	struct video *v = xcalloc(1, sizeof *v);
	v->opt = *opt;
	v->path = xstrdup(path);
	register_cleanup();
	const char *ext = extension(path);
	if (!strcmp(path, "-")) {
		v->kind = Y4M_STDOUT;
		if (isatty(STDOUT_FILENO))
			die_usage("standard output is a terminal: use -o FILE.mp4, -o frames/%%05d.png, or a pipe (| mpv -)");
		v->stream = stdout;
		setvbuf(stdout, NULL, _IOFBF, 1 << 20);
	} else if (!strcasecmp(ext, "y4m")) {
		v->kind = Y4M_FILE;
	} else if (!strcasecmp(ext, "mp4") || !strcasecmp(ext, "mkv") || !strcasecmp(ext, "mov")) {
		v->kind = FFMPEG;
		if ((opt->width | opt->height) & 1)
			die_usage("%s: H.264 needs an even width and height, not %dx%d", path, opt->width, opt->height);
	} else if (imageio_can_write(path)) {
		v->kind = IMAGES;
		bool ok;
		bool pattern = is_pattern(path, &ok);
		if (!ok)
			die_input(path, 0, "a frame file name takes one %%d (e.g. frames/%%05d.png) and no other %% conversion");
		if (!pattern && opt->frames > 1)
			die_input(path, 0, "%ld frames need a file name pattern with %%d, e.g. frames/%%05d.png", opt->frames);
		v->single = !pattern;
		char *first = frame_name(v, 0);
		check_writable(first);
		free(first);
		done_paths = xcalloc((size_t)opt->frames + 1, sizeof *done_paths);
	} else
		die_input(path, 0, "unknown output type '.%s' (use -, .y4m, .mp4, .mkv, .mov, or images .png .exr .tif .jpg)", ext);
	if (v->kind != IMAGES) {
		size_t cw = (size_t)(opt->width + 1) / 2, chh = (size_t)(opt->height + 1) / 2;
		v->yuv = xmalloc((size_t)opt->width * opt->height + 2 * cw * chh);
	}
	if (v->kind == FFMPEG)
		start_ffmpeg(v);
	else if (v->kind == Y4M_FILE)
		open_y4m_file(v);
	if (v->kind != IMAGES)
		write_y4m_header(v);
	return v;
}

/* BT.601 limited range, chroma from 2x2 averages (centred, "420jpeg").
 * Whole 2x2 blocks take the fast branch-free loop; a last odd column or
 * row averages the pixels it has. */
static unsigned char chroma_u(int r, int g, int b)
{
	return (unsigned char)(((-38 * r - 74 * g + 112 * b + 128) >> 8) + 128);
}

static unsigned char chroma_v(int r, int g, int b)
{
	return (unsigned char)(((112 * r - 94 * g - 18 * b + 128) >> 8) + 128);
}

/* -O3 for this function only, so that GCC vectorises it: 4.3% of
 * iface-render's CPU time at -O2, 1.5% so (1280x720, the woman) */
__attribute__((optimize("O3"))) void video_rgba_to_yuv420(const unsigned char *rgba, int w, int h, unsigned char *out)
{
	int cw = (w + 1) / 2, ch = (h + 1) / 2;
	unsigned char *Y = out, *U = out + (size_t)w * h, *V = U + (size_t)cw * ch;
	for (size_t i = 0, n = (size_t)w * h; i < n; i++) {
		const unsigned char *p = rgba + 4 * i;
		Y[i] = (unsigned char)(((66 * p[0] + 129 * p[1] + 25 * p[2] + 128) >> 8) + 16);
	}
	for (int y = 0; y < ch; y++) {
		const unsigned char *p0 = rgba + (size_t)(2 * y) * w * 4;
		const unsigned char *p1 = 2 * y + 1 < h ? p0 + (size_t)w * 4 : p0;
		unsigned char *u = U + (size_t)y * cw, *v = V + (size_t)y * cw;
		int rows = 2 * y + 1 < h ? 2 : 1;
		if (rows == 2)
			for (int x = 0; x < w / 2; x++) {
				const unsigned char *a = p0 + 8 * x, *b = p1 + 8 * x;
				int r = (a[0] + a[4] + b[0] + b[4] + 2) >> 2;
				int g = (a[1] + a[5] + b[1] + b[5] + 2) >> 2;
				int bl = (a[2] + a[6] + b[2] + b[6] + 2) >> 2;
				u[x] = chroma_u(r, g, bl);
				v[x] = chroma_v(r, g, bl);
			}
		else
			for (int x = 0; x < w / 2; x++) {
				const unsigned char *a = p0 + 8 * x;
				int r = (a[0] + a[4] + 1) >> 1, g = (a[1] + a[5] + 1) >> 1, bl = (a[2] + a[6] + 1) >> 1;
				u[x] = chroma_u(r, g, bl);
				v[x] = chroma_v(r, g, bl);
			}
		if (w & 1) {
			const unsigned char *a = p0 + 4 * (w - 1), *b = p1 + 4 * (w - 1);
			int n = rows;
			int r = (a[0] + (rows == 2 ? b[0] : 0) + n / 2) / n;
			int g = (a[1] + (rows == 2 ? b[1] : 0) + n / 2) / n;
			int bl = (a[2] + (rows == 2 ? b[2] : 0) + n / 2) / n;
			u[cw - 1] = chroma_u(r, g, bl);
			v[cw - 1] = chroma_v(r, g, bl);
		}
	}
}

static void write_image(struct video *v, long n, const unsigned char *rgba)
{
	char *name = frame_name(v, n);
	char tmp[PATH_MAX];
	snprintf(tmp, sizeof tmp, "%s.tmp.%ld", name, (long)getpid());
	sigset_t old;
	block_signals(&old);
	set_temp(tmp);
	sigprocmask(SIG_SETMASK, &old, NULL);
	char err[512];
	if (!imageio_write(tmp, name, v->opt.width, v->opt.height, rgba, v->opt.alpha, err, sizeof err))
		die("cannot write %s: %s", name, err);   /* a full disk: the system's failure, exit 1 */
	block_signals(&old);
	if (rename(tmp, name) < 0) {
		int e = errno;
		sigprocmask(SIG_SETMASK, &old, NULL);
		errno = e;
		die_errno("cannot write %s", name);
	}
	temp_path[0] = '\0';
	if (ndone < v->opt.frames + 1)
		done_paths[ndone++] = name;
	sigprocmask(SIG_SETMASK, &old, NULL);
}

static _Noreturn void ffmpeg_failed(struct video *v, const char *why);

void video_frame(struct video *v, long n, const unsigned char *rgba)
{
	if (v->kind == IMAGES) {
		write_image(v, n, rgba);
		return;
	}
	int w = v->opt.width, h = v->opt.height;
	size_t cw = (size_t)(w + 1) / 2, ch = (size_t)(h + 1) / 2;
	size_t size = (size_t)w * h + 2 * cw * ch;
	video_rgba_to_yuv420(rgba, w, h, v->yuv);
	/* flushed: the whole frame goes now, not its tail with the next one
	 * (a player shows it as soon as it is complete) */
	if (fputs("FRAME\n", v->stream) < 0 || fwrite(v->yuv, 1, size, v->stream) != size || fflush(v->stream) != 0) {
		if (v->kind == Y4M_FILE)
			die_errno("cannot write %s", v->path);
		if (v->kind == FFMPEG)
			ffmpeg_failed(v, strerror(errno));
		die_errno("cannot write to standard output");
	}
}

/* Wait for ffmpeg (once); its exit status. */
static int wait_ffmpeg(struct video *v)
{
	static int status;
	if (v->child > 0) {
		while (waitpid(v->child, &status, 0) < 0 && errno == EINTR)
			;
		v->child = 0;
		cleanup_child = 0;
	}
	return status;
}

/* The first line ffmpeg wrote on its standard error, or "". */
static void ffmpeg_error(const struct video *v, char *line, size_t len)
{
	line[0] = '\0';
	ssize_t n = v->child_err >= 0 ? pread(v->child_err, line, len - 1, 0) : 0;
	line[n > 0 ? n : 0] = '\0';
	line[strcspn(line, "\n")] = '\0';
}

/* One line naming what went wrong with ffmpeg (why, its exit, its first
 * error), exit 1; the temporary file goes with the exit (cleanup). */
static _Noreturn void ffmpeg_failed(struct video *v, const char *why)
{
	if (v->stream) {
		fclose(v->stream);
		v->stream = NULL;
	}
	int status = wait_ffmpeg(v);
	char err[1024], exit_how[64] = "";
	ffmpeg_error(v, err, sizeof err);
	if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
		snprintf(exit_how, sizeof exit_how, " (%s %d)", WIFEXITED(status) ? "exit status" : "signal",
		         WIFEXITED(status) ? WEXITSTATUS(status) : WTERMSIG(status));
	die("ffmpeg failed writing %s%s%s%s%s%s", v->path, exit_how, why ? ": " : "", why ? why : "",
	    err[0] ? (why ? "; ffmpeg: " : ": ") : "", err);
}

/* The temporary file (ffmpeg's output, a .y4m) to its name. */
static void rename_into_place(struct video *v)
{
	sigset_t old;
	block_signals(&old);
	if (rename(temp_path, v->path) < 0)
		die_errno("cannot write %s", v->path);
	temp_path[0] = '\0';
	sigprocmask(SIG_SETMASK, &old, NULL);
}

void video_close(struct video *v)
{
	if (v->kind == Y4M_STDOUT) {
		if (fflush(stdout) != 0)
			die_errno("cannot write to standard output");
	} else if (v->kind == Y4M_FILE) {
		if (fclose(v->stream) != 0)
			die_errno("cannot write %s", v->path);
		rename_into_place(v);
	} else if (v->kind == FFMPEG) {
		/* all of it checked: ffmpeg can exit 0 after failing to write its
		 * trailer, with an error on stderr and half a file */
		FILE *pipe_to = v->stream;
		v->stream = NULL;
		if (fclose(pipe_to) != 0)
			ffmpeg_failed(v, strerror(errno));
		int status = wait_ffmpeg(v);
		char err[1024];
		ffmpeg_error(v, err, sizeof err);
		if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || err[0])
			ffmpeg_failed(v, NULL);
		const char *why = mediafile_incomplete(temp_path, v->format);
		if (why)
			ffmpeg_failed(v, why);
		if (v->child_err >= 0)
			close(v->child_err);
		rename_into_place(v);
	}
	committed = true;
	for (long i = 0; i < ndone; i++)
		free(done_paths[i]);
	free(done_paths);
	done_paths = NULL;
	ndone = 0;
	free(v->yuv);
	free(v->path);
	free(v);
}
