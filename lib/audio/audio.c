/* audio.c - audio input through libsndfile + libsoxr, WAV output (audio.h). */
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

#include "util/die.h"
#include "util/output.h"

/* A growable memory file for libsndfile's virtual I/O: lets us read audio
 * from a pipe (libsndfile needs to seek) and build a WAV before writing it. */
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

static sf_count_t mem_write(const void *ptr, sf_count_t count, void *u)
{
	struct memfile *m = u;
	size_t end = m->pos + (size_t)count;
	GROW(m->data, m->cap, end);
	if (m->pos > m->size)
		memset(m->data + m->size, 0, m->pos - m->size);
	memcpy(m->data + m->pos, ptr, (size_t)count);
	m->pos = end;
	if (end > m->size)
		m->size = end;
	return count;
}

static sf_count_t mem_tell(void *u) { return (sf_count_t)((struct memfile *)u)->pos; }

static SF_VIRTUAL_IO mem_io = { mem_len, mem_seek, mem_read, mem_write, mem_tell };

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

void audio_read(struct audio *a, const char *path, int rate)
{
	memset(a, 0, sizeof *a);
	SF_INFO info = { 0 };
	SNDFILE *sf;
	struct memfile mem = { 0 };
	struct source src = { -1, NULL, 0 };
	const char *name = path;
	if (!path || !strcmp(path, "-")) {
		name = "stdin";
		slurp_stdin(&mem);
		if (!mem.size)
			die_input(name, 0, "empty input: no audio");
		src.mem = &mem;
		src.size = mem.size;
		sf = sf_open_virtual(&mem_io, SFM_READ, &info, &mem);
	} else {
		src.fd = open(path, O_RDONLY);
		struct stat st;
		if (src.fd < 0)
			die_input(path, 0, "cannot open: %s", strerror(errno));
		if (fstat(src.fd, &st) == 0 && S_ISREG(st.st_mode))
			src.size = (size_t)st.st_size;
		sf = sf_open(path, SFM_READ, &info);
	}
	if (!sf)
		die_input(name, 0, "cannot read audio: %s", sf_strerror(NULL));
	if (info.channels < 1 || info.samplerate < 1)
		die_input(name, 0, "audio declares %d channels at %d Hz", info.channels, info.samplerate);
	if (info.samplerate < AUDIO_RATE_MIN || info.samplerate > AUDIO_RATE_MAX)
		die_input(name, 0, "a sample rate of %d Hz (iFACe reads %d to %d Hz)", info.samplerate, AUDIO_RATE_MIN,
		          AUDIO_RATE_MAX);
	sf_command(sf, SFC_SET_NORM_FLOAT, NULL, SF_TRUE);

	size_t frames = 0, cap = 0;
	float *mono = NULL;
	/* the whole length at once when the file says it: growing a large
	 * buffer by doubling moves it, and on some machines every page moved
	 * costs a fault again at its next touch (61 ms for 10 minutes).  But
	 * only as many frames as the file has bytes (where its size is known):
	 * a header can claim anything (a 68-byte FLAC asked for 4 GB). */
	if (info.frames > 0 && src.size > 0)
		GROW(mono, cap, (size_t)(info.frames < (sf_count_t)src.size ? info.frames : (sf_count_t)src.size) + 1);
	float *block = xmalloc(sizeof(float) * 4096 * (size_t)info.channels);
	for (;;) {
		sf_count_t got = sf_readf_float(sf, block, 4096);
		if (got <= 0)
			break;
		if ((size_t)got > AUDIO_FRAMES_MAX - frames)
			die_input(name, 0, "more than %zu frames (%.1f hours at %d Hz): too long a take", AUDIO_FRAMES_MAX,
			          (double)AUDIO_FRAMES_MAX / info.samplerate / 3600, info.samplerate);
		GROW(mono, cap, frames + (size_t)got);
		for (sf_count_t i = 0; i < got; i++) {
			double sum = 0;
			for (int c = 0; c < info.channels; c++)
				sum += block[i * info.channels + c];
			float v = (float)(sum / info.channels);
			if (!isfinite(v))
				die_input(name, 0, "sample %zu is not a finite number (NaN or Inf)", frames + (size_t)i);
			if (!(fabsf(v) <= AUDIO_SAMPLE_MAX))
				die_input(name, 0, "sample %zu is %g, beyond +-%g (%.0f dB over full scale)", frames + (size_t)i, v,
				          AUDIO_SAMPLE_MAX, 20 * log10(AUDIO_SAMPLE_MAX));
			mono[frames + (size_t)i] = v;
		}
		frames += (size_t)got;
	}
	if (sf_error(sf))
		die_input(name, 0, "cannot read audio: %s", sf_strerror(sf));
	double promised, there;
	if (wav_cut_off(&src, &info, &promised, &there))
		die_input(name, 0, "the WAV is cut off: its header promises %.3f s, the file holds %.3f s", promised, there);
	sf_close(sf);
	if (src.fd >= 0)
		close(src.fd);
	free(block);
	free(mem.data);
	a->samples = mono;
	a->count = frames;
	a->rate = a->source_rate = info.samplerate;
	a->source_channels = info.channels;
	if (rate > 0 && rate != a->rate)
		audio_resample(a, rate);
}

