// tests/boothd/browser.mjs - the booth and the tuning page in a real
// browser: Debian's Chromium driven by puppeteer-core (tests/node), its
// microphone a WAV file (Chromium's fake capture device).
//   node browser.mjs URL TAKE.wav SCREENSHOT.png
// The booth: pick line 3, record, stop; the <video> plays, its duration is
// the take's within 0.1 s, the mouth moves (two frames read from the page
// differ where the mouth is), "joy" changes the face, retry works; prints
// the delay from "stop" to the first frame moving.  The tuning page: move
// Cut, the curves and the video change, "Save" is answered.  Prints
// "latency-ms N", "rerender-ms N" and "saved-cut N" lines for browser.sh;
// exit 1 on the first check that fails.
import fs from 'fs';
import path from 'path';
import { createRequire } from 'module';
import { fileURLToPath } from 'url';

const here = path.dirname(fileURLToPath(import.meta.url));
const require = createRequire(path.join(here, '..', 'node', 'package.json'));
const puppeteer = require('puppeteer-core');

const [url, take, screenshot] = process.argv.slice(2);
const chromium = process.env.CHROMIUM || '/usr/bin/chromium';
const profile = fs.mkdtempSync(path.join(process.env.TMP || '/tmp', 'chromium-'));
const RECORD_MS = 3200;   // the take: a 3-second line with its lead-in

function check(ok, what) {
	if (!ok) throw new Error(`FAIL: ${what}`);
	console.log(`ok: ${what}`);
}

const browser = await puppeteer.launch({
	executablePath: chromium,
	headless: true,
	userDataDir: profile,
	// root, no display, no network but this machine's; the microphone a file
	args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
		'--disable-background-networking', '--disable-component-update', '--disable-sync',
		'--use-fake-ui-for-media-stream', '--use-fake-device-for-media-stream',
		`--use-file-for-fake-audio-capture=${take}`, '--autoplay-policy=no-user-gesture-required'],
});

// The pixels of the video's frame at time t, as the page draws it.
async function frameAt(page, t, box) {
	return page.evaluate(async (t, box) => {
		const v = document.getElementById('video');
		v.pause();
		if (Math.abs(v.currentTime - t) > 1e-3) {
			const seeked = new Promise((r) => v.addEventListener('seeked', r, { once: true }));
			v.currentTime = t;
			await seeked;
		}
		const c = document.createElement('canvas');
		c.width = v.videoWidth;
		c.height = v.videoHeight;
		const g = c.getContext('2d');
		g.drawImage(v, 0, 0);
		const [x0, y0, x1, y1] = box.map((f, i) => Math.round(f * (i % 2 ? c.height : c.width)));
		return Array.from(g.getImageData(x0, y0, x1 - x0, y1 - y0).data);
	}, t, box);
}
function differs(a, b) {
	let n = 0;
	for (let i = 0; i < a.length; i += 4)
		if (Math.abs(a[i] - b[i]) + Math.abs(a[i + 1] - b[i + 1]) + Math.abs(a[i + 2] - b[i + 2]) > 24) n++;
	return n;
}
// where the bundled woman's mouth is (1280x720 framing), and her face
const MOUTH = [0.43, 0.50, 0.57, 0.62], FACE = [0.35, 0.15, 0.65, 0.65];

async function record(page) {
	await page.click('#record');
	await page.waitForFunction(() => !document.getElementById('stop').hidden, { timeout: 20000 });
	await new Promise((r) => setTimeout(r, RECORD_MS));
	const before = await page.evaluate(() => window.boothStats.takes);
	await page.click('#stop');
	await page.waitForFunction((n) => window.boothStats.takes > n || window.boothStats.lastError, { timeout: 120000 }, before);
	const stats = await page.evaluate(() => window.boothStats);
	check(!stats.lastError, `the take made a video (error: ${stats.lastError})`);
	await page.waitForFunction(() => window.boothStats.stopToFirstFrameMs !== null, { timeout: 30000 });
	return page.evaluate(() => window.boothStats);
}

