# tests/denoise/length.sh - the output is a 16 kHz mono WAV of the input's
# duration (round(samples * 16000 / rate) samples) for any rate and channel
# count (8 and 96 kHz resampled, stereo downmixed), short inputs included,
# and the same input gives the same bytes twice (seeded).
. "$TESTS/denoise/lib.bash"

speech base.wav "あいうえお"
for spec in "16000 1" "8000 1" "22050 1" "44100 2" "96000 1" "48000 6"; do
	set -- $spec
	sox base.wav -r $1 -c $2 in.wav
	n=$(soxi -s in.wav)
	want=$(awk -v n=$n -v r=$1 'BEGIN { printf "%.0f", n * 16000 / r }')
	for m in pf logmmse; do
		"$BIN/iface-denoise" -m $m in.wav >out.wav || fails=$((fails + 1))
		check "$m $1 Hz x$2 length" "$(soxi -s out.wav)" '==' "$want"
		check "$m $1 Hz x$2 rate" "$(soxi -r out.wav)" '==' 16000
		check "$m $1 Hz x$2 channels" "$(soxi -c out.wav)" '==' 1
	done
done
for n in 1 159 160 161 479 480 481 16001; do
	sox -R -D -r 16000 -n -b 16 -c 1 short.wav synth ${n}s whitenoise vol 0.1
	"$BIN/iface-denoise" short.wav >out.wav || fails=$((fails + 1))
	check "$n samples in, samples out" "$(soxi -s out.wav)" '==' $n
done
# from a pipe, and -o, and deterministic
sox base.wav -t wav - | "$BIN/iface-denoise" - >a.wav || fails=$((fails + 1))
"$BIN/iface-denoise" -o b.wav base.wav || fails=$((fails + 1))
check "stdin and -o give the same bytes" "$(cmp -s a.wav b.wav && echo 1 || echo 0)" '==' 1
# a stereo file whose channels cancel is silence
sox -R -D -n -r 16000 -b 16 -c 2 anti.wav synth 1 sine 440 vol 0.5 remix 1 1v-1
"$BIN/iface-denoise" anti.wav >out.wav || fails=$((fails + 1))
check "cancelling stereo gives silence (peak dB)" "$(sox out.wav -n stats 2>&1 | awk '/Pk lev/ { print $4 == "-inf" ? -999 : $4 }')" '<' -80
finish
