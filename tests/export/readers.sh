# iface-export's files read back by real readers (installed by scripts/setup
# into tests/node): the Khronos glTF validator must report no error for the
# .glb files, mmd-parser must parse the .vmd with the expected morph names and
# frame counts, and the JSON files (keys and phonemes) must parse.  What the readers print is
# compared with tests/export/readers.golden.
set -eu
command -v node >/dev/null || { echo "node is not installed (scripts/setup)"; exit 77; }
[ -d "$TESTS/node/node_modules/gltf-validator" ] && [ -d "$TESTS/node/node_modules/mmd-parser" ] ||
	{ echo "tests/node readers are not installed (scripts/setup runs npm ci there)"; exit 77; }
x=$BIN/iface-export v=$TESTS/export/validate.js k=$TESTS/export/line.keys mouth=$TESTS/fixtures/mouth
{
	echo "== glb"
	"$x" -f glb -c "$mouth" -o "$TMP/a.glb" "$k" && node "$v" glb "$TMP/a.glb"
	echo "== glb --audio (1.3 s, shorter than the keys)"
	"$x" -f glb -c "$mouth" --audio "$TESTS/fixtures/loudness.wav" -o "$TMP/b.glb" "$k" && node "$v" glb "$TMP/b.glb"
	echo "== glb, keys starting late"
	printf '# iface-keys 1\n# shapes O A\n0.500 1 0 o\n0.500 0 1 a\n0.700 0 0 end\n' |
		"$x" -f glb -c "$mouth" -o "$TMP/c.glb" && node "$v" glb "$TMP/c.glb"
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
