# iface-align's speech-span prior (lib/asr/speechspan.h, on by default in
# forced alignment): booth-shaped takes of a real line (the last phrase of
# cv-38852485, 2.2 s) with 1.2 s of babble before it and 1.0 s after, the
# babble being the three other Common Voice talkers summed, 10 dB under
# the line over its speech.  In the first pass (--no-noise-adapt) the
# prior keeps the first vowel within the lip-sync window of the clean
# alignment's, where without it (--no-speech-span) it goes 300 ms early,
# into the babble (the babble from 3 s into each talker's recording): so
# the test fails when the cue is broken.  With the default (noise adaptation
# too) no vowel is off by more than 250 ms, on two takes (the babble from
# 3 and from 0.5 s into each talker's recording).  Also: the clean line
# aligns the same with and without it (every vowel within 10 ms); bad input (babble alone, speech
# from the first sample, a take padded with 12 s of digital silence) gives
# a valid stream, never a crash.
[ -n "$SHARED" ] || { echo "needs ../shared"; exit 77; }
command -v sox >/dev/null || { echo "needs sox"; exit 77; }
set -e
export SOX_OPTS="-R -D"
S=$SHARED/data/speech/ja
ph='i q t a i d o: sh i t a n o k a t o t a z u n e t a'
rms() { sox "$1" -n trim "$2" "$3" stats 2>&1 | awk '/RMS lev dB/ { print $4 }'; }
sox "$S/cv-38852485.wav" -r 16000 -c 1 "$TMP/cut.wav" trim 6.843 =9.027
sox "$TMP/cut.wav" "$TMP/line.wav" pad 1.2 1.0
d=$(soxi -D "$TMP/line.wav")
"$BIN/iface-align" -q --no-noise-adapt --no-speech-span -p "$ph" "$TMP/line.wav" >"$TMP/ref"
# the babble from OFFSET s into each talker: TMP/take-OFFSET.wav
take() {
	local i=0
	for c in "$S/cv-38833628.wav" "$S/cv-38864552.wav" "$S/cv-38898180.wav"; do
		i=$((i + 1))
		sox "$c" -r 16000 -c 1 "$TMP/t$i.wav" trim "$1"
		sox "$TMP/t$i.wav" "$TMP/t${i}r.wav" repeat 3 trim 0 "$d" 2>/dev/null
		sox "$TMP/t${i}r.wav" "$TMP/t${i}n.wav" norm -20
	done
	sox -m "$TMP/t1n.wav" "$TMP/t2n.wav" "$TMP/t3n.wav" "$TMP/babble-$1.wav"
	local v
	v=$(awk -v s="$(rms "$TMP/line.wav" 1.2 2.18)" -v n="$(rms "$TMP/babble-$1.wav" 0 "$d")" 'BEGIN { printf "%.4f", 10 ^ ((s - n - 10) / 20) }')
	sox -m -v 1 "$TMP/line.wav" -v "$v" "$TMP/babble-$1.wav" -b 16 "$TMP/take-$1.wav"
}
# vowels more than 250 ms off (or unpaired) against the clean alignment
gross() { "$BIN/iface-syncscore" -d "$TMP/ref" "$1" | awk 'NF == 4 && $1 != "vowels" { if ($3 == "-" || $3 > 250 || $3 < -250) g++ } END { print g + 0 }'; }
# the first vowel's error (ms) against the clean alignment
first_error() { "$BIN/iface-syncscore" -d "$TMP/ref" "$1" | awk 'NF == 4 && $1 != "vowels" { print $3 + 0; exit }'; }
take 3
take 0.5
"$BIN/iface-align" -q --no-noise-adapt -p "$ph" "$TMP/take-3.wav" >"$TMP/prior"
"$BIN/iface-align" -q --no-noise-adapt --no-speech-span -p "$ph" "$TMP/take-3.wav" >"$TMP/plain"
echo "first pass: first vowel $(first_error "$TMP/prior") ms with the prior, $(first_error "$TMP/plain") ms without"
awk -v e="$(first_error "$TMP/prior")" 'BEGIN { exit !(e >= -125 && e <= 45) }'
awk -v e="$(first_error "$TMP/plain")" 'BEGIN { exit !(e < -250) }'
for o in 3 0.5; do
	"$BIN/iface-align" -q -p "$ph" "$TMP/take-$o.wav" >"$TMP/default-$o"
	echo "default, babble from $o s: $(gross "$TMP/default-$o") gross"
	[ "$(gross "$TMP/default-$o")" = 0 ]
done
# the clean line: the same vowels with and without the prior
"$BIN/iface-align" -q -p "$ph" "$TMP/line.wav" >"$TMP/clean-on"
"$BIN/iface-align" -q --no-speech-span -p "$ph" "$TMP/line.wav" >"$TMP/clean-off"
"$BIN/iface-syncscore" -d "$TMP/clean-off" "$TMP/clean-on" |
	awk 'NF == 4 && $1 != "vowels" { e = $3 < 0 ? -$3 : $3; if ($3 == "-" || e > 10) bad = 1; n++ } END { exit bad || n != 13 }'
# bad input: babble alone, speech from the first sample, digital silence
# after the line (a silent take is refused before any prior: noise-adapt.sh)
sox "$TMP/babble-3.wav" -b 16 "$TMP/noise-only.wav" trim 0 3
"$BIN/iface-align" -q -p "$ph" "$TMP/noise-only.wav" >"$TMP/o1"
grep -q '^0.000 ' "$TMP/o1"
# (the line from its first phone's start in the clean alignment)
from=$(awk '!/^#/ && $3 != "silB" { print $1 - 1.2; exit }' "$TMP/ref")
sox "$TMP/cut.wav" "$TMP/first.wav" trim "$from"
"$BIN/iface-align" -q -p "$ph" "$TMP/first.wav" >"$TMP/o3"
[ "$(grep -v '^#' "$TMP/o3" | head -1 | cut -d' ' -f3)" = i ]
sox "$TMP/cut.wav" "$TMP/padded.wav" pad 0 12
"$BIN/iface-align" -q -p "$ph" "$TMP/padded.wav" >"$TMP/o4" 2>/dev/null
"$BIN/iface-align" -q --no-speech-span -p "$ph" "$TMP/padded.wav" >"$TMP/o5" 2>/dev/null
# (its room tone is not taken for a line 12 s of zeros louder than the
# noise: the phones end where they end without the prior, within 30 ms)
end() { awk '!/^#/ && $3 != "silE" { e = $2 } END { print e }' "$1"; }
awk -v a="$(end "$TMP/o4")" -v b="$(end "$TMP/o5")" 'BEGIN { d = a - b; exit !(d < 0.03 && d > -0.03) }'
echo ok