void audio_resample(struct audio *a, int rate)
{
	if (rate == a->rate)
		return;
	if (!a->count) {
		a->rate = rate;
		return;
	}
	double ratio = (double)rate / a->rate;
	size_t out_cap = (size_t)ceil(a->count * ratio) + 16;
	float *out = xmalloc(sizeof(float) * out_cap);
	size_t done = 0;
	soxr_io_spec_t io = soxr_io_spec(SOXR_FLOAT32_I, SOXR_FLOAT32_I);
	soxr_quality_spec_t q = soxr_quality_spec(SOXR_HQ, 0);
	soxr_error_t err = soxr_oneshot(a->rate, rate, 1, a->samples, a->count, NULL,
	                                out, out_cap, &done, &io, &q, NULL);
	if (err)
		die("cannot resample %d Hz to %d Hz: %s", a->rate, rate, err);
	/* keep the duration exact: round(count * ratio) samples */
	size_t want = (size_t)llround(a->count * ratio);
	if (done < want)
		memset(out + done, 0, sizeof(float) * (want - done));
	free(a->samples);
	a->samples = out;
	a->count = want;
	a->rate = rate;
}

/* a as a WAV of libsndfile's subformat (SF_FORMAT_PCM_16, _FLOAT), atomically */
static void write_wav(const struct audio *a, const char *path, int subformat)
{
	struct memfile mem = { 0 };
	SF_INFO info = { .samplerate = a->rate, .channels = 1, .format = SF_FORMAT_WAV | subformat };
	SNDFILE *sf = sf_open_virtual(&mem_io, SFM_WRITE, &info, &mem);
	if (!sf)
		die("cannot create a WAV stream: %s", sf_strerror(NULL));
	/* integer samples: clip rather than wrap (libsndfile scales floats in [-1,1]) */
	if (subformat != SF_FORMAT_FLOAT)
		sf_command(sf, SFC_SET_CLIPPING, NULL, SF_TRUE);
	if (a->count && sf_writef_float(sf, a->samples, (sf_count_t)a->count) != (sf_count_t)a->count)
		die("cannot build the WAV stream: %s", sf_strerror(sf));
	sf_close(sf);
	write_file_atomic(path, mem.data, mem.size);
	free(mem.data);
}

void audio_write_wav(const struct audio *a, const char *path) { write_wav(a, path, SF_FORMAT_PCM_16); }

void audio_write_wav_float(const struct audio *a, const char *path) { write_wav(a, path, SF_FORMAT_FLOAT); }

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
