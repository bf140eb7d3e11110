// player.js - plays iface-boothd's video while it is being rendered: the
// answer's body (fragmented MP4, one fragment a frame) is appended to a
// Media Source Extensions buffer as it arrives, so the <video> starts with
// the first frames instead of waiting for the last.  Shared by the booth
// (booth.js) and the tuning page (tune.js).
'use strict';

// The codecs of iface-boothd's stream (H.264 from x264 with AAC sound);
// the browser takes the exact profile from the stream itself.
const STREAM_TYPE = 'video/mp4; codecs="avc1.42E01F, mp4a.40.2"';

class StreamPlayer {
	constructor(video) {
		this.video = video;
		this.url = null;
		this.firstFrameAt = null;   // performance.now() of the first frame shown moving
		this.marks = {};            // performance.now() of each step of the last play()
	}

	static supported() {
		return typeof MediaSource !== 'undefined' && MediaSource.isTypeSupported(STREAM_TYPE);
	}

	// Play response (a fetch Response whose body is the video) as it
	// comes; seconds: the take's length (the X-Take-Seconds header).
	// Resolves when the whole video is in the buffer; onFirstFrame(t) is
	// called when the first frame after the start is shown (the mouth can
	// move from then on).
	async play(response, seconds, onFirstFrame) {
		const video = this.video;
		this.stop();
		const marks = this.marks = { answer: performance.now() };
		// the part of the wait spent in the server (X-Server-Ms)
		this.serverMs = Number(response.headers.get('X-Server-Ms')) || null;
		video.addEventListener('playing', () => { marks.playing = performance.now(); }, { once: true });
		const source = new MediaSource();
		this.url = URL.createObjectURL(source);
		video.src = this.url;
		await new Promise((resolve) => source.addEventListener('sourceopen', resolve, { once: true }));
		// an open end while it comes: the browser treats the stream as live
		// and starts with the first frames instead of buffering several;
		// endOfStream() gives the real duration at the end
		source.duration = Infinity;
		const buffer = source.addSourceBuffer(STREAM_TYPE);
		const pending = [];
		let done = false, started = false, failed = null;
		const settled = new Promise((resolve, reject) => {
			const next = () => {
				if (failed) return reject(failed);
				if (buffer.updating) return;
				if (pending.length) {
					try { buffer.appendBuffer(pending.shift()); } catch (e) { failed = e; reject(e); }
					return;
				}
				if (done) {
					if (source.readyState === 'open') source.endOfStream();
					resolve();
				}
			};
			buffer.addEventListener('updateend', () => {
				if (!started && buffer.buffered.length) {
					started = true;
					marks.firstAppended = performance.now();
					this.watchFirstFrame(onFirstFrame);
					video.play().catch(() => {});
				}
				next();
			});
			buffer.addEventListener('error', () => { failed = new Error('the video could not be decoded'); next(); });
			this.kick = next;
		});
		const reader = response.body.getReader();
		for (;;) {
			const { value, done: end } = await reader.read();
			if (end) break;
			if (!marks.firstBytes) marks.firstBytes = performance.now();
			pending.push(value);
			this.kick();
		}
		done = true;
		this.kick();
		return settled;
	}

	// The first animation frame at which the video plays past its start:
	// from then on the picture moves.  (Polled each frame: a video frame
	// callback is not called in every browser, headless ones included.)
	watchFirstFrame(onFirstFrame) {
		const video = this.video;
		this.firstFrameAt = null;
		const look = (now) => {
			if (!video.paused && video.currentTime > 0) {
				this.firstFrameAt = now;
				this.marks.moving = now;
				if (onFirstFrame) onFirstFrame(now);
			} else if (this.url)
				requestAnimationFrame(look);
		};
		requestAnimationFrame(look);
	}

	replay() {
		this.video.currentTime = 0;
		return this.video.play();
	}

	stop() {
		this.video.pause();
		if (this.url) {
			this.video.removeAttribute('src');
			this.video.load();
			URL.revokeObjectURL(this.url);
			this.url = null;
		}
	}
}

// An error answer of iface-boothd: {"error": CODE, "message": "..."}.
async function boothError(response) {
	try {
		const j = await response.json();
		return { code: j.error || 'failed', message: j.message || response.statusText };
	} catch (e) {
		return { code: 'failed', message: `${response.status} ${response.statusText}` };
	}
}
