// tests/export/play.mjs - play an iface-export .glb in three.js, as a web page
// would: GLTFLoader parses it, an AnimationMixer plays its first clip, and at
// every 1/fps seconds the mesh's morphTargetInfluences are compared with the
// key stream's linearly interpolated weights (what iface-render shows).
//   node play.mjs FILE.glb KEYS [FPS]
// Prints the clip, the morph names, and the largest difference; exit 1 if it
// is 1e-3 or more (a jump between two keys at one time is 0.1 ms wide in
// glTF, see glb.h), or the morphs are not the stream's shapes.
import fs from 'fs';
import path from 'path';
import { fileURLToPath, pathToFileURL } from 'url';

const here = path.dirname(fileURLToPath(import.meta.url));
const three = path.join(here, '..', 'node', 'node_modules', 'three');
const THREE = await import(pathToFileURL(path.join(three, 'build', 'three.module.js')));
const { GLTFLoader } = await import(pathToFileURL(path.join(three, 'examples', 'jsm', 'loaders', 'GLTFLoader.js')));

const [file, keysFile, fpsArg] = process.argv.slice(2);
const fps = Number(fpsArg || 30);

// the key stream: "# shapes ..." then "time w... phone"
let shapes = [];
const keys = [];
for (const line of fs.readFileSync(keysFile, 'utf8').split('\n')) {
	const f = line.trim().split(/\s+/);
	if (f[0] === '#' && f[1] === 'shapes') shapes = f.slice(2);
	else if (f[0] && f[0] !== '#') keys.push({ t: Number(f[0]), w: f.slice(1, 1 + shapes.length).map(Number) });
}
function keysAt(t) {
	if (t <= keys[0].t) return keys[0].w;
	const last = keys[keys.length - 1];
	if (t >= last.t) return last.w;
	let i = 0;
	while (keys[i + 1].t <= t) i++;
	const a = keys[i], b = keys[i + 1], u = (t - a.t) / (b.t - a.t);
	return a.w.map((w, j) => w + u * (b.w[j] - w));
}

const bytes = fs.readFileSync(file);
new GLTFLoader().parse(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.length), '', (gltf) => {
	let mesh;
	gltf.scene.traverse((o) => { if (o.isMesh) mesh = o; });
	const clip = gltf.animations[0];
	const mixer = new THREE.AnimationMixer(gltf.scene);
	const action = mixer.clipAction(clip);
	action.setLoop(THREE.LoopOnce);
	action.clampWhenFinished = true;
	action.play();
	const names = Object.keys(mesh.morphTargetDictionary).sort((a, b) => mesh.morphTargetDictionary[a] - mesh.morphTargetDictionary[b]);
	let worst = 0;
	const frames = Math.round(clip.duration * fps) + 1;     // frame 0 to the end
	for (let f = 0; f < frames; f++) {
		const t = Math.min(f / fps, clip.duration);
		mixer.setTime(t);
		const want = keysAt(t);
		names.forEach((n, j) => { const d = Math.abs(mesh.morphTargetInfluences[j] - want[shapes.indexOf(n)]); if (process.env.PLAY_DEBUG && d > 1e-4) console.log(t, n, mesh.morphTargetInfluences[j], want[shapes.indexOf(n)]); worst = Math.max(worst, d); });
	}
	const ok = worst < 1e-3 && names.join() === shapes.join();
	console.log(`three.js r${THREE.REVISION}: clip "${clip.name}" ${clip.duration.toFixed(3)} s, morphs ${names.join(',')}, ` +
		`${frames} frames at ${fps} fps, largest difference from the keys ${worst < 1e-6 ? '< 1e-6' : worst.toExponential(2)}${ok ? '' : ' FAIL'}`);
	process.exit(ok ? 0 : 1);
}, (e) => { console.log(`three.js could not load ${file}: ${e}`); process.exit(1); });
