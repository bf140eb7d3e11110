# iface-export's files read back by real readers (installed by scripts/setup
# into tests/node): the Khronos glTF validator must report no error for the
# .glb files, three.js must play their animation with the key stream's
# weights, mmd-parser must parse the .vmd with the expected morph names and
# frame counts, and the JSON files (keys and phonemes) must parse.  What the readers print is
# compared with tests/export/readers.golden.
set -eu
command -v node >/dev/null || { echo "node is not installed (scripts/setup)"; exit 77; }
[ -d "$TESTS/node/node_modules/gltf-validator" ] && [ -d "$TESTS/node/node_modules/mmd-parser" ] && [ -d "$TESTS/node/node_modules/three" ] ||
	{ echo "tests/node readers are not installed (scripts/setup runs npm ci there)"; exit 77; }
x=$BIN/iface-export v=$TESTS/export/validate.js k=$TESTS/export/line.keys mouth=$TESTS/fixtures/mouth
{
	echo "== glb"
	"$x" -f glb -c "$mouth" -o "$TMP/a.glb" "$k" && node "$v" glb "$TMP/a.glb"
	echo "== glb --audio (1.3 s, shorter than the keys)"
	"$x" -f glb -c "$mouth" --audio "$TESTS/fixtures/loudness.wav" -o "$TMP/b.glb" "$k" && node "$v" glb "$TMP/b.glb"
	echo "== glb, keys starting late, two keys at one time (a jump), two shapes"
	printf '# iface-keys 1\n# shapes O A\n0.300 0 0 silB\n0.500 1 0 o\n0.500 0 1 a\n0.700 0 0 end\n' >"$TMP/c.keys"
	"$x" -f glb -c "$mouth" -o "$TMP/c.glb" "$TMP/c.keys" && node "$v" glb "$TMP/c.glb"
	echo "== glb of a character whose shape A moves nothing (a target without data)"
	cp -r "$mouth" "$TMP/still" && cp "$mouth/neutral.obj" "$TMP/still/a.obj"
	"$x" -f glb -c "$TMP/still" -o "$TMP/s.glb" "$k" && node "$v" glb "$TMP/s.glb" && node "$TESTS/export/play.mjs" "$TMP/s.glb" "$k" 30
	echo "== glb of the bundled character woman"
	# (its vertex count changes whenever the character is regenerated)
	"$x" -f glb -c "$TESTS/../characters/woman" -o "$TMP/w.glb" "$k" && node "$v" glb "$TMP/w.glb" |
		sed 's/vertices=[0-9]* triangles=[0-9]*/vertices=N triangles=N/'
	[ "${PIPESTATUS[0]}" -eq 0 ]
	node "$TESTS/export/play.mjs" "$TMP/w.glb" "$k" 30
	echo "== three.js plays the glb files (weights against the keys, 30 and 60 fps)"
	node "$TESTS/export/play.mjs" "$TMP/a.glb" "$k" 30
	node "$TESTS/export/play.mjs" "$TMP/b.glb" "$k" 60
	node "$TESTS/export/play.mjs" "$TMP/c.glb" "$TMP/c.keys" 30
	echo "== vmd"
	"$x" -f vmd -o "$TMP/a.vmd" "$k" && node "$v" vmd "$TMP/a.vmd"
	echo "== json"
	"$x" -f json -o "$TMP/a.json" "$k"
	node -e 'const j = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8"));
		console.log(`${j.format} ${j.version} shapes=${j.shapes} keys=${j.keys.length} duration=${j.duration} last=${JSON.stringify(j.keys[j.keys.length - 1])}`)' "$TMP/a.json"
	echo "== phoneme json, with words and without"
	for p in words line; do
		"$x" -f json -o "$TMP/$p.json" "$TESTS/export/$p.phonemes"
		node -e 'const j = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8"));
			console.log(`meta=${JSON.stringify(j.meta)} words=${j.words ? j.words.map((w) => w.text).join("|") : "absent"} phones=${j.phones.length} last=${JSON.stringify(j.phones[j.phones.length - 1])}`)' "$TMP/$p.json"
	done
} >"$TMP/readers.out" 2>&1 || { cat "$TMP/readers.out"; exit 1; }
if [ "${REGEN:-0}" = 1 ]; then cp "$TMP/readers.out" "$TESTS/export/readers.golden"; fi
diff -u "$TESTS/export/readers.golden" "$TMP/readers.out"
