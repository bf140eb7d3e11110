// tests/export/validate.js - check iface-export's binary files with real readers:
//   node validate.js glb FILE   the Khronos glTF validator; prints its counts and
//                               every message; exit 1 on any error
//   node validate.js vmd FILE   mmd-parser (three.js' MMD reader); prints the
//                               header, and per morph name its keyframe count,
//                               first and last frame; exit 1 if it cannot parse
// The readers come from tests/node (scripts/setup runs `npm ci` there).
'use strict';
const fs = require('fs');
const path = require('path');
const modules = path.join(__dirname, '..', 'node', 'node_modules');
const [kind, file] = process.argv.slice(2);
const bytes = fs.readFileSync(file);

// The morph targets' names and the animation's samples, read back from the
// GLB's own JSON and BIN chunks: what a player (three.js, Blender) will play.
function animationSummary(b) {
	const jsonLength = b.readUInt32LE(12);
	const gltf = JSON.parse(b.toString('utf8', 20, 20 + jsonLength));
	const bin = b.subarray(20 + jsonLength + 8);
	const floats = (a) => {
		const acc = gltf.accessors[a], view = gltf.bufferViews[acc.bufferView];
		const out = [];
		for (let i = 0; i < acc.count; i++) out.push(bin.readFloatLE(view.byteOffset + 4 * i));
		return out;
	};
	const mesh = gltf.meshes[0], sampler = gltf.animations[0].samplers[0];
	const t = floats(sampler.input), w = floats(sampler.output), n = mesh.primitives[0].targets.length;
	const peak = mesh.extras.targetNames.map((name, j) =>
		`${name}=${Math.max(...t.map((_, i) => w[i * n + j])).toFixed(3)}`);
	return `targets=${mesh.extras.targetNames.join(',')} interpolation=${sampler.interpolation} samples=${t.length} start=${t[0].toFixed(3)} end=${t[t.length - 1].toFixed(3)} peaks ${peak.join(' ')}`;
}

if (kind === 'glb') {
	const validator = require(path.join(modules, 'gltf-validator'));
	validator.validateBytes(new Uint8Array(bytes), { uri: path.basename(file), maxIssues: 100 }).then((r) => {
		const i = r.issues;
		console.log(`glTF ${r.info.version} generator="${r.info.generator}" errors=${i.numErrors} warnings=${i.numWarnings} infos=${i.numInfos} hints=${i.numHints}`);
		console.log(`animations=${r.info.animationCount} morphTargets=${r.info.hasMorphTargets} vertices=${r.info.totalVertexCount} triangles=${r.info.totalTriangleCount}`);
		console.log(animationSummary(bytes));
		for (const m of i.messages)
			console.log(`${['error', 'warning', 'info', 'hint'][m.severity]} ${m.code} ${m.pointer || ''} ${m.message}`);
		process.exit(i.numErrors ? 1 : 0);
	}, (e) => { console.log(`validator failed: ${e}`); process.exit(1); });
} else if (kind === 'vmd') {
	const { Parser } = require(path.join(modules, 'mmd-parser'));
	let vmd;
	try {
		vmd = new Parser().parseVmd(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.length));
	} catch (e) {
		console.log(`mmd-parser failed: ${e}`);
		process.exit(1);
	}
	const m = vmd.metadata;
	console.log(`${m.magic} model="${m.name}" bones=${m.motionCount} morphs=${m.morphCount} cameras=${m.cameraCount}`);
	const by = new Map();
	for (const k of vmd.morphs) {
		if (!by.has(k.morphName)) by.set(k.morphName, []);
		by.get(k.morphName).push(k);
	}
	for (const [name, ks] of by) {
		const max = Math.max(...ks.map((k) => k.weight));
		console.log(`${name} keyframes=${ks.length} first=${ks[0].frameNum} last=${ks[ks.length - 1].frameNum} max=${max.toFixed(3)}`);
	}
} else {
	console.log('usage: node validate.js glb|vmd FILE');
	process.exit(2);
}
