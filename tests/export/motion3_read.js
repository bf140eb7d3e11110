// motion3_read.js - the motion3 export read as the Cubism SDK reads it
// (CubismMotion's parse: the first point of a curve, then per segment its
// type and points; linear segments evaluated as the SDK does): the Meta
// counts are recomputed from the curves and must match, every segment is
// linear with increasing times, and ParamMouthOpenY, ParamMouthForm and
// each --param curve follow the key stream (man/iface-export.1's table)
// within 0.002 (plus their change in 1 ms: a jump moves its first key 1 ms
// earlier) wherever no key is within 2 ms.
//   node motion3_read.js MOTION.json KEYS [ID=SHAPE...]
"use strict";
const fs = require("fs");
const { readKeys } = require("./keys_model.js");
const [motionPath, keysPath, ...params] = process.argv.slice(2);
const fail = (msg) => { console.error(`motion3_read: ${msg}`); process.exit(1); };
const m = JSON.parse(fs.readFileSync(motionPath, "utf8"));
const k = readKeys(keysPath);
if (m.Version !== 3) fail(`Version ${m.Version}`);
const pointsPerSegment = { 0: 1, 1: 3, 2: 1, 3: 1 };
let segments = 0, points = 0;
const curves = {};
for (const c of m.Curves) {
	const s = c.Segments, pts = [{ t: s[0], v: s[1] }];
	points++;
	for (let i = 2; i < s.length;) {
		const type = s[i];
		if (!(type in pointsPerSegment)) fail(`${c.Id}: segment type ${type}`);
		if (type !== 0) fail(`${c.Id}: a segment of type ${type}, not linear`);
		pts.push({ t: s[i + 1], v: s[i + 2] });
		if (!(s[i + 1] > pts[pts.length - 2].t)) fail(`${c.Id}: times do not increase at ${s[i + 1]}`);
		i += 1 + 2 * pointsPerSegment[type];
		points += pointsPerSegment[type];
		segments++;
	}
	if (c.Target !== "Parameter") fail(`${c.Id}: Target ${c.Target}`);
	curves[c.Id] = pts;
}
const meta = m.Meta;
if (meta.CurveCount !== m.Curves.length || meta.TotalSegmentCount !== segments || meta.TotalPointCount !== points)
	fail(`Meta says ${meta.CurveCount} curves, ${meta.TotalSegmentCount} segments, ${meta.TotalPointCount} points; the curves have ${m.Curves.length}, ${segments}, ${points}`);
const evaluate = (pts, t) => {   // the SDK: the segment whose end is past t, linear in it
	for (let i = 1; i < pts.length; i++)
		if (pts[i].t > t) return pts[i - 1].v + (pts[i].v - pts[i - 1].v) * Math.max(0, (t - pts[i - 1].t) / (pts[i].t - pts[i - 1].t));
	return pts[pts.length - 1].v;
};
const table = { A: [1.0, 0.0], I: [0.3, 1.0], U: [0.3, -1.0], E: [0.6, 0.5], O: [0.8, -0.6] };
const clamp = (x, lo, hi) => Math.min(hi, Math.max(lo, x));
const expected = {
	ParamMouthOpenY: (t) => clamp(Object.keys(table).filter((v) => k.shapes.includes(v)).reduce((s, v) => s + k.weightAt(v, t) * table[v][0], 0), 0, 1),
	ParamMouthForm: (t) => clamp(Object.keys(table).filter((v) => k.shapes.includes(v)).reduce((s, v) => s + k.weightAt(v, t) * table[v][1], 0), -1, 1),
};
for (const p of params) { const [id, shape] = p.split("="); expected[id] = (t) => k.weightAt(shape, t); }
if (Object.keys(expected).sort().join() !== Object.keys(curves).sort().join())
	fail(`curves ${Object.keys(curves)}, expected ${Object.keys(expected)}`);
let checked = 0;
for (let ms = 0; ms <= Math.round(meta.Duration * 1000); ms += 5) {
	const t = ms / 1000;
	if (k.nearKey(t, 0.0021)) continue;
	for (const id in expected) {
		const got = evaluate(curves[id], t), want = expected[id](t);
		const slack = 0.002 + Math.abs(expected[id](t + 0.001) - want);   // a jump's first key is 1 ms early
		if (Math.abs(got - want) > slack) fail(`${id} at ${t.toFixed(3)} s: ${got.toFixed(4)}, the keys give ${want.toFixed(4)}`);
	}
	checked++;
}
console.log(`curves=${Object.keys(curves).join(",")} segments=${segments} points=${points} duration=${meta.Duration} fps=${meta.Fps} checked=${checked}`);
