// booth.js - the visitor's booth (paper §2, §5.1, Fig. 2): pick a line,
// record it with the browser's microphone, watch the character say it.
// The take goes to iface-boothd as a 16-bit PCM WAV at the microphone's
// rate; the video comes back while it is rendered (player.js).
'use strict';

const $ = (id) => document.getElementById(id);

// What the page says for each of iface-boothd's error codes (server.h).
const MESSAGES = {
	'no-microphone': 'マイクが見つかりません。係の人を呼んでください。',
	'too-short': '短すぎました。台詞を最後まで言ってから「停止」を押してね。',
	'silent': '声が聞こえませんでした。マイクに向かって話してね。',
	'too-noisy': 'まわりの音が大きくて、声が聞き取れません。マイクに近づいて、もう一度どうぞ。',
	'busy': 'ただいま混み合っています。少し待ってから、もう一度どうぞ。',
	'too-long': '長すぎました。台詞だけを録音してね。',
	'too-big': '長すぎました。台詞だけを録音してね。',
	'bad-take': 'うまく聞き取れませんでした。もう一度どうぞ。',
	'failed': 'うまくいきませんでした。もう一度どうぞ。',
	'offline': 'サーバーにつながりません。係の人を呼んでください。',
};
const EXPRESSIONS = { none: 'なし', joy: '喜び', anger: '怒り', sorrow: '悲しみ', surprise: '驚き' };

const state = {
	config: null,
	line: -1,
	character: 0,
	expression: 'none',
	recording: null,      // { stream, source, node, chunks, rate, started }
	audio: null,          // the AudioContext (made at the first touch)
	player: null,
	stopAt: 0,
};
// For the browser test and for whoever measures: what the last take did.
window.boothStats = { takes: 0, takeSeconds: 0, stopToFirstFrameMs: null, videoSeconds: null, lastError: null };

function say(text, info) {
	const m = $('message');
	m.textContent = text || '';
	m.className = info ? 'info' : '';
}

function fail(code, detail) {
	window.boothStats.lastError = code;
	say(MESSAGES[code] || MESSAGES.failed);
	if (detail) console.warn(`iface-boothd: ${code}: ${detail}`);
}

function takeQuery() {
	return `line=${state.line + 1}&character=${state.character}&expression=${encodeURIComponent(state.expression)}`;
}

// ---- the lines, the expressions, the character ----------------------

function showLines() {
	const list = $('lines');
	list.textContent = '';
	state.config.lines.forEach((text, i) => {
		const li = document.createElement('li');
		const b = document.createElement('button');
		b.id = `line-${i + 1}`;
		b.setAttribute('aria-pressed', 'false');
		const n = document.createElement('span');
		n.className = 'number';
		n.textContent = String(i + 1);
		const t = document.createElement('span');
		t.textContent = text;
		b.append(n, t);
		b.addEventListener('click', () => pickLine(i));
		li.append(b);
		list.append(li);
	});
}

function pickLine(i) {
	if (state.recording) return;
	state.line = i;
	document.querySelectorAll('#lines button').forEach((b, j) => b.setAttribute('aria-pressed', String(j === i)));
	$('record').disabled = false;
	$('retry').disabled = true;
	say(`「${state.config.lines[i]}」を録音してね`, true);
}

function showCharacter() {
	const ch = state.config.characters[state.character];
	$('character-name').textContent = ch.name;
	const box = $('expressions');
	box.textContent = '';
	const names = ['none'].concat(ch.expressions);
	if (!names.includes(state.expression)) state.expression = 'none';
	for (const name of names) {
		const b = document.createElement('button');
		b.className = 'look';
		b.id = `expression-${name}`;
		b.dataset.expression = name;
		b.textContent = EXPRESSIONS[name] || name;
		b.setAttribute('aria-pressed', String(name === state.expression));
		b.addEventListener('click', () => pickExpression(name));
		box.append(b);
	}
}

function pickExpression(name) {
	state.expression = name;
	document.querySelectorAll('#expressions button').forEach((b) => b.setAttribute('aria-pressed', String(b.dataset.expression === name)));
}

function nextCharacter() {
	if (state.recording) return;
	state.character = (state.character + 1) % state.config.characters.length;
	showCharacter();
}

// ---- recording ----------------------------------------------------------

