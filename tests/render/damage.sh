# damage.sh - drawing only what changed (the rectangle around what the
# changed weights move), with one renderer thread or several, gives the same
# frames, byte for byte, as drawing every frame whole (IFACE_RENDER_FULL=1):
# the woman (mouth, blink) and the textured "face" fixture with an
# expression, multisampled and not, opaque and transparent.
set -u
K=$TESTS/render/face.keys
status=0
same() {  # name, render options...
	local name=$1; shift
	IFACE_RENDER_FULL=1 "$BIN/iface-render" -q --threads 1 "$@" -o - <"$K" >"$TMP/$name.full" ||
		{ echo "FAIL $name: the whole-frame render failed"; status=1; return; }
	for t in 1 2; do
		"$BIN/iface-render" -q --threads $t "$@" -o - <"$K" >"$TMP/$name.$t" ||
			{ echo "FAIL $name: render with $t threads failed"; status=1; continue; }
		cmp -s "$TMP/$name.full" "$TMP/$name.$t" ||
			{ echo "FAIL $name: $t threads, damage only, differs from whole frames"; status=1; }
	done
}
# the keys arriving late (a pipeline): the renderers are opened and draw the
# character at rest (its expression, the first frame's blink) while they
# wait, and the frames after that redraw only what differs from it
primed() {  # name, threads, render options...
	local name=$1 t=$2 waited; shift 2
	IFACE_RENDER_FULL=1 "$BIN/iface-render" -q --threads 1 "$@" -o - <"$K" >"$TMP/$name.full" ||
		{ echo "FAIL $name: the whole-frame render failed"; status=1; return; }
	for wait in 1.5 5; do   # (until it did wait for the keys)
		{ sleep $wait; cat "$K"; } | "$BIN/iface-render" -v -q --threads $t "$@" -o - >"$TMP/$name.$t" 2>"$TMP/$name.err" ||
			{ echo "FAIL $name: render with $t threads failed: $(cat "$TMP/$name.err")"; status=1; return; }
		waited=$(sed -n 's/.*then the keys \([0-9]*\) ms.*/\1/p' "$TMP/$name.err")
		[ "${waited:-0}" -gt 0 ] && break
	done
	cmp -s "$TMP/$name.full" "$TMP/$name.$t" ||
		{ echo "FAIL $name: $t threads, keys late (waited ${waited:-?} ms), differs from whole frames"; status=1; }
}
primed woman-late 2 -c "$TESTS/../characters/woman" --size 320x180 --start 1.85 --end 2.2 --fps 60
primed face-late 1 -c "$TESTS/fixtures/face" --size 160x120 --start 0.5 --end 1.5 --expression joy:0.5 --samples 1
# 1.5 to 2.3 s: the mouth moves (keys at 1 and 2 s), a blink (1.8 s), then
# nothing changes; at least 48 frames, so that 2 threads use 2 renderers
same woman -c "$TESTS/../characters/woman" --size 320x180 --start 1.5 --end 2.3 --fps 60
same woman-1x -c "$TESTS/../characters/woman" --size 320x180 --start 1.7 --end 2.1 --fps 120 --samples 1 --transparent
same face -c "$TESTS/fixtures/face" --size 160x120 --start 0.5 --end 2.3 --expression joy:0.5
exit $status
