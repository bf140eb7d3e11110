# The Rhubarb files read back (tests/export/rhubarb_read.js: TSV, JSON, and
# XML through xmllint, as Rhubarb's integrations read them): for each case
# the three formats must hold the same cues, contiguous from 0.00 to the
# duration, in the mouths asked for, with --min-frames honoured.  What the
# reader prints is compared with tests/export/rhubarb.golden.
set -eu
command -v node >/dev/null || { echo "node is not installed (scripts/setup)"; exit 77; }
command -v xmllint >/dev/null || { echo "xmllint is not installed (scripts/setup: libxml2-utils)"; exit 77; }
x=$BIN/iface-export r=$TESTS/export/rhubarb_read.js
audio=$(readlink -f "$TESTS/fixtures/loudness.wav")
check() {  # NAME KEYS EXTENDED MIN_FRAMES FPS SOUND [options...]
	local name=$1 keys=$2 ext=$3 min=$4 fps=$5 sound=$6 f; shift 6
	echo "== $name"
	for f in tsv json xml; do "$x" -f rhubarb-$f "$@" -o "$TMP/$name.$f" "$keys" || exit 1; done
	node "$r" "$TMP/$name.tsv" "$TMP/$name.json" "$TMP/$name.xml" "$ext" "$min" "$fps" "$sound" || exit 1
}
{
	k=$TESTS/export/line.keys e=$TESTS/export/rhubarb.keys
	check line "$k" GHX 0 24 ""
	check line-audio "$k" GHX 0 24 "$audio" --audio "$TESTS/fixtures/loudness.wav"
	check every-mouth "$e" GHX 0 24 ""
	check basic "$e" "" 0 24 "" --extended-shapes ""
	check gx "$e" GX 0 24 "" --extended-shapes GX
	check min2-at-30 "$e" GHX 2 30 "" --min-frames 2 --fps 30
	check min3-at-24 "$k" GHX 3 24 "" --min-frames 3
	check min1-at-100 "$e" H 1 100 "" --min-frames 1 --fps 100 --extended-shapes H
	check held "$TESTS/export/held.keys" GHX 0 24 ""
	# a bundled line through the whole front end, when espeak-ng is there
	if command -v espeak-ng >/dev/null; then
		espeak-ng -v ja -s 140 -w "$TMP/line.wav" "こんにちは" 2>/dev/null
		"$BIN/iface-align" -t <(echo こんにちは) "$TMP/line.wav" | "$BIN/iface-visemes" | "$BIN/iface-stylize" --wav "$TMP/line.wav" >"$TMP/espeak.keys" || exit 1
		echo "== espeak (mouths vary with espeak-ng's voice)"
		for f in tsv json xml; do "$x" -f rhubarb-$f --min-frames 2 -o "$TMP/espeak.$f" "$TMP/espeak.keys" || exit 1; done
		node "$r" "$TMP/espeak.tsv" "$TMP/espeak.json" "$TMP/espeak.xml" GHX 2 24 "" >"$TMP/espeak.out" || exit 1
		sed 's/=.*/=…/' "$TMP/espeak.out"
	else
		echo "== espeak (mouths vary with espeak-ng's voice)"; echo "cues=…"
	fi
} >"$TMP/rhubarb.out" 2>&1 || { cat "$TMP/rhubarb.out"; exit 1; }
if [ "${REGEN:-0}" = 1 ]; then cp "$TMP/rhubarb.out" "$TESTS/export/rhubarb.golden"; fi
diff -u "$TESTS/export/rhubarb.golden" "$TMP/rhubarb.out"
