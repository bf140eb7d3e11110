# tests/denoise/known-noise.sh - iface-denoise --known-noise: the ceiling
# of the particle filter's speech estimate.  Given the noise of a mix of
# speech and a noise that switches on halfway (white, then white and hum),
# the output does not depend on the filter's seed; clean speech given a
# silent noise keeps its level (within 1 dB); noise alone given as its own noise
# is taken down by 15 dB or more; the output has the input's length; a
# noise of another length, or --known-noise with logmmse, is refused with
# one line and exit status 2, and so are --known-span without --known-noise
# and a fraction of a millisecond; --known-span 50 is the default, 0 is not.
. "$TESTS/denoise/lib.bash"

speech clean.wav "きょうはいいてんきですね。あしたもはれるでしょう。"
len=$(soxi -D clean.wav)
half=$(awk -v l="$len" 'BEGIN { print l / 2 }')
sox -n -r 16000 -b 16 white.wav synth "$len" whitenoise vol 0.03
sox -n -r 16000 -b 16 hum.wav synth "$half" sine 150 sine 450 sine 1200 remix 1-3 vol 0.1 pad "$half"@0
sox -m white.wav hum.wav -e floating-point -b 32 noise.wav trim 0 "$len"
sox -m clean.wav noise.wav -e floating-point -b 32 mix.wav
n=$(soxi -s mix.wav)
[ "$(soxi -s noise.wav)" = "$n" ] || { echo "FAIL the test's noise is not as long as its mix"; exit 1; }
"$BIN/iface-denoise" --known-noise noise.wav mix.wav >known.wav || fails=$((fails + 1))
check "known-noise output samples" "$(soxi -s known.wav)" '==' "$n"
silence zero.wav "$len"
sox zero.wav zero16k.wav trim 0 "${n}s"
"$BIN/iface-denoise" -N zero16k.wav clean.wav >out.wav || fails=$((fails + 1))
check "clean speech, silent known noise: level change dB" "$(awk -v a="$(rms_db clean.wav)" -v b="$(rms_db out.wav)" 'BEGIN { d = a - b; print d < 0 ? -d : d }')" '<=' 1
"$BIN/iface-denoise" -N noise.wav -s 7 mix.wav >seed7.wav || fails=$((fails + 1))
check "known noise: the seed changes nothing" "$(cmp -s known.wav seed7.wav && echo 1 || echo 0)" '==' 1
"$BIN/iface-denoise" -N noise.wav noise.wav >out.wav || fails=$((fails + 1))
check "noise alone, known: attenuation dB" "$(awk -v a="$(rms_db noise.wav)" -v b="$(rms_db out.wav)" 'BEGIN { print a - b }')" '>=' 15
"$BIN/iface-denoise" -N noise.wav --known-span 50 mix.wav >span50.wav || fails=$((fails + 1))
check "--known-span 50 is the default" "$(cmp -s known.wav span50.wav && echo 1 || echo 0)" '==' 1
"$BIN/iface-denoise" -N noise.wav --known-span 0 mix.wav >span0.wav || fails=$((fails + 1))
check "--known-span 0 (the noise of each frame) changes the output" "$(cmp -s known.wav span0.wav && echo 0 || echo 1)" '==' 1
check "--known-span 0 output samples" "$(soxi -s span0.wav)" '==' "$n"
sox noise.wav short.wav trim 0 1
for args in "-N short.wav mix.wav" "-m logmmse -N noise.wav mix.wav" "--known-span 100 mix.wav" "-N noise.wav --known-span 2.5 mix.wav"; do
	"$BIN/iface-denoise" $args >out.wav 2>err.txt
	check "'$args': exit status" $? '==' 2
	check "'$args': one line on stderr" "$(wc -l <err.txt)" '==' 1
	check "'$args': nothing on stdout" "$(wc -c <out.wav)" '==' 0
	echo "  $(cat err.txt)"
done
finish
