# silence.sh - what the viewer sees of a line's silences (issue 21): a
# line with a 0.6 s lead-in, a pause and a closing silence (with a blink in
# it) goes through iface-visemes (defaults: lead 40 ms, release 80 ms,
# two-frame minimum hold) and iface-stylize (Cut 10, Power 30, Decay 30 on
# a recording), then iface-render; every frame inside a silence, farther
# than the lead and the release from the sound, equals pixel for pixel the
# same frame of the face at rest (a key stream with no opening: the same
# blinks), with and without an expression; the frames at the onsets of the
# two vowels are not the face at rest.  The same line keyed as before hold
# keys (a table whose silence rows are zeros) must fail the lead-in check,
# or the check would prove nothing.
set -u
F=$TESTS/fixtures/face
R="$BIN/iface-render -q -c $F --size 64x48 --samples 1 --end 2.2"
cat >"$TMP/line.phonemes" <<'EOF'
# iface-phonemes 1
0.000 0.600 silB
0.600 0.800 a
0.800 1.200 sp
1.200 1.400 i
1.400 2.200 silE
EOF
# the recording: a tone while the vowels sound
sox -n -r 16000 -c 1 -b 16 "$TMP/quiet.wav" trim 0 0.6
sox -n -r 16000 -c 1 -b 16 "$TMP/tone.wav" synth 0.2 sine 220 gain -6
sox -n -r 16000 -c 1 -b 16 "$TMP/pause.wav" trim 0 0.4
sox -n -r 16000 -c 1 -b 16 "$TMP/end.wav" trim 0 0.8
sox "$TMP/quiet.wav" "$TMP/tone.wav" "$TMP/pause.wav" "$TMP/tone.wav" "$TMP/end.wav" "$TMP/line.wav" ||
	{ echo "sox failed"; exit 1; }
printf '# iface-keys 1\n# shapes A I U E O\n0.000 0 0 0 0 0 sil\n' >"$TMP/rest.keys"

header=0 size=$((64 * 48 * 3 / 2 + 6))   # 4:2:0 planes after "FRAME\n"
same_frame() {  # y4m y4m n: frame n of both is the same, byte for byte
	local at=$((header + $3 * size))
	cmp -s -i $at:$at -n $size "$1" "$2"
}
status=0
check() {  # name rest keys render-options...: rest names the render at rest with those options
	local name=$1 rest=$2 keys=$3 n bad=""; shift 3
	$R "$@" -o - <"$keys" >"$TMP/$name.y4m" || { echo "FAIL $name: render failed"; status=1; return; }
	[ -f "$TMP/$rest.y4m" ] || $R "$@" -o - <"$TMP/rest.keys" >"$TMP/$rest.y4m" ||
		{ echo "FAIL $name: render at rest failed"; status=1; return; }
	header=$(head -1 "$TMP/$name.y4m" | wc -c)
	# frames n/30 inside [0, 0.56], [0.88, 1.16] and [1.48, 2.2)
	for n in $(seq 0 16) $(seq 27 34) $(seq 45 65); do
		same_frame "$TMP/$name.y4m" "$TMP/$rest.y4m" $n || bad="$bad $n"
	done
	[ -z "$bad" ] || { echo "FAIL $name: frames inside silences differ from the face at rest:$bad"; status=1; }
	for n in 18 36; do   # 0.6 s and 1.2 s: the vowels' onsets
		same_frame "$TMP/$name.y4m" "$TMP/$rest.y4m" $n &&
			{ echo "FAIL $name: frame $n, a vowel's onset, is the face at rest"; status=1; }
	done
}
"$BIN/iface-visemes" "$TMP/line.phonemes" >"$TMP/raw.keys" &&
	"$BIN/iface-stylize" --cut 10 --power 30 --decay 30 -c "$F" --wav "$TMP/line.wav" "$TMP/raw.keys" >"$TMP/styled.keys" ||
	{ echo "FAIL: iface-visemes | iface-stylize"; exit 1; }
check raw rest "$TMP/raw.keys"
check styled rest "$TMP/styled.keys"
check styled-joy rest-joy "$TMP/styled.keys" --expression joy:0.7

# keyed once, as before hold keys: the mouth creeps open in the lead-in
sed 's/[[:space:]]silence$/ 0 0 0 0 0/' "$TESTS/../characters/visemes.table" >"$TMP/once.table"
"$BIN/iface-visemes" -m "$TMP/once.table" "$TMP/line.phonemes" >"$TMP/once.keys"
$R -o - <"$TMP/once.keys" >"$TMP/once.y4m"
header=$(head -1 "$TMP/once.y4m" | wc -c)
same_frame "$TMP/once.y4m" "$TMP/rest.y4m" 9 &&
	{ echo "FAIL: keyed once, frame 9 (0.3 s, in the lead-in) is the face at rest: the check cannot fail"; status=1; }
exit $status
