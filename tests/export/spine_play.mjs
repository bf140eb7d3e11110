// spine_play.mjs - the spine export read back by Esoteric Software's
// official runtime (@esotericsoftware/spine-core, tests/node): the skeleton
// loads with its atlas, the lip-sync animation applies through an
// AnimationState, and every 10 ms (5 ms off the centiseconds) the mouth slot shows the attachment
// that the Rhubarb TSV cues of the same keys name, and each overlay slot's
// alpha is the key stream's weight there (linear between keys), within
// 0.002 (plus the change in 1 ms: a jump moves its first key 1 ms earlier).  Also the skeleton's other animations survive.
//   node spine_play.mjs SKELETON.json ATLAS KEYS CUES.tsv ANIMATION SLOT=SHAPE...
// prints a summary line; exits 1 on a mismatch.
import fs from "node:fs";
import { createRequire } from "node:module";
import path from "node:path";
const require = createRequire(import.meta.url);
const spineDir = path.join(path.dirname(new URL(import.meta.url).pathname), "../node/node_modules/@esotericsoftware/spine-core/dist/index.js");
const spine = await import(spineDir);
const [skelPath, atlasPath, keysPath, cuesPath, animName, ...overlays] = process.argv.slice(2);
const fail = (msg) => { console.error(`spine_play: ${msg}`); process.exit(1); };

const atlas = new spine.TextureAtlas(fs.readFileSync(atlasPath, "utf8"));
const json = new spine.SkeletonJson(new spine.AtlasAttachmentLoader(atlas));
const data = json.readSkeletonData(fs.readFileSync(skelPath, "utf8"));
const anim = data.findAnimation(animName);
if (!anim) fail(`no animation ${animName}`);
const others = data.animations.map((a) => a.name).filter((n) => n !== animName);

const k = require("./keys_model.js").readKeys(keysPath);
// the cues: START<TAB>MOUTH, the last line the end
const cues = fs.readFileSync(cuesPath, "utf8").trim().split("\n").map((l) => { const [t, m] = l.split("\t"); return { t: Number(t), m }; });
const mouthAt = (t) => { let m = cues[0].m; for (const c of cues) if (c.t <= t + 1e-9) m = c.m; return m; };

const skeleton = new spine.Skeleton(data);
const state = new spine.AnimationState(new spine.AnimationStateData(data));
state.setAnimation(0, animName, false);
const mouth = skeleton.findSlot("mouth");
let checked = 0, lastTime = 0;
const seen = new Set();
for (let ms = 5; ms < Math.round(anim.duration * 1000); ms += 10) {   // between cue times
	const t = ms / 1000;
	skeleton.setupPose();
	state.update(t - lastTime);
	lastTime = t;
	state.apply(skeleton);
	const got = mouth.pose.attachment ? mouth.pose.attachment.name : null;
	const want = `mouth_${mouthAt(t).toLowerCase()}`;
	if (got !== want) fail(`at ${t.toFixed(2)} s the mouth shows ${got}, the cues say ${want}`);
	seen.add(got);
	for (const o of overlays) {
		const [slotName, shape] = o.split("=");
		const alpha = skeleton.findSlot(slotName).pose.color.a;
		const want = k.weightAt(shape, t);
		const slack = 0.002 + Math.abs(k.weightAt(shape, t + 0.001) - want);   // a jump's first key is 1 ms early
		if (!k.nearKey(t, 0.0015) && Math.abs(alpha - want) > slack)
			fail(`at ${t.toFixed(2)} s slot ${slotName}'s alpha is ${alpha.toFixed(3)}, the weight of ${shape} ${want.toFixed(3)}`);
	}
	checked++;
}
console.log(`duration=${anim.duration.toFixed(3)} samples=${checked} mouths=${[...seen].sort().join(",")} other-animations=${others.join(",")}`);
