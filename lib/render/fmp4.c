/* fmp4.c - fragmented MP4 through FFmpeg's libavcodec and libavformat, a
 * fragment per frame (fmp4.h). */
#include "render/fmp4.h"

#include <errno.h>
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/channel_layout.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "render/encoder.h"
#include "render/video.h"
#include "util/die.h"

/* The stream as Media Source Extensions take it: the moov up front (as
 * soon as the first fragment goes, so that it carries the sound's edit
 * list), fragments cut when we say (frag_custom: one per frame), each
 * fragment's times from its own start. */
#define STREAM_MOVFLAGS "empty_moov+delay_moov+default_base_moof+frag_custom"

struct output {
	AVFormatContext *ctx;
	bool ok;                 /* writing works (the reader is there) */
};

struct fmp4 {
	struct fmp4_options o;
	AVCodecContext *video, *sound;
	AVFrame *frame;
	AVPacket *pkt;
	unsigned char *yuv;
	long n;                  /* frames so far */
	struct output stream, keep;
	char *keep_tmp;
	const float *samples;       /* the sound (the caller's), encoded as the frames need it */
	size_t count, fed;          /* samples, and how many went to the encoder */
	AVFrame *sound_frame;
	AVPacket *sound_pkt;        /* the sound's own: a video packet may be waiting in pkt */
	bool sound_done;            /* the encoder has been flushed */
};

static void check(int err, const char *what)
{
	if (err < 0) {
		char buf[AV_ERROR_MAX_STRING_SIZE];
		av_strerror(err, buf, sizeof buf);
		die("%s: %s", what, buf);
	}
}

static int write_fd(void *opaque, uint8_t *buf, int size)
{
	struct fmp4 *f = opaque;
	for (int done = 0; done < size;) {
		ssize_t w = write(f->o.out_fd, buf + done, (size_t)(size - done));
		if (w < 0 && errno == EINTR)
			continue;
		if (w <= 0)
			return AVERROR(errno ? errno : EPIPE);
		done += (int)w;
	}
	return size;
}

static AVFormatContext *new_mp4(const char *name)
{
	AVFormatContext *ctx = NULL;
	check(avformat_alloc_output_context2(&ctx, NULL, "mp4", name), "cannot make an MP4 muxer");
	return ctx;
}

static void add_stream(AVFormatContext *ctx, const AVCodecContext *enc)
{
	AVStream *st = avformat_new_stream(ctx, NULL);
	if (!st)
		die("cannot add a stream to the MP4 muxer");
	check(avcodec_parameters_from_context(st->codecpar, enc), "cannot set up the MP4 stream");
	st->time_base = enc->time_base;
}

struct fmp4 *fmp4_open(const struct fmp4_options *o)
{
	struct fmp4 *f = xcalloc(1, sizeof *f);
	f->o = *o;
	av_log_set_level(AV_LOG_ERROR);
	const AVCodec *x264 = avcodec_find_encoder_by_name("libx264");
	if (!x264)
		die("FFmpeg's libavcodec has no libx264 encoder (install libavcodec with x264)");
	f->video = avcodec_alloc_context3(x264);
	f->video->width = o->width;
	f->video->height = o->height;
	f->video->time_base = (AVRational){ 1, o->fps };
	f->video->framerate = (AVRational){ o->fps, 1 };
	f->video->pix_fmt = AV_PIX_FMT_YUV420P;
	f->video->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;   /* MP4: the avcC in the moov */
	AVDictionary *opt = NULL;
	av_dict_set(&opt, "preset", ENCODER_DEFAULT_PRESET, 0);
	av_dict_set(&opt, "tune", ENCODER_FAST_TUNE, 0);
	av_dict_set(&opt, "crf", ENCODER_CRF, 0);
	check(avcodec_open2(f->video, x264, &opt), "cannot open the H.264 encoder");
	av_dict_free(&opt);
	f->frame = av_frame_alloc();
	f->pkt = av_packet_alloc();
	if (!f->frame || !f->pkt)
		die("out of memory");
	size_t cw = (size_t)(o->width + 1) / 2, ch = (size_t)(o->height + 1) / 2;
	f->yuv = xmalloc((size_t)o->width * o->height + 2 * cw * ch);
	f->frame->format = AV_PIX_FMT_YUV420P;
	f->frame->width = o->width;
	f->frame->height = o->height;
	av_image_fill_arrays(f->frame->data, f->frame->linesize, f->yuv, AV_PIX_FMT_YUV420P, o->width, o->height, 1);

