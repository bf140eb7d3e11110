// wav.js - a 16-bit PCM WAV (mono) from blocks of float samples: what
// iface-boothd takes.  Shared by the booth (its microphone) and the tuning
// page (a file the animator picks, decoded by the browser).
'use strict';

function encodeWav(chunks, rate) {
	const n = chunks.reduce((s, c) => s + c.length, 0);
	const out = new DataView(new ArrayBuffer(44 + 2 * n));
	const text = (at, s) => { for (let i = 0; i < s.length; i++) out.setUint8(at + i, s.charCodeAt(i)); };
	text(0, 'RIFF'); out.setUint32(4, 36 + 2 * n, true); text(8, 'WAVE');
	text(12, 'fmt '); out.setUint32(16, 16, true); out.setUint16(20, 1, true); out.setUint16(22, 1, true);
	out.setUint32(24, rate, true); out.setUint32(28, 2 * rate, true); out.setUint16(32, 2, true); out.setUint16(34, 16, true);
	text(36, 'data'); out.setUint32(40, 2 * n, true);
	let at = 44;
	for (const c of chunks)
		for (let i = 0; i < c.length; i++, at += 2)
			out.setInt16(at, Math.max(-32768, Math.min(32767, Math.round(c[i] * 32767))), true);
	return { body: out.buffer, seconds: n / rate };
}
