// keys_model.js - a key stream as the readers' tests need it: the shapes,
// the keys, and the weight of a shape at a time as iface-formats(5) defines
// it (linear between keys, held before the first and after the last; of
// keys at one time, the last from that time on).
"use strict";
const fs = require("fs");
exports.readKeys = function readKeys(path) {
	const text = fs.readFileSync(path, "utf8");
	const shapes = text.match(/^# shapes (.*)$/m)[1].trim().split(/\s+/);
	const keys = text.split("\n").filter((l) => l.trim() && !l.startsWith("#")).map((l) => {
		const f = l.trim().split(/\s+/);
		return { t: Number(f[0]), w: f.slice(1, 1 + shapes.length).map(Number), phone: f[1 + shapes.length] };
	});
	const weightAt = (shape, t) => {
		const s = shapes.indexOf(shape);
		if (t < keys[0].t) return keys[0].w[s];
		let i = keys.length - 1;
		while (i > 0 && keys[i].t > t) i--;
		while (i + 1 < keys.length && keys[i + 1].t === keys[i].t) i++;
		if (i + 1 >= keys.length) return keys[i].w[s];
		const a = keys[i], b = keys[i + 1];
		return a.w[s] + (b.w[s] - a.w[s]) * (t - a.t) / (b.t - a.t);
	};
	const nearKey = (t, within) => keys.some((k) => Math.abs(k.t - t) < within);
	return { shapes, keys, weightAt, nearKey };
};
