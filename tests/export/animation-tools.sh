# The Live2D, Spine and After Effects exports read back: motion3 through a
# reader that parses it as the Cubism SDK does and recomputes the Meta
# counts (motion3_read.js), spine through Esoteric Software's official
# runtime spine-core (spine_play.mjs: load, apply, the attachment and the
# overlay alphas at every 10 ms), aftereffects through a reader of the
# keyframe-data layout (aekeys_read.js); all against the key stream's
# weights.  What the readers print is compared with animation-tools.golden.
set -eu
command -v node >/dev/null || { echo "node is not installed (scripts/setup)"; exit 77; }
[ -d "$TESTS/node/node_modules/@esotericsoftware/spine-core" ] ||
	{ echo "tests/node readers are not installed (scripts/setup runs npm ci there)"; exit 77; }
x=$BIN/iface-export d=$TESTS/export sk=$TESTS/fixtures/spine/mouth.json atlas=$TESTS/fixtures/spine/mouth.atlas
k=$d/line.keys e=$d/expression.keys
{
	echo "== motion3"
	"$x" -f motion3 -o "$TMP/a.motion3.json" "$k" && node "$d/motion3_read.js" "$TMP/a.motion3.json" "$k"
	echo "== motion3, per-vowel parameters, 60 fps"
	"$x" -f motion3 --fps 60 --param A=ParamA --param O=ParamO -o "$TMP/b.motion3.json" "$k" &&
		node "$d/motion3_read.js" "$TMP/b.motion3.json" "$k" ParamA=A ParamO=O
	echo "== motion3, an expression key and a jump"
	"$x" -f motion3 --param joy=ParamJoy --audio "$TESTS/fixtures/loudness.wav" -o "$TMP/c.motion3.json" - <"$e" &&
		node "$d/motion3_read.js" "$TMP/c.motion3.json" "$e" ParamJoy=joy
	echo "== aftereffects"
	"$x" -f aftereffects -o "$TMP/a.txt" "$k" && node "$d/aekeys_read.js" "$TMP/a.txt" "$k" 30
	echo "== aftereffects, 24 fps, named sliders, an expression key and a jump"
	"$x" -f aftereffects --fps 24 --param "A=Mouth A" --param joy=Joy -o "$TMP/b.txt" "$e" &&
		node "$d/aekeys_read.js" "$TMP/b.txt" "$e" 24 "Mouth A=A" Joy=joy
	echo "== spine (overlay slots A and O by their names)"
	"$x" -f spine --skeleton "$sk" -o "$TMP/a.json" "$k" && "$x" -f rhubarb-tsv -o "$TMP/a.tsv" "$k" &&
		node "$d/spine_play.mjs" "$TMP/a.json" "$atlas" "$k" "$TMP/a.tsv" lipsync A=A O=O
	echo "== spine, the basic mouths only, an expression key on slot O, another name"
	"$x" -f spine --skeleton "$sk" --extended-shapes "" --param joy=O --animation talk -o "$TMP/b.json" "$e" &&
		awk '/^# shapes/ { sub(/ joy$/, "") } /^#/ { print; next } { $7 = ""; print }' "$e" | tr -s ' ' >"$TMP/vowels.keys" &&
		"$x" -f rhubarb-tsv --extended-shapes "" -o "$TMP/b.tsv" "$TMP/vowels.keys" &&
		node "$d/spine_play.mjs" "$TMP/b.json" "$atlas" "$e" "$TMP/b.tsv" talk A=A O=joy
	echo "== spine, --min-frames 2 at 24 fps"
	"$x" -f spine --skeleton "$sk" --min-frames 2 --fps 24 -o "$TMP/c.json" "$d/rhubarb.keys" &&
		"$x" -f rhubarb-tsv --min-frames 2 --fps 24 -o "$TMP/c.tsv" "$d/rhubarb.keys" &&
		node "$d/spine_play.mjs" "$TMP/c.json" "$atlas" "$d/rhubarb.keys" "$TMP/c.tsv" lipsync A=A O=O
} >"$TMP/tools.out" 2>&1 || { cat "$TMP/tools.out"; exit 1; }
if [ "${REGEN:-0}" = 1 ]; then cp "$TMP/tools.out" "$TESTS/export/animation-tools.golden"; fi
diff -u "$TESTS/export/animation-tools.golden" "$TMP/tools.out"
