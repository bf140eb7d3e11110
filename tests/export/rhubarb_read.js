// rhubarb_read.js - reads iface-export's three Rhubarb files the way
// Rhubarb's integrations do (TSV lines "START<TAB>MOUTH" with the end last;
// JSON metadata + mouthCues; XML rhubarbResult, here through xmllint's
// parser) and checks what they rely on: the three formats hold the same
// cues, the first starts at 0.00, each ends where the next starts, the last
// ends at metadata.duration, which TSV's closing line repeats with the
// closed mouth; every mouth is one of Rhubarb's basic A-F or the extended
// ones asked for; with --min-frames N every cue but the last lasts N frames
// or more at FPS; soundFile is absolute (or empty without --audio).
//   node rhubarb_read.js OUT.tsv OUT.json OUT.xml EXTENDED MIN_FRAMES FPS SOUND
// prints "cues=N duration=D mouths=..." and exits 1 on any failure.
"use strict";
const fs = require("fs");
const { execFileSync } = require("child_process");
const [tsvPath, jsonPath, xmlPath, extended, minFrames, fps, sound] = process.argv.slice(2);
const fail = (msg) => { console.error(`rhubarb_read: ${msg}`); process.exit(1); };
const twoDecimals = /^\d+\.\d\d$/;

const tsv = fs.readFileSync(tsvPath, "utf8").split("\n");
if (tsv.pop() !== "") fail("TSV does not end with a newline");
const tsvCues = tsv.map((line) => {
	const [start, value, extra] = line.split("\t");
	if (extra !== undefined || !twoDecimals.test(start)) fail(`TSV line '${line}'`);
	return { start, value };
});
const closing = tsvCues.pop();

const json = JSON.parse(fs.readFileSync(jsonPath, "utf8"));
const jsonCues = json.mouthCues.map((c) => ({ start: c.start.toFixed(2), end: c.end.toFixed(2), value: c.value }));
const jsonText = fs.readFileSync(jsonPath, "utf8");
for (const m of jsonText.matchAll(/"(start|end|duration)": ([0-9.]+)/g))
	if (!twoDecimals.test(m[2])) fail(`JSON ${m[1]} ${m[2]} is not written with 2 decimals`);

// (xmllint ends a string result with a newline in some versions)
const xpath = (expr) => execFileSync("xmllint", ["--xpath", expr, xmlPath], { encoding: "utf8" }).replace(/\n$/, "");
const xmlCount = Number(xpath("count(/rhubarbResult/mouthCues/mouthCue)"));
const xmlCues = [];
for (let i = 1; i <= xmlCount; i++) {
	const at = `/rhubarbResult/mouthCues/mouthCue[${i}]`;
	xmlCues.push({ start: xpath(`string(${at}/@start)`), end: xpath(`string(${at}/@end)`), value: xpath(`string(${at})`) });
}
const xmlDuration = xpath("string(/rhubarbResult/metadata/duration)");
const xmlSound = xpath("string(/rhubarbResult/metadata/soundFile)");

const duration = json.metadata.duration.toFixed(2);
if (xmlDuration !== duration || closing.start !== duration)
	fail(`durations differ: JSON ${duration}, XML ${xmlDuration}, TSV end ${closing.start}`);
const closed = extended.includes("X") ? "X" : "A";
if (closing.value !== closed) fail(`TSV closes with ${closing.value}, not ${closed}`);
const same = (a, b) => JSON.stringify(a) === JSON.stringify(b);
if (!same(jsonCues, xmlCues)) fail("JSON and XML cues differ");
if (!same(jsonCues.map(({ start, value }) => ({ start, value })), tsvCues)) fail("JSON and TSV cues differ");
const allowed = "ABCDEF" + extended;
jsonCues.forEach((c, i) => {
	if (!allowed.includes(c.value) || c.value.length !== 1) fail(`cue ${i}: mouth ${c.value} is not in ${allowed}`);
	if (i === 0 && c.start !== "0.00") fail("the first cue does not start at 0.00");
	const end = i + 1 < jsonCues.length ? jsonCues[i + 1].start : duration;
	if (c.end !== end) fail(`cue ${i} ends at ${c.end}, the next starts at ${end}`);
	if (i && jsonCues[i - 1].value === c.value) fail(`cues ${i - 1} and ${i} repeat ${c.value}`);
	const frames = Math.round(c.end * fps) - Math.round(c.start * fps);
	if (Number(minFrames) && i + 1 < jsonCues.length && frames < Number(minFrames))
		fail(`cue ${i} (${c.start}-${c.end}) lasts ${frames} frames at ${fps} fps`);
});
if (json.metadata.soundFile !== sound || xmlSound !== sound)
	fail(`soundFile '${json.metadata.soundFile}' / '${xmlSound}', expected '${sound}'`);
console.log(`cues=${jsonCues.length} duration=${duration} mouths=${jsonCues.map((c) => c.value).join("")}`);