async function startRecording() {
	if (state.line < 0 || state.recording) return;
	say('');
	// the server starts this take's renderers and encoder while we record
	// (its answer read to the end, so that the connection is free again)
	fetch(`api/prepare?${takeQuery()}`, { method: 'POST' }).then((r) => r.text()).catch(() => {});
	let stream;
	try {
		stream = await navigator.mediaDevices.getUserMedia({
			audio: { channelCount: 1, echoCancellation: false, noiseSuppression: false, autoGainControl: false },
		});
	} catch (e) {
		return fail('no-microphone', e.message);
	}
	if (!state.audio) {
		// at the aligner's rate: the browser resamples while the visitor
		// speaks, so the server has nothing to convert once the take ends
		try { state.audio = new AudioContext({ sampleRate: 16000 }); } catch (e) { state.audio = new AudioContext(); }
		await state.audio.audioWorklet.addModule('recorder-worklet.js');
	}
	await state.audio.resume();
	const ctx = state.audio;
	const source = ctx.createMediaStreamSource(stream);
	const node = new AudioWorkletNode(ctx, 'take-recorder');
	const mute = ctx.createGain();
	mute.gain.value = 0;   // pulled through the graph, never heard
	const rec = { stream, source, node, mute, chunks: [], rate: ctx.sampleRate, started: performance.now(), level: 0 };
	node.port.onmessage = (e) => {
		rec.chunks.push(e.data);
		let sum = 0;
		for (let i = 0; i < e.data.length; i++) sum += e.data[i] * e.data[i];
		rec.level = Math.max(rec.level * 0.85, Math.sqrt(sum / Math.max(1, e.data.length)));
	};
	source.connect(node).connect(mute).connect(ctx.destination);
	state.recording = rec;
	$('record').hidden = true;
	$('stop').hidden = false;
	for (const id of ['replay', 'retry']) $(id).disabled = true;
	meter();
}

function meter() {
	const rec = state.recording;
	if (!rec) {
		$('level').style.width = '0';
		$('timer').textContent = '';
		return;
	}
	const db = 20 * Math.log10(Math.max(rec.level, 1e-5));
	$('level').style.width = `${Math.max(0, Math.min(100, (db + 60) / 60 * 100))}%`;
	const seconds = (performance.now() - rec.started) / 1000;
	$('timer').textContent = `${seconds.toFixed(1)} 秒`;
	if (seconds >= state.config.limits.max_seconds - 0.5) return stopRecording();
	requestAnimationFrame(meter);
}

function stopRecording() {
	const rec = state.recording;
	if (!rec) return;
	state.stopAt = performance.now();
	state.recording = null;
	rec.source.disconnect();
	rec.node.disconnect();
	rec.stream.getTracks().forEach((t) => t.stop());
	$('stop').hidden = true;
	$('record').hidden = false;
	meter();
	const take = encodeWav(rec.chunks, rec.rate);
	sendTake(take);
}

// ---- the video -------------------------------------------------------------

async function sendTake(take) {
	const stats = window.boothStats;
	stats.takeSeconds = take.seconds;
	stats.stopToFirstFrameMs = null;
	stats.videoSeconds = null;
	stats.lastError = null;
	$('record').disabled = true;
	say('アニメーションを作っています…', true);
	let response;
	state.sentAt = performance.now();
	try {
		response = await fetch(`api/take?${takeQuery()}`, {
			method: 'POST', body: take.body, headers: { 'Content-Type': 'audio/wav' },
		});
	} catch (e) {
		$('record').disabled = false;
		return fail('offline', e.message);
	}
	if (!response.ok) {
		const err = await boothError(response);
		$('record').disabled = false;
		$('retry').disabled = false;
		return fail(err.code, err.message);
	}
	const seconds = parseFloat(response.headers.get('X-Take-Seconds')) || take.seconds;
	$('screen').classList.add('playing');
	const stopAt = state.stopAt;
	try {
		await state.player.play(response, seconds, (shownAt) => {
			stats.stopToFirstFrameMs = shownAt - stopAt;
			say('');
		});
	} catch (e) {
		$('record').disabled = false;
		return fail('failed', e.message);
	}
	stats.takes++;
	stats.videoSeconds = state.player.video.duration;
	stats.marks = { sent: Math.round(state.sentAt - stopAt), server: state.player.serverMs };
	for (const [k, v] of Object.entries(state.player.marks)) stats.marks[k] = Math.round(v - stopAt);
	$('record').disabled = false;
	$('replay').disabled = false;
	$('retry').disabled = false;
}

async function init() {
	state.player = new StreamPlayer($('video'));
	$('record').addEventListener('click', startRecording);
	$('stop').addEventListener('click', stopRecording);
	$('retry').addEventListener('click', startRecording);
	$('replay').addEventListener('click', () => state.player.replay());
	$('next-character').addEventListener('click', nextCharacter);
	$('video').addEventListener('ended', () => say('「撮り直す」でもう一度、ほかの台詞も選べるよ', true));
	try {
		state.config = await (await fetch('api/config')).json();
	} catch (e) {
		return fail('offline', e.message);
	}
	if (!StreamPlayer.supported()) return fail('failed', 'this browser cannot play H.264 through Media Source Extensions');
	showLines();
	showCharacter();
}

init();
