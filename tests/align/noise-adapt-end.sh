# iface-align's noise adaptation keeps the end of a sentence whose last
# morae are weak (issue 16, "end-cut"): a Common Voice sentence of
# ../shared ending in "...kimashita" (a devoiced "shi", a falling "ta"),
# under pink noise over the whole recording (sox, repeatable), is aligned
# with its end where the clean recording's alignment has it: the end
# silence starts within 250 ms of the clean one's and no vowel is more than
# 250 ms off.  Two takes: the recording as it is at 5 dB, and the same with
# its last 1.7 s (from 7.0 s) 6 dB weaker at 10 dB.  Before the quiet
# frames had to lie in a stretch of quiet (noiseadapt.h, step 1), the
# weak frames among the line's loud ones were taken as the take's noise,
# the end silence learnt them and took the last 0.9 s of the line in both
# takes (end silence from 7.04 s against 7.93 s, six vowels gross).
[ -n "$SHARED" ] || { echo "needs ../shared"; exit 77; }
command -v sox >/dev/null || { echo "needs sox"; exit 77; }
set -e
export SOX_OPTS="-R -D"
wav=$SHARED/data/speech/ja/cv-38864552.wav
[ -f "$wav" ] || { echo "needs $wav"; exit 77; }
ph=$("$BIN/iface-g2p" "${wav%.wav}.txt" | tr '\n' ' ')
d=$(soxi -D "$wav")
rms() { sox "$1" -n trim "$2" "$3" stats 2>&1 | awk '/RMS lev dB/ { print $4 }'; }
sox -n -r 16000 -c 1 -b 16 "$TMP/pink.wav" synth "$d" pinknoise
sox "$wav" "$TMP/head.wav" trim 0 7.0
sox "$wav" "$TMP/end.wav" trim 7.0
sox "$TMP/end.wav" "$TMP/end-weak.wav" gain -6
sox "$TMP/head.wav" "$TMP/end-weak.wav" "$TMP/weak.wav"
# take NAME LINE SNR: NAME-take.wav, the line and the noise, SNR dB apart over the speech (1.0 to 7.9 s)
take() {
	local v
	v=$(awk -v s="$(rms "$wav" 1.0 6.9)" -v n="$(rms "$TMP/pink.wav" 0 "$d")" -v snr="$3" \
		'BEGIN { printf "%.4f", 10 ^ ((s - n - snr) / 20) }')
	sox -m -v 1 "$2" -v "$v" "$TMP/pink.wav" -b 16 "$TMP/$1-take.wav"
}
take plain "$wav" 5
take weak "$TMP/weak.wav" 10
silE() { awk '$3 == "silE" { print $1 }' "$1"; }
for t in plain weak; do
	line=$wav
	[ $t = weak ] && line=$TMP/weak.wav
	"$BIN/iface-align" -q --no-noise-adapt -p "$ph" "$line" >"$TMP/$t.clean"
	"$BIN/iface-align" -q -p "$ph" "$TMP/$t-take.wav" >"$TMP/$t.adapted"
	grep -q '^# noise_adapt=silence+energy rounds=[12] ' "$TMP/$t.adapted"
	gross=$("$BIN/iface-syncscore" -d "$TMP/$t.clean" "$TMP/$t.adapted" |
		awk 'NF == 4 && $1 != "vowels" { if ($3 == "-" || $3 > 250 || $3 < -250) g++ } END { print g + 0 }')
	echo "$t: end silence from $(silE "$TMP/$t.adapted") s (clean $(silE "$TMP/$t.clean") s), $gross vowels gross"
	awk -v a="$(silE "$TMP/$t.adapted")" -v c="$(silE "$TMP/$t.clean")" -v g="$gross" \
		'BEGIN { e = a - c; exit !(a != "" && e > -0.25 && e < 0.25 && g == 0) }'
done
