# bad-input.sh - what iface-render refuses: one line on stderr, exit 2, and
# no output file (not even a temporary one) left behind.  A missing texture
# is only a warning: the material colour is used.
set -u
K=$TESTS/render/face.keys
F=$TESTS/fixtures/face
status=0
out=$TMP/out
expect() {  # substring of the message, arguments...
	local want=$1; shift
	rm -rf "$out"; mkdir -p "$out"
	"$BIN/iface-render" -q --size 32x24 "$@" >"$TMP/stdout" 2>"$TMP/stderr" <"${STDIN:-$K}"
	local st=$? lines
	lines=$(wc -l <"$TMP/stderr")
	if [ $st != 2 ] || [ "$lines" != 1 ] || ! grep -q -- "$want" "$TMP/stderr"; then
		echo "FAIL '$want': exit $st, $lines lines: $(cat "$TMP/stderr")"; status=1
	fi
	if [ -n "$(ls -A "$out")" ] || [ -s "$TMP/stdout" ]; then
		echo "FAIL '$want': output left: $(ls -A "$out")"; status=1
	fi
}
copy() { rm -rf "$TMP/$1"; cp -r "$F" "$TMP/$1"; }

expect "no such character folder" -c "$TMP/nowhere" -o "$out/x.png"
copy count; echo "v 0 0 0" >>"$TMP/count/a.obj"
expect "vertices, but" -c "$TMP/count" -o "$out/x.png"
copy manifold; grep -m1 '^f ' "$F/neutral.obj" >"$TMP/f"; cat "$TMP/f" "$TMP/f" >>"$TMP/manifold/neutral.obj"
expect "non-manifold" -c "$TMP/manifold" -o "$out/x.png"
copy empty; echo "# nothing" >"$TMP/empty/neutral.obj"
expect "empty mesh" -c "$TMP/empty" -o "$out/x.png"
printf 'hello\n' >"$TMP/bad.keys"
STDIN=$TMP/bad.keys expect "iface-keys" -c "$F" -o "$out/x.png"
printf '# iface-keys 1\n# shapes A X\n0 0 0 sil\n' >"$TMP/x.keys"
STDIN=$TMP/x.keys expect "shape 'X'" -c "$F" -o "$out/x.png"
expect "cannot write" -c "$F" -o "$out/no/such/dir/x.png" --end 0
chmod 555 "$out"; [ "$(id -u)" = 0 ] || expect "cannot write" -c "$F" -o "$out/x.mp4"; chmod 755 "$out"
expect "cannot write" -c "$F" -o "/proc/x.mp4"
expect "pattern" -c "$F" -o "$out/x.png" --end 1
expect "unknown output" -c "$F" -o "$out/x.xyz"
expect "--size" -c "$F" -o "$out/x.png" --size 0x0
expect "--size" -c "$F" -o "$out/x.png" --size 100000x100000
expect "--size" -c "$F" -o "$out/x.png" --size 64
expect "--size" -c "$F" -o "$out/x.png" --size 64x48junk
expect "not a whole number" -c "$F" -o "$out/x.png" --fps 29.97
expect "not a whole number" -c "$F" -o "$out/x.png" --samples 1.5
expect "no expression 'wink'" -c "$F" -o "$out/x.png" --expression wink
copy far; sed -i '0,/^v /s/^v .*/v 1e39 0 0/' "$TMP/far/neutral.obj"
expect "beyond the largest coordinate" -c "$TMP/far" -o "$out/x.png" --end 0
copy fields; printf 'newmtl many\nd%s 1\n' "$(printf ' 0%.0s' $(seq 70))" >>"$TMP/fields/face.mtl"
expect "more than 64 fields" -c "$TMP/fields" -o "$out/x.png" --end 0
expect "no mouth shape for the vowel O" -c "$TESTS/fixtures/gltf/quad-no-oh.gltf" -o "$out/x.png" --end 0

# a missing texture: a warning, and the picture in the material colour
copy tex; rm "$TMP/tex/skin.png"
"$BIN/iface-render" -q --size 32x24 -c "$TMP/tex" -o "$out/t.png" --end 0 <"$K" 2>"$TMP/stderr"
st=$?
if [ $st != 0 ] || ! grep -q "warning: .*skin.png" "$TMP/stderr" || [ ! -f "$out/t.png" ]; then
	echo "FAIL missing texture: exit $st: $(cat "$TMP/stderr")"; status=1
fi

# map_Kd's options before the file name, 16 fields and more: the last one
# is the texture (it was read from past the fields split), the picture the
# same as with a plain map_Kd line
copy options; sed -i 's/^map_Kd skin.png$/map_Kd -s 1 1 1 -o 0 0 0 -bm 1 -clamp on -blendu on -blendv on skin.png/' "$TMP/options/face.mtl"
grep -q 'blendv on skin.png' "$TMP/options/face.mtl" || { echo "FAIL: face.mtl has no 'map_Kd skin.png' line"; status=1; }
"$BIN/iface-render" -q --size 32x24 -c "$TMP/options" -o "$out/o.png" --end 0 <"$K" 2>"$TMP/stderr"
st=$?
"$BIN/iface-render" -q --size 32x24 -c "$F" -o "$out/p.png" --end 0 <"$K" 2>/dev/null
if [ $st != 0 ] || [ -s "$TMP/stderr" ] || ! cmp -s "$out/o.png" "$out/p.png"; then
	echo "FAIL map_Kd with options: exit $st: $(cat "$TMP/stderr")"; status=1
fi

# Ctrl-C in the middle of an .mp4: nothing left
# (a background job of a script starts with SIGINT ignored: give it back its
# default, as a terminal's Ctrl-C finds it; timeout is the safety net)
timeout -s KILL 300 env --default-signal=INT "$BIN/iface-render" -q --size 320x240 -c "$F" -o "$out/int.mp4" --end 600 <"$K" 2>/dev/null &
pid=$!
for i in $(seq 100); do ls "$out" | grep -q 'int.mp4.tmp' && break; sleep 0.2; done
sleep 0.5
kill -INT $pid
wait $pid
st=$?
[ $st != 0 ] && [ -z "$(ls -A "$out" | grep int)" ] || { echo "FAIL interrupt: exit $st, left $(ls -A "$out")"; status=1; }
exit $status