try {
	const page = await browser.newPage();
	page.on('pageerror', (e) => console.log(`page error: ${e.message}`));
	page.on('console', (m) => { if (m.type() === 'error' || m.type() === 'warning') console.log(`page: ${m.text()}`); });
	for (const [w, h] of [[1920, 1080], [1280, 800]]) {
		await page.setViewport({ width: w, height: h });
		await page.goto(url, { waitUntil: 'networkidle0' });
		await page.waitForSelector('#line-8');
		// every control on the screen, none cut off
		const hidden = await page.evaluate(() => [...document.querySelectorAll('button')].filter((b) => {
			if (b.hidden) return false;
			const r = b.getBoundingClientRect();
			return r.width < 40 || r.height < 40 || r.bottom > innerHeight + 1 || r.right > innerWidth + 1;
		}).map((b) => b.id || b.textContent));
		check(hidden.length === 0, `${w}x${h}: every button whole on the screen and at least 40 px (${hidden.join(', ')})`);
	}

	await page.click('#line-3');
	const first = await record(page);
	console.log(`latency-ms ${Math.round(first.stopToFirstFrameMs)}`);
	console.log(`timeline-ms ${JSON.stringify(first.marks)}`);
	check(Math.abs(first.videoSeconds - first.takeSeconds) <= 0.1,
		`the video lasts ${first.videoSeconds.toFixed(3)} s, the take ${first.takeSeconds.toFixed(3)} s`);
	await page.waitForFunction(() => document.getElementById('video').ended, { timeout: 60000 });
	// the fake microphone loops its file from wherever it was when the
	// recording started, so the line's words are somewhere in the take, a
	// pause maybe at any one moment: the frame most unlike the rest
	const rest = await frameAt(page, 0.05, MOUTH);
	let most = { t: 0, n: -1 };
	for (let t = 0.3; t < first.videoSeconds - 0.2; t += 0.3) {
		const n = differs(rest, await frameAt(page, t, MOUTH));
		if (n > most.n) most = { t, n };
	}
	await frameAt(page, most.t, MOUTH);
	await page.screenshot({ path: screenshot });   // the character in the middle of a word
	check(most.n > 20, `the mouth moves (${most.n} pixels differ between 0.05 s and ${most.t.toFixed(1)} s)`);
	const faceNone = await frameAt(page, 0.05, FACE);

	const name = await page.evaluate(() => document.getElementById('character-name').textContent);
	await page.click('#next-character');
	const other = await page.evaluate(() => document.getElementById('character-name').textContent);
	check(other !== name, `"next character" goes from ${name} to ${other}`);
	await page.click('#next-character');
	await page.click('#expression-joy');
	const second = await record(page);   // "retry", with joy
	check(second.takes === 2, 'retry made a second take');
	check(Math.abs(second.videoSeconds - second.takeSeconds) <= 0.1, 'the retry lasts as long as its take');
	console.log(`latency-ms ${Math.round(second.stopToFirstFrameMs)}`);
	const faceJoy = await frameAt(page, 0.05, FACE);
	check(differs(faceNone, faceJoy) > 200, `"joy" changes the face (${differs(faceNone, faceJoy)} pixels)`);

	// more takes, for scripts/bench-booth: their delays only
	for (let i = 0; i < Number(process.env.BOOTH_MORE_TAKES || 0); i++) {
		const more = await record(page);
		console.log(`latency-ms ${Math.round(more.stopToFirstFrameMs)}`);
		console.log(`timeline-ms ${JSON.stringify(more.marks)}`);
	}

	// the tuning page: the last take, Cut moved by the mouse
	await page.setViewport({ width: 1600, height: 1000 });
	await page.goto(`${url}tune`, { waitUntil: 'networkidle0' });
	await page.waitForFunction(() => window.tuneStats.renders >= 1 || window.tuneStats.lastError, { timeout: 120000 });
	check(!(await page.evaluate(() => window.tuneStats.lastError)), 'the tuning page renders the take');
	await page.waitForFunction(() => window.tuneStats.plotMs !== null, { timeout: 30000 });
	const plotBefore = await page.evaluate(() => document.getElementById('plot').src);
	const plotPixels = async () => page.evaluate(() => {
		const img = document.getElementById('plot');
		const c = document.createElement('canvas');
		c.width = img.naturalWidth;
		c.height = img.naturalHeight;
		c.getContext('2d').drawImage(img, 0, 0);
		return Array.from(c.getContext('2d').getImageData(0, 0, c.width, c.height).data);
	});
	const curvesBefore = await plotPixels();
	const times = [0.6, 0.9, 1.2, 1.5, 1.8, 2.1];
	const mouthBefore = [];
	for (const t of times) mouthBefore.push(await frameAt(page, t, MOUTH));
	const slider = await page.$('#param-cut');
	const box = await slider.boundingBox();
	const y = box.y + box.height / 2;
	const value = await page.evaluate(() => Number(document.getElementById('param-cut').value));
	await page.mouse.move(box.x + box.width * value / 100, y);
	await page.mouse.down();
	await page.mouse.move(box.x + box.width * 0.6, y, { steps: 8 });
	await page.mouse.up();
	const cut = await page.evaluate(() => Number(document.getElementById('param-cut').value));
	check(cut >= 50 && cut <= 70, `Cut moved to ${cut}`);
	await page.waitForFunction((src) => window.tuneStats.renders >= 2 && window.tuneStats.plotMs !== null &&
		document.getElementById('plot').src !== src, { timeout: 60000 }, plotBefore);
	const tuned = await page.evaluate(() => window.tuneStats);
	console.log(`rerender-ms ${Math.round(tuned.releaseToFirstFrameMs)}`);
	// more slider moves, for scripts/bench-booth
	for (let i = 0; i < Number(process.env.BOOTH_MORE_TAKES || 0); i++) {
		const before = await page.evaluate(() => window.tuneStats.renders);
		const to = [30, 10, 45, 20][i % 4];
		await page.evaluate((v) => {
			const s = document.getElementById('param-decay');
			s.value = v;
			s.dispatchEvent(new Event('change'));
		}, to);
		await page.waitForFunction((n) => window.tuneStats.renders > n && window.tuneStats.releaseToFirstFrameMs !== null,
			{ timeout: 60000 }, before);
		console.log(`rerender-ms ${Math.round(await page.evaluate(() => window.tuneStats.releaseToFirstFrameMs))}`);
	}
	check(differs(curvesBefore, await plotPixels()) > 100, 'the stylized curves change');
	let changed = 0;
	for (let i = 0; i < times.length; i++) changed += differs(mouthBefore[i], await frameAt(page, times[i], MOUTH));
	check(changed > 20, `the video changes with Cut (${changed} mouth pixels over ${times.length} frames)`);
	check(Math.abs(tuned.videoSeconds - tuned.takeSeconds) <= 0.1, 'the new video lasts as long as the take');
	await page.click('#save');
	await page.waitForFunction(() => window.tuneStats.saved || window.tuneStats.lastError, { timeout: 20000 });
	check(await page.evaluate(() => window.tuneStats.saved), 'Save was answered');
	console.log(`saved-cut ${cut}`);
} catch (e) {
	console.log(e.message);
	process.exitCode = 1;
} finally {
	await browser.close();
	fs.rmSync(profile, { recursive: true, force: true });
}