	f->stream.ctx = new_mp4(NULL);
	unsigned char *buf = av_malloc(1 << 16);
	f->stream.ctx->pb = avio_alloc_context(buf, 1 << 16, 1, f, NULL, write_fd, NULL);
	if (!buf || !f->stream.ctx->pb)
		die("out of memory");
	f->stream.ctx->flags |= AVFMT_FLAG_CUSTOM_IO | AVFMT_FLAG_FLUSH_PACKETS;
	f->stream.ok = true;
	add_stream(f->stream.ctx, f->video);
	if (o->keep) {
		size_t len = strlen(o->keep) + 32;
		f->keep_tmp = xmalloc(len);
		snprintf(f->keep_tmp, len, "%s.tmp.%ld", o->keep, (long)getpid());
		f->keep.ctx = new_mp4(f->keep_tmp);
		check(avio_open(&f->keep.ctx->pb, f->keep_tmp, AVIO_FLAG_WRITE), o->keep);
		f->keep.ok = true;
		add_stream(f->keep.ctx, f->video);
	}
	return f;
}

int fmp4_sound_rate(int rate)
{
	static const int aac[] = { 96000, 88200, 64000, 48000, 44100, 32000, 24000, 22050, 16000, 12000, 11025, 8000 };
	for (size_t i = 0; i < sizeof aac / sizeof aac[0]; i++)
		if (rate == aac[i])
			return rate;
	return 48000;
}

static bool alive(const struct fmp4 *f)
{
	return f->stream.ok || f->keep.ok;
}

/* pkt (in the encoder's time base) to one output; a failure ends it */
static void put(struct output *out, const AVCodecContext *enc, int index, const AVPacket *pkt, bool flush)
{
	if (!out->ok)
		return;
	AVPacket *p = av_packet_clone(pkt);
	if (!p)
		die("out of memory");
	p->stream_index = index;
	av_packet_rescale_ts(p, enc->time_base, out->ctx->streams[index]->time_base);
	int err = av_write_frame(out->ctx, p);
	av_packet_free(&p);
	if (err >= 0 && flush)
		err = av_write_frame(out->ctx, NULL);   /* frag_custom: the fragment goes now */
	if (err >= 0 && out->ctx->pb)
		avio_flush(out->ctx->pb);
	if (err < 0 || (out->ctx->pb && out->ctx->pb->error < 0))
		out->ok = false;
}

static void send_sound(struct fmp4 *f, AVPacket *pkt)
{
	put(&f->stream, f->sound, 1, pkt, false);
	put(&f->keep, f->sound, 1, pkt, false);
	av_packet_unref(pkt);
}

static void drain(AVCodecContext *enc, AVPacket *pkt, void (*take)(struct fmp4 *, AVPacket *), struct fmp4 *f)
{
	for (;;) {
		int err = avcodec_receive_packet(enc, pkt);
		if (err == AVERROR(EAGAIN) || err == AVERROR_EOF)
			return;
		check(err, "cannot encode");
		take(f, pkt);
	}
}

/* Encode and send the sound up to t seconds (t < 0: all of it): a frame
 * goes with the sound that plays until its end, encoded as it is needed
 * (the first frame does not wait for the whole take's sound). */
static void send_sound_until(struct fmp4 *f, double t)
{
	size_t until = t < 0 ? f->count : (size_t)(t * f->sound->sample_rate);
	if (until > f->count)
		until = f->count;
	int size = f->sound->frame_size;
	AVFrame *a = f->sound_frame;
	while (f->fed < until) {
		size_t n = f->count - f->fed < (size_t)size ? f->count - f->fed : (size_t)size;
		a->format = AV_SAMPLE_FMT_FLTP;
		a->sample_rate = f->sound->sample_rate;
		av_channel_layout_default(&a->ch_layout, 1);
		a->nb_samples = (int)n;
		check(av_frame_get_buffer(a, 0), "out of memory");
		memcpy(a->data[0], f->samples + f->fed, n * sizeof(float));
		a->pts = (int64_t)f->fed;
		check(avcodec_send_frame(f->sound, a), "cannot encode the sound");
		av_frame_unref(a);
		f->fed += n;
		drain(f->sound, f->sound_pkt, send_sound, f);
	}
	if (f->fed == f->count && t < 0 && !f->sound_done) {
		check(avcodec_send_frame(f->sound, NULL), "cannot encode the sound");
		drain(f->sound, f->sound_pkt, send_sound, f);
		f->sound_done = true;
	}
}

