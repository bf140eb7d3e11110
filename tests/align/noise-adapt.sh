# iface-align's noise adaptation (lib/asr/noiseadapt.h, on by default in
# forced alignment): a booth-shaped take, the segmentation kit's sample with
# 1.2 s of babble before it and 1.0 s after (three espeak-ng talkers in
# English, French and German, 5 dB under the line over its speech), is
# aligned with its speech where it is: the first vowel within the lip-sync
# window of the clean alignment's (shifted by the lead-in) and no vowel in
# the lead-in.  Without it (--no-noise-adapt) the first vowel goes 0.8 s
# early, into the babble: so the test fails when the adaptation is broken.
# Also: the meta line; none with --no-noise-adapt, nor in free mode by
# default; --noise-adapt in free mode; a Sphinx model is named and not
# adapted; clean speech keeps its vowels where they were (the kit's sample,
# every vowel within 20 ms); bad input (all noise, all silence, speech from
# the first sample) gives one line or a valid stream, never a crash.
# The monophone model shows it (-m mono): the triphone model, the default,
# finds the line in this take even unadapted, and is checked adapted.
[ -n "$SHARED" ] || { echo "needs ../shared"; exit 77; }
command -v espeak-ng >/dev/null && command -v sox >/dev/null || { echo "needs espeak-ng and sox"; exit 77; }
set -e
export SOX_OPTS="-R -D"
wav=$SHARED/data/speech/ja/segkit-sample.wav
ph='ky o: w a | i i t e N k i d a'
espeak-ng -v en -s 170 -w "$TMP/en.wav" "the quick brown fox jumps over the lazy dog while the band plays on and on"
espeak-ng -v fr -s 170 -w "$TMP/fr.wav" "le petit chat dort sur le canape pendant que nous parlons de tout et de rien"
espeak-ng -v de -s 170 -w "$TMP/de.wav" "heute abend gehen wir alle zusammen ins kino und danach essen wir etwas"
for l in en fr de; do sox "$TMP/$l.wav" -r 16000 "$TMP/$l-16.wav"; done
sox -m "$TMP/en-16.wav" "$TMP/fr-16.wav" "$TMP/de-16.wav" "$TMP/babble.wav"
# the take: 1.2 s of babble, the line (its speech from 0.23 to 1.6 s), 1.0 s
rms() { sox "$1" -n trim "$2" "$3" stats 2>&1 | awk '/RMS lev dB/ { print $4 }'; }
# the lead-in and tail hold the recording's own room tone (its first 0.18 s,
# forwards and backwards), as in a real take, under the babble
sox "$wav" "$TMP/bg.wav" trim 0 0.18
sox "$TMP/bg.wav" "$TMP/bgr.wav" reverse
sox "$TMP/bg.wav" "$TMP/bgr.wav" "$TMP/bg2.wav"
sox "$TMP/bg2.wav" "$TMP/lead.wav" repeat 4 trim 0 1.2
sox "$TMP/bg2.wav" "$TMP/tail.wav" repeat 3 trim 0 1.0
sox "$TMP/lead.wav" "$wav" "$TMP/tail.wav" "$TMP/line.wav"
d=$(soxi -D "$TMP/line.wav")
sox "$TMP/babble.wav" "$TMP/noise.wav" trim 0.5 "$d"
v=$(awk -v s="$(rms "$TMP/line.wav" 1.43 1.37)" -v n="$(rms "$TMP/noise.wav" 1.43 1.37)" 'BEGIN { printf "%.4f", 10 ^ ((s - n - 5) / 20) }')
sox -m -v 1 "$TMP/line.wav" -v "$v" "$TMP/noise.wav" -b 16 "$TMP/take.wav"
"$BIN/iface-align" -q -m mono --no-noise-adapt -p "$ph" "$wav" >"$TMP/clean"
awk '/^#/ { print; next } { printf "%.3f %.3f %s\n", ($1 == 0 ? 0 : $1 + 1.2), $2 + 1.2, $3 }' "$TMP/clean" >"$TMP/ref"
first_error() { "$BIN/iface-syncscore" -d "$TMP/ref" "$1" | awk 'NR == 1 { print $3 + 0 }'; }
earliest() { "$BIN/iface-syncscore" -d "$TMP/ref" "$1" | awk '$2 != "-" && (m == "" || $2 < m) { m = $2 } END { print m }'; }
"$BIN/iface-align" -q -m mono -p "$ph" "$TMP/take.wav" >"$TMP/adapted"
"$BIN/iface-align" -q -m mono --no-noise-adapt -p "$ph" "$TMP/take.wav" >"$TMP/plain"
"$BIN/iface-align" -q -p "$ph" "$TMP/take.wav" >"$TMP/adapted-tri"
echo "first vowel: $(first_error "$TMP/adapted") ms adapted, $(first_error "$TMP/plain") ms without; earliest vowel $(earliest "$TMP/adapted") s"
awk -v e="$(first_error "$TMP/adapted")" -v t="$(earliest "$TMP/adapted")" 'BEGIN { exit !(e >= -125 && e <= 45 && t >= 1.2) }'
awk -v e="$(first_error "$TMP/plain")" 'BEGIN { exit !(e < -250) }'
awk -v e="$(first_error "$TMP/adapted-tri")" -v t="$(earliest "$TMP/adapted-tri")" 'BEGIN { exit !(e >= -125 && e <= 45 && t >= 1.2) }'
grep -q '^# noise_adapt=silence+energy rounds=2 frames=[0-9]* components=4 weight=0.50 energy=1.00$' "$TMP/adapted"
! grep -q '^# noise_adapt=' "$TMP/plain"
# clean speech: the vowels stay
"$BIN/iface-align" -q -m mono -p "$ph" "$wav" >"$TMP/clean-adapted"
"$BIN/iface-syncscore" -d "$TMP/clean" "$TMP/clean-adapted" | awk 'NF == 4 { e = $3 < 0 ? -$3 : $3; if ($3 == "-" || e > 20) bad = 1 } END { exit bad }'
# free mode: off by default, on when asked
! "$BIN/iface-align" --free "$wav" | grep -q '^# noise_adapt='
"$BIN/iface-align" --free --noise-adapt "$wav" | grep -q '^# noise_adapt=silence+energy rounds='
# bad input: all noise, all silence, speech from the first sample
sox "$TMP/babble.wav" -b 16 "$TMP/noise-only.wav" trim 0 3
"$BIN/iface-align" -q -p "$ph" "$TMP/noise-only.wav" >"$TMP/o1"
grep -q '^0.000 ' "$TMP/o1"
sox -n -r 16000 -c 1 -b 16 "$TMP/silent.wav" trim 0 3
set +e
"$BIN/iface-align" -q -p "$ph" "$TMP/silent.wav" >"$TMP/o2" 2>"$TMP/e2"
s=$?
set -e
[ $s = 2 ] && [ "$(wc -l <"$TMP/e2")" = 1 ] && grep -q 'silent' "$TMP/e2"
sox "$wav" -b 16 "$TMP/cut.wav" trim 0.23
"$BIN/iface-align" -q -p "$ph" "$TMP/cut.wav" >"$TMP/o3"
[ "$(grep -vc '^#' "$TMP/o3")" -ge 13 ]
sphinx=/usr/share/pocketsphinx/model/en-us/en-us
if [ -f "$sphinx/mdef" ]; then
	"$BIN/iface-align" --noise-adapt --lang en --text "hello world" "$wav" 2>"$TMP/err" >"$TMP/en"
	grep -q 'has no Gaussians of its own (CMU Sphinx): not adapted' "$TMP/err"
	! grep -q '^# noise_adapt=' "$TMP/en"
fi
