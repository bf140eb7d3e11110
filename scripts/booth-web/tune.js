// tune.js - the animator's page (paper §7: tuning Cut/Power/Decay per
// character while watching the renderer): pick a take, move a slider, and
// on its release the take is stylized and rendered again (the alignment is
// kept) while the key curves are drawn again as iface-plot draws them;
// "Save" writes the values into the character's character.conf.  The
// sliders are made from the parameters the server's /api/config lists.
'use strict';

const $ = (id) => document.getElementById(id);
const tune = { config: null, player: null, controller: null, values: {}, generation: 0 };
// For the browser test: what the last render did.
window.tuneStats = { renders: 0, releaseToFirstFrameMs: null, plotMs: null, takeSeconds: null, videoSeconds: null, lastError: null, saved: null };

function status(text, error) {
	$('status').textContent = text || '';
	$('status').className = error ? 'error' : '';
	if (error) window.tuneStats.lastError = text;
}

function character() { return tune.config.characters[Number($('character').value) || 0]; }

// The character's value of each parameter (else the paper's) onto the sliders.
function loadValues() {
	const ch = character();
	for (const p of tune.config.settings) {
		const v = ch.settings[p.name] ?? p.default;
		tune.values[p.name] = v;
		$(`param-${p.name}`).value = v;
		$(`value-${p.name}`).textContent = `${v}${p.unit}`;
	}
}

function makeSliders() {
	const box = $('params');
	box.textContent = '';
	for (const p of tune.config.settings) {
		const div = document.createElement('div');
		div.className = 'param';
		const label = document.createElement('label');
		label.htmlFor = `param-${p.name}`;
		const name = document.createElement('span');
		name.textContent = p.title;
		const value = document.createElement('span');
		value.id = `value-${p.name}`;
		label.append(name, value);
		const input = document.createElement('input');
		input.type = 'range';
		input.id = `param-${p.name}`;
		input.min = p.min;
		input.max = p.slider_max;
		input.step = 1;
		input.addEventListener('input', () => { value.textContent = `${input.value}${p.unit}`; });
		input.addEventListener('change', () => { tune.values[p.name] = Number(input.value); render(); });
		const help = document.createElement('div');
		help.className = 'help';
		help.textContent = p.saved ? p.help : `${p.help} (not kept by Save: ${p.program} reads it from its command line only)`;
		div.append(label, input, help);
		box.append(div);
	}
}

function query() {
	const take = $('take').value;
	const parts = [`take=${encodeURIComponent(take)}`, `character=${$('character').value}`];
	for (const [k, v] of Object.entries(tune.values)) parts.push(`${k}=${v}`);
	return parts.join('&');
}

// The plot and the video for the current take and values; a render still
// going is stopped first.
async function render() {
	if (!$('take').value) return;
	const stats = window.tuneStats;
	const released = performance.now();
	const generation = ++tune.generation;
	if (tune.controller) tune.controller.abort();
	const controller = tune.controller = new AbortController();
	stats.releaseToFirstFrameMs = null;
	stats.lastError = null;
	status('描き直しています…');
	const q = query();
	const plot = $('plot');
	plot.onload = () => { if (generation === tune.generation) stats.plotMs = performance.now() - released; };
	plot.src = `api/tune/plot?${q}`;
	let response;
	try {
		response = await fetch(`api/tune/render?${q}`, { method: 'POST', signal: controller.signal });
	} catch (e) {
		if (e.name !== 'AbortError') status(`サーバーにつながりません: ${e.message}`, true);
		return;
	}
	if (!response.ok) {
		const err = await boothError(response);
		if (generation === tune.generation) status(`${err.code}: ${err.message}`, true);
		return;
	}
	const seconds = parseFloat(response.headers.get('X-Take-Seconds'));
	stats.takeSeconds = seconds;
	try {
		await tune.player.play(response, seconds, (shownAt) => {
			if (generation !== tune.generation) return;
			stats.releaseToFirstFrameMs = shownAt - released;
			status(`描き直し: ${Math.round(stats.releaseToFirstFrameMs)} ms で再生開始`);
		});
	} catch (e) {
		if (e.name !== 'AbortError' && generation === tune.generation) status(e.message, true);
		return;
	}
	if (generation !== tune.generation) return;
	stats.renders++;
	stats.videoSeconds = tune.player.video.duration;
}

async function loadTakes(select) {
	const takes = await (await fetch('api/takes')).json();
	const box = $('take');
	box.textContent = '';
	for (const t of takes) {
		const o = document.createElement('option');
		o.value = t.id;
		o.textContent = `${t.id}  ${t.character}  ${t.line}`;
		o.dataset.character = t.character;
		box.append(o);
	}
	if (select) box.value = select;
	if (!takes.length) status('テイクがありません: ブースで録音するか、WAV をアップロードしてください');
	pickCharacterOfTake();
}

function pickCharacterOfTake() {
	const o = $('take').selectedOptions[0];
	if (!o) return;
	const i = tune.config.characters.findIndex((c) => c.name === o.dataset.character);
	if (i >= 0) $('character').value = i;
	loadValues();
}

async function upload() {
	const file = $('file').files[0], text = $('text').value.trim();
	if (!file || !text) return status('WAV ファイルと台詞の両方を入れてください', true);
	status('アップロードして合わせています…');
	let take;
	try {   // any audio the browser decodes, as the 16-bit WAV the server takes
		const ctx = new OfflineAudioContext(1, 1, 48000);
		const audio = await ctx.decodeAudioData(await file.arrayBuffer());
		const mono = new Float32Array(audio.length);
		for (let c = 0; c < audio.numberOfChannels; c++) {
			const d = audio.getChannelData(c);
			for (let i = 0; i < d.length; i++) mono[i] += d[i] / audio.numberOfChannels;
		}
		take = encodeWav([mono], audio.sampleRate);
	} catch (e) {
		return status(`音声を読めません: ${e.message}`, true);
	}
	const r = await fetch(`api/tune/upload?character=${$('character').value}&text=${encodeURIComponent(text)}`,
		{ method: 'POST', body: take.body, headers: { 'Content-Type': 'audio/wav' } });
	if (!r.ok) {
		const err = await boothError(r);
		return status(`${err.code}: ${err.message}`, true);
	}
	const { id } = await r.json();
	await loadTakes(id);
	render();
}

async function save() {
	const parts = [`character=${$('character').value}`];
	for (const [k, v] of Object.entries(tune.values)) parts.push(`${k}=${v}`);
	const r = await fetch(`api/tune/save?${parts.join('&')}`, { method: 'POST' });
	if (!r.ok) {
		const err = await boothError(r);
		return status(`${err.code}: ${err.message}`, true);
	}
	const j = await r.json();
	window.tuneStats.saved = j.saved;
	status(`保存しました: ${j.saved}（前のものは ${j.backup}）`);
	tune.config = await (await fetch('api/config')).json();
}

async function init() {
	tune.player = new StreamPlayer($('video'));
	tune.config = await (await fetch('api/config')).json();
	for (const c of tune.config.characters) {
		const o = document.createElement('option');
		o.value = c.id;
		o.textContent = c.name;
		$('character').append(o);
	}
	makeSliders();
	$('take').addEventListener('change', () => { pickCharacterOfTake(); render(); });
	$('character').addEventListener('change', () => { loadValues(); render(); });
	$('refresh').addEventListener('click', () => loadTakes($('take').value));
	$('upload').addEventListener('click', upload);
	$('save').addEventListener('click', save);
	$('reset').addEventListener('click', () => { loadValues(); render(); });
	await loadTakes();
	render();
}

init().catch((e) => status(e.message, true));
