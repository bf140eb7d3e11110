/* audio.c - audio input through libsndfile + libsoxr, block by block, and
 * WAV output through a spool file (audio.h). */
#include "audio/audio.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <sndfile.h>
#include <stdbool.h>
#include <stdint.h>
#include <soxr.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "util/clock.h"
#include "util/die.h"
#include "util/output.h"

/* A memory file for libsndfile's virtual I/O: lets us read audio from a
 * pipe (libsndfile needs to seek). */
struct memfile {
	unsigned char *data;
	size_t size, cap, pos;
};

static sf_count_t mem_len(void *u) { return (sf_count_t)((struct memfile *)u)->size; }

static sf_count_t mem_seek(sf_count_t off, int whence, void *u)
{
	struct memfile *m = u;
	sf_count_t base = whence == SEEK_SET ? 0 : whence == SEEK_CUR ? (sf_count_t)m->pos : (sf_count_t)m->size;
	sf_count_t p = base + off;
	if (p < 0)
		return -1;
	m->pos = (size_t)p;
	return p;
}

static sf_count_t mem_read(void *ptr, sf_count_t count, void *u)
{
	struct memfile *m = u;
	if (m->pos >= m->size)
		return 0;
	size_t n = (size_t)count;
	if (n > m->size - m->pos)
		n = m->size - m->pos;
	memcpy(ptr, m->data + m->pos, n);
	m->pos += n;
	return (sf_count_t)n;
}

static sf_count_t mem_tell(void *u) { return (sf_count_t)((struct memfile *)u)->pos; }

static SF_VIRTUAL_IO mem_io = { mem_len, mem_seek, mem_read, NULL, mem_tell };

static void slurp_stdin(struct memfile *m)
{
	for (;;) {
		GROW(m->data, m->cap, m->size + 65536);
		ssize_t n = read(STDIN_FILENO, m->data + m->size, m->cap - m->size);
		if (n < 0 && errno == EINTR)
			continue;
		if (n < 0)
			die_input("stdin", 0, "cannot read audio: %s", strerror(errno));
		if (n == 0)
			break;
		m->size += (size_t)n;
	}
}

/* Where the audio comes from: a file (read by descriptor) or the copy of
 * standard input. */
struct source { int fd; const struct memfile *mem; size_t size; };

static bool read_at(const struct source *src, size_t off, unsigned char *buf, size_t n)
{
	if (src->mem) {
		if (off > src->mem->size || n > src->mem->size - off)
			return false;
		memcpy(buf, src->mem->data + off, n);
		return true;
	}
	return pread(src->fd, buf, n, (off_t)off) == (ssize_t)n;
}