bool fmp4_sound(struct fmp4 *f, const float *samples, size_t count, int rate)
{
	const AVCodec *aac = avcodec_find_encoder(AV_CODEC_ID_AAC);
	if (!aac)
		die("FFmpeg's libavcodec has no AAC encoder");
	f->sound = avcodec_alloc_context3(aac);
	f->sound->sample_fmt = AV_SAMPLE_FMT_FLTP;
	f->sound->sample_rate = rate;
	av_channel_layout_default(&f->sound->ch_layout, 1);
	/* iFACe's bit rate, or AAC's most at a low rate (6144 bits a frame of 1024) */
	f->sound->bit_rate = strtol(ENCODER_AAC_BITRATE, NULL, 10) * 1000;
	if (f->sound->bit_rate > 6 * (int64_t)rate)
		f->sound->bit_rate = 6 * (int64_t)rate;
	f->sound->time_base = (AVRational){ 1, rate };
	f->sound->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
	check(avcodec_open2(f->sound, aac, NULL), "cannot open the AAC encoder");
	f->sound_frame = av_frame_alloc();
	f->sound_pkt = av_packet_alloc();
	if (!f->sound_frame || !f->sound_pkt)
		die("out of memory");
	f->samples = samples;
	f->count = count;

	add_stream(f->stream.ctx, f->sound);
	AVDictionary *opt = NULL;
	av_dict_set(&opt, "movflags", STREAM_MOVFLAGS, 0);
	if (avformat_write_header(f->stream.ctx, &opt) < 0)
		f->stream.ok = false;
	av_dict_free(&opt);
	if (f->keep.ctx) {
		add_stream(f->keep.ctx, f->sound);
		av_dict_set(&opt, "movflags", "+faststart", 0);
		if (avformat_write_header(f->keep.ctx, &opt) < 0)
			f->keep.ok = false;
		av_dict_free(&opt);
	}
	return alive(f);
}

static void send_video(struct fmp4 *f, AVPacket *pkt)
{
	pkt->duration = 1;   /* a frame, in the encoder's 1/fps */
	/* the sound up to the end of this frame first: the player has both */
	send_sound_until(f, (double)(pkt->pts + 1) / f->o.fps);
	put(&f->stream, f->video, 0, pkt, true);
	put(&f->keep, f->video, 0, pkt, false);
}

bool fmp4_frame(struct fmp4 *f, const unsigned char *rgba)
{
	video_rgba_to_yuv420(rgba, f->o.width, f->o.height, f->yuv);
	f->frame->pts = f->n++;
	check(avcodec_send_frame(f->video, f->frame), "cannot encode a frame");
	drain(f->video, f->pkt, send_video, f);
	av_packet_unref(f->pkt);
	return alive(f);
}

bool fmp4_close(struct fmp4 *f)
{
	check(avcodec_send_frame(f->video, NULL), "cannot encode a frame");
	drain(f->video, f->pkt, send_video, f);
	send_sound_until(f, -1);
	bool ok;
	if (f->stream.ok) {
		av_write_frame(f->stream.ctx, NULL);
		if (av_write_trailer(f->stream.ctx) < 0)
			f->stream.ok = false;
		avio_flush(f->stream.ctx->pb);
		if (f->stream.ctx->pb->error < 0)
			f->stream.ok = false;
	}
	ok = f->stream.ok;
	if (f->keep.ctx) {
		if (f->keep.ok && av_write_trailer(f->keep.ctx) < 0)
			f->keep.ok = false;
		if (avio_closep(&f->keep.ctx->pb) < 0)
			f->keep.ok = false;
		if (f->keep.ok && rename(f->keep_tmp, f->o.keep) != 0)
			f->keep.ok = false;
		if (!f->keep.ok)
			unlink(f->keep_tmp);
		ok = f->keep.ok;
		avformat_free_context(f->keep.ctx);
	}
	av_freep(&f->stream.ctx->pb->buffer);
	avio_context_free(&f->stream.ctx->pb);
	avformat_free_context(f->stream.ctx);
	av_frame_free(&f->sound_frame);
	av_packet_free(&f->sound_pkt);
	avcodec_free_context(&f->video);
	avcodec_free_context(&f->sound);
	av_frame_free(&f->frame);
	av_packet_free(&f->pkt);
	free(f->yuv);
	free(f->keep_tmp);
	free(f);
	return ok;
}
