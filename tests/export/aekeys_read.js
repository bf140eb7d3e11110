// aekeys_read.js - the aftereffects export read as After Effects' paste
// reads keyframe data: the header ("Adobe After Effects 8.0 Keyframe Data",
// Units Per Second, sizes, aspect ratios), one "Effects<TAB>NAME #N<TAB>
// Slider #2" block per shape with its "Frame" column line and keyframe
// lines "<TAB>FRAME<TAB>VALUE<TAB>", "End of Keyframe Data" last, CRLF line
// ends.  Frames must increase, and each keyframe's value (percent) must be
// the shape's weight somewhere within half a frame of its frame (the
// samples are rounded to frames), within 0.1.
//   node aekeys_read.js DATA.txt KEYS FPS [NAME=SHAPE...]
"use strict";
const fs = require("fs");
const { readKeys } = require("./keys_model.js");
const [dataPath, keysPath, fpsArg, ...names] = process.argv.slice(2);
const fps = Number(fpsArg);
const fail = (msg) => { console.error(`aekeys_read: ${msg}`); process.exit(1); };
const text = fs.readFileSync(dataPath, "utf8");
if (/[^\r]\n/.test(text) || !text.endsWith("\r\n")) fail("line ends are not CRLF");
const lines = text.split("\r\n");
lines.pop();
const k = readKeys(keysPath);
const rename = Object.fromEntries(names.map((n) => n.split("=").reverse()));
let i = 0;
const expect = (re, what) => { const m = lines[i] !== undefined && lines[i].match(re); if (!m) fail(`line ${i + 1} '${lines[i]}': expected ${what}`); i++; return m; };
expect(/^Adobe After Effects 8\.0 Keyframe Data$/, "the title");
expect(/^$/, "a blank line");
const ups = Number(expect(/^\tUnits Per Second\t([0-9.]+)$/, "Units Per Second")[1]);
if (ups !== fps) fail(`Units Per Second ${ups}, not ${fps}`);
expect(/^\tSource Width\t\d+$/, "Source Width");
expect(/^\tSource Height\t\d+$/, "Source Height");
expect(/^\tSource Pixel Aspect Ratio\t1$/, "Source Pixel Aspect Ratio");
expect(/^\tComp Pixel Aspect Ratio\t1$/, "Comp Pixel Aspect Ratio");
let blocks = 0, keyframes = 0;
for (const [n, shape] of k.shapes.entries()) {
	expect(/^$/, "a blank line before a block");
	const name = expect(/^Effects\t(.+) #(\d+)\tSlider #2$/, "an Effects block");
	const want = rename[shape] || shape;
	if (name[1] !== want || Number(name[2]) !== n + 1) fail(`block ${n + 1} is '${name[1]} #${name[2]}', not '${want} #${n + 1}'`);
	expect(/^\tFrame\t$/, "the column line");
	let last = -1;
	while (lines[i] && lines[i].startsWith("\t")) {
		const [, f, v] = expect(/^\t(\d+)\t(-?[0-9.]+)\t$/, "a keyframe");
		const frame = Number(f), value = Number(v);
		if (frame <= last) fail(`${want}: frame ${frame} after ${last}`);
		last = frame;
		let lo = Infinity, hi = -Infinity;
		for (let s = -0.5; s <= 0.5; s += 0.01) { const w = 100 * k.weightAt(shape, (frame + s) / fps); lo = Math.min(lo, w); hi = Math.max(hi, w); }
		if (value < lo - 0.1 || value > hi + 0.1) fail(`${want} frame ${frame}: ${value}, the weights near it are ${lo.toFixed(1)}-${hi.toFixed(1)}`);
		keyframes++;
	}
	blocks++;
}
expect(/^$/, "a blank line");
expect(/^$/, "a blank line");
expect(/^End of Keyframe Data$/, "the end");
if (i !== lines.length) fail(`${lines.length - i} lines after the end`);
console.log(`fps=${fps} sliders=${blocks} keyframes=${keyframes}`);