static uint32_t le32(const unsigned char *p)
{
	return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

/* A RIFF WAV whose data chunk promises more bytes than the file holds was
 * cut off (a copy or a download that stopped): the seconds promised and
 * those there, or false.  A length of 0 or of 2 GiB - 64 KiB and more is a
 * recorder's stand-in, written to a pipe before it knew the real one
 * (arecord 0x7fffffff or 0x80000000, sox 0x7ffff000, ffmpeg 0xffffffff): such
 * a stream is read to its end. */
static bool wav_cut_off(const struct source *src, const SF_INFO *info, double *promised, double *there)
{
	unsigned char h[12];
	if ((info->format & SF_FORMAT_TYPEMASK) != SF_FORMAT_WAV || !read_at(src, 0, h, 12) || memcmp(h, "RIFF", 4) ||
	    memcmp(h + 8, "WAVE", 4))
		return false;
	size_t block = 0;
	for (size_t at = 12; at <= src->size && src->size - at >= 8;) {
		if (!read_at(src, at, h, 8))
			return false;
		size_t len = le32(h + 4);
		if (!memcmp(h, "fmt ", 4) && len >= 16) {
			unsigned char fmt[16];
			if (read_at(src, at + 8, fmt, 16))
				block = (size_t)(fmt[12] | fmt[13] << 8);
		}
		if (!memcmp(h, "data", 4)) {
			size_t have = src->size - at - 8;
			if (len == 0 || len >= 0x7fff0000u || len <= have || !block)
				return false;
			*promised = (double)(len / block) / info->samplerate;
			*there = (double)(have / block) / info->samplerate;
			return true;
		}
		at += 8 + len + (len & 1);
	}
	return false;
}

/* An open take (struct audio_stream's private part): the file through
 * libsndfile, the copy of standard input, the converter, and the block
 * being handed out. */
enum { STREAM_BLOCK = 4096 };

struct audio_source {
	SNDFILE *sf;
	SF_INFO info;
	struct memfile mem;      /* standard input, whole (libsndfile seeks) */
	struct source src;       /* for the cut-off check */
	const char *name;
	soxr_t soxr;             /* NULL when the rate stays */
	double ratio;            /* output rate / file rate */
	float *frames;           /* STREAM_BLOCK frames of the file's channels */
	float *mono;             /* STREAM_BLOCK of them averaged */
	float *out;              /* samples at the output rate, not yet handed out */
	size_t out_cap, out_n, out_pos;
	size_t header_frames;    /* what the header says, within the file's size */
	size_t read_frames;      /* frames read from the file */
	size_t given;            /* samples handed out */
	bool ended;              /* the file's end reached and everything converted */
};

static void stream_start_converter(struct audio_stream *s)
{
	struct audio_source *p = s->source;
	if (p->soxr)
		soxr_delete(p->soxr);
	p->soxr = NULL;
	if (s->rate == s->source_rate)
		return;
	soxr_io_spec_t io = soxr_io_spec(SOXR_FLOAT32_I, SOXR_FLOAT32_I);
	soxr_quality_spec_t q = soxr_quality_spec(SOXR_HQ, 0);
	soxr_error_t err = NULL;
	p->soxr = soxr_create(s->source_rate, s->rate, 1, &err, &io, &q, NULL);
	if (err)
		die("cannot resample %d Hz to %d Hz: %s", s->source_rate, s->rate, err);
}

void audio_stream_open(struct audio_stream *s, const char *path, int rate)
{
	double t0 = cpu_seconds();
	memset(s, 0, sizeof *s);
	struct audio_source *p = xcalloc(1, sizeof *p);
	s->source = p;
	p->src = (struct source){ -1, NULL, 0 };
	p->name = path;
	if (!path || !strcmp(path, "-")) {
		p->name = "stdin";
		slurp_stdin(&p->mem);
		if (!p->mem.size)
			die_input(p->name, 0, "empty input: no audio");
		p->src.mem = &p->mem;
		p->src.size = p->mem.size;
		p->sf = sf_open_virtual(&mem_io, SFM_READ, &p->info, &p->mem);
	} else {
		p->src.fd = open(path, O_RDONLY);
		struct stat st;
		if (p->src.fd < 0)
			die_input(path, 0, "cannot open: %s", strerror(errno));
		if (fstat(p->src.fd, &st) == 0 && S_ISREG(st.st_mode))
			p->src.size = (size_t)st.st_size;
		p->sf = sf_open(path, SFM_READ, &p->info);
	}
	const SF_INFO *info = &p->info;
	if (!p->sf)
		die_input(p->name, 0, "cannot read audio: %s", sf_strerror(NULL));
	if (info->channels < 1 || info->samplerate < 1)
		die_input(p->name, 0, "audio declares %d channels at %d Hz", info->channels, info->samplerate);
	if (info->samplerate < AUDIO_RATE_MIN || info->samplerate > AUDIO_RATE_MAX)
		die_input(p->name, 0, "a sample rate of %d Hz (iFACe reads %d to %d Hz)", info->samplerate, AUDIO_RATE_MIN,
		          AUDIO_RATE_MAX);
	sf_command(p->sf, SFC_SET_NORM_FLOAT, NULL, SF_TRUE);
	s->source_rate = info->samplerate;
	s->source_channels = info->channels;
	s->rate = rate > 0 ? rate : info->samplerate;
	p->ratio = (double)s->rate / s->source_rate;
	/* only as many frames as the file has bytes (where its size is
	 * known): a header can claim anything (a 68-byte FLAC asked for 4 GB) */
	if (info->frames > 0 && p->src.size > 0)
		p->header_frames = (size_t)(info->frames < (sf_count_t)p->src.size ? info->frames : (sf_count_t)p->src.size);
	s->expected = (size_t)ceil((double)p->header_frames * p->ratio);
	p->frames = xmalloc(sizeof(float) * STREAM_BLOCK * (size_t)info->channels);
	p->mono = xmalloc(sizeof(float) * STREAM_BLOCK);
	stream_start_converter(s);
	s->read_seconds = cpu_seconds() - t0;
}

/* The file's end: the checks that need all of it, the converter's last
 * samples, and the exact duration: round(frames * ratio) samples. */
static void stream_end(struct audio_stream *s)
{
	struct audio_source *p = s->source;
	if (sf_error(p->sf))
		die_input(p->name, 0, "cannot read audio: %s", sf_strerror(p->sf));
	double promised, there;
	if (wav_cut_off(&p->src, &p->info, &promised, &there))
		die_input(p->name, 0, "the WAV is cut off: its header promises %.3f s, the file holds %.3f s", promised, there);
	p->ended = true;
	if (!p->soxr)
		return;
	for (;;) {
		GROW(p->out, p->out_cap, p->out_n + STREAM_BLOCK);
		size_t done = 0;
		soxr_error_t err = soxr_process(p->soxr, NULL, 0, NULL, p->out + p->out_n, p->out_cap - p->out_n, &done);
		if (err)
			die("cannot resample %d Hz to %d Hz: %s", s->source_rate, s->rate, err);
		if (!done)
			break;
		p->out_n += done;
	}
	size_t want = (size_t)llround((double)p->read_frames * p->ratio), have = p->given + p->out_n - p->out_pos;
	if (have > want)
		p->out_n -= have - want < p->out_n - p->out_pos ? have - want : p->out_n - p->out_pos;
	else if (have < want) {
		GROW(p->out, p->out_cap, p->out_n + (want - have));
		memset(p->out + p->out_n, 0, sizeof(float) * (want - have));
		p->out_n += want - have;
	}
}

/* The next block of the file: its channels averaged, checked, converted
 * into p->out (which is empty). */
static void stream_fill(struct audio_stream *s)
{
	struct audio_source *p = s->source;
	const int channels = p->info.channels;
	p->out_n = p->out_pos = 0;
	sf_count_t got = sf_readf_float(p->sf, p->frames, STREAM_BLOCK);
	if (got <= 0) {
		stream_end(s);
		return;
	}
	if ((size_t)got > AUDIO_FRAMES_MAX - p->read_frames)
		die_input(p->name, 0, "more than %zu frames (%.1f hours at %d Hz): too long a take", AUDIO_FRAMES_MAX,
		          (double)AUDIO_FRAMES_MAX / s->source_rate / 3600, s->source_rate);
	for (sf_count_t i = 0; i < got; i++) {
		double sum = 0;
		for (int c = 0; c < channels; c++)
			sum += p->frames[i * channels + c];
		float v = (float)(sum / channels);
		if (!isfinite(v))
			die_input(p->name, 0, "sample %zu is not a finite number (NaN or Inf)", p->read_frames + (size_t)i);
		if (!(fabsf(v) <= AUDIO_SAMPLE_MAX))
			die_input(p->name, 0, "sample %zu is %g, beyond +-%g (%.0f dB over full scale)", p->read_frames + (size_t)i,
			          v, AUDIO_SAMPLE_MAX, 20 * log10(AUDIO_SAMPLE_MAX));
		p->mono[i] = v;
	}
	p->read_frames += (size_t)got;
	if (!p->soxr) {
		GROW(p->out, p->out_cap, (size_t)got);
		memcpy(p->out, p->mono, sizeof(float) * (size_t)got);
		p->out_n = (size_t)got;
		return;
	}
	for (size_t fed = 0; fed < (size_t)got;) {
		GROW(p->out, p->out_cap, p->out_n + (size_t)ceil(STREAM_BLOCK * p->ratio) + 64);
		size_t used = 0, done = 0;
		soxr_error_t err = soxr_process(p->soxr, p->mono + fed, (size_t)got - fed, &used, p->out + p->out_n,
		                                p->out_cap - p->out_n, &done);
		if (err)
			die("cannot resample %d Hz to %d Hz: %s", s->source_rate, s->rate, err);
		fed += used;
		p->out_n += done;
	}
}

size_t audio_stream_read(struct audio_stream *s, float *buf, size_t max)
{
	struct audio_source *p = s->source;
	double t0 = cpu_seconds();
	size_t n = 0;
	while (n < max) {
		if (p->out_pos == p->out_n) {
			if (p->ended)
				break;
			stream_fill(s);
			continue;
		}
		size_t k = p->out_n - p->out_pos < max - n ? p->out_n - p->out_pos : max - n;
		memcpy(buf + n, p->out + p->out_pos, sizeof(float) * k);
		p->out_pos += k;
		p->given += k;
		n += k;
	}
	s->read_seconds += cpu_seconds() - t0;
	return n;
}

void audio_stream_rewind(struct audio_stream *s, int rate)
{
	struct audio_source *p = s->source;
	if (rate > 0)
		s->rate = rate;
	p->ratio = (double)s->rate / s->source_rate;
	s->expected = (size_t)ceil((double)p->header_frames * p->ratio);
	if (sf_seek(p->sf, 0, SEEK_SET) != 0)
		die_input(p->name, 0, "cannot read the audio again: %s", sf_strerror(p->sf));
	p->read_frames = p->given = p->out_n = p->out_pos = 0;
	p->ended = false;
	stream_start_converter(s);
}

void audio_stream_close(struct audio_stream *s)
{
	struct audio_source *p = s->source;
	if (!p)
		return;
	sf_close(p->sf);
	if (p->src.fd >= 0)
		close(p->src.fd);
	if (p->soxr)
		soxr_delete(p->soxr);
	free(p->mem.data);
	free(p->frames);
	free(p->mono);
	free(p->out);
	free(p);
	memset(s, 0, sizeof *s);
}

void audio_stream_read_all(struct audio_stream *s, struct audio *a)
{
	memset(a, 0, sizeof *a);
	size_t cap = 0;
	/* the whole length at once when the file says it: growing a large
	 * buffer by doubling moves it, and on some machines every page moved
	 * costs a fault again at its next touch (61 ms for 10 minutes) */
	if (s->expected)
		GROW(a->samples, cap, s->expected + 1);
	for (;;) {
		GROW(a->samples, cap, a->count + 1);
		size_t got = audio_stream_read(s, a->samples + a->count, cap - a->count);
		if (!got)
			break;
		a->count += got;
	}
	a->rate = s->rate;
	a->source_rate = s->source_rate;
	a->source_channels = s->source_channels;
}

void audio_read(struct audio *a, const char *path, int rate)
{
	struct audio_stream s;
	audio_stream_open(&s, path, rate);
	audio_stream_read_all(&s, a);
	audio_stream_close(&s);
}

/* The WAV being written (struct audio_writer's private part): built by
 * libsndfile in a spool file, which needs no memory of its own. */
struct audio_sink {
	SNDFILE *sf;
	int fd;
	char *path;
};

void audio_writer_open(struct audio_writer *w, const char *path, int rate, bool float_samples)
{
	struct audio_sink *k = xcalloc(1, sizeof *k);
	w->sink = k;
	k->fd = spool_open();
	k->path = xstrdup(path ? path : "-");
	SF_INFO info = { .samplerate = rate, .channels = 1,
	                 .format = SF_FORMAT_WAV | (float_samples ? SF_FORMAT_FLOAT : SF_FORMAT_PCM_16) };
	k->sf = sf_open_fd(k->fd, SFM_WRITE, &info, SF_FALSE);
	if (!k->sf)
		die("cannot create a WAV stream: %s", sf_strerror(NULL));
	/* integer samples: clip rather than wrap (libsndfile scales floats in [-1,1]) */
	if (!float_samples)
		sf_command(k->sf, SFC_SET_CLIPPING, NULL, SF_TRUE);
}

void audio_writer_write(struct audio_writer *w, const float *samples, size_t n)
{
	struct audio_sink *k = w->sink;
	if (n && sf_writef_float(k->sf, samples, (sf_count_t)n) != (sf_count_t)n)
		die("cannot build the WAV stream: %s", sf_strerror(k->sf));
}

void audio_writer_commit(struct audio_writer *w)
{
	struct audio_sink *k = w->sink;
	int err = sf_error(k->sf);
	if (err || sf_close(k->sf) != 0)
		die("cannot build the WAV stream: %s", sf_error_number(err));
	write_spool_atomic(k->path, k->fd);
	close(k->fd);
	free(k->path);
	free(k);
	w->sink = NULL;
}

/* a as a WAV of 16-bit or float samples, atomically */
static void write_wav(const struct audio *a, const char *path, bool float_samples)
{
	struct audio_writer w;
	audio_writer_open(&w, path, a->rate, float_samples);
	audio_writer_write(&w, a->samples, a->count);
	audio_writer_commit(&w);
}

void audio_write_wav(const struct audio *a, const char *path) { write_wav(a, path, false); }

void audio_write_wav_float(const struct audio *a, const char *path) { write_wav(a, path, true); }

void audio_free(struct audio *a)
{
	free(a->samples);
	memset(a, 0, sizeof *a);
}

double audio_duration(const struct audio *a)
{
	return a->rate ? (double)a->count / a->rate : 0;
}

double audio_rms(const struct audio *a, double from, double to)
{
	if (from < 0)
		from = 0;
	size_t i0 = (size_t)(from * a->rate), i1 = (size_t)(to * a->rate);
	if (i1 > a->count)
		i1 = a->count;
	if (i0 >= i1)
		return 0;
	double sum = 0;
	for (size_t i = i0; i < i1; i++)
		sum += (double)a->samples[i] * a->samples[i];
	return sqrt(sum / (double)(i1 - i0));
}
