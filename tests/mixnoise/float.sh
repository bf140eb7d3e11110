# --float writes the mix unscaled in 32-bit float, and --noise-out the
# noise as it was added: a loud tone plus noise at 0 dB goes over full
# scale (no 16-bit file could hold it), the float mix keeps it, and mix
# minus tone is the noise file to float precision.  (The samples are read
# by ffmpeg as raw floats: sox clips floats at full scale when it reads.)
set -e
command -v sox >/dev/null && command -v ffmpeg >/dev/null || { echo "needs sox and ffmpeg"; exit 77; }
sox -n -r 16000 -b 16 -c 1 "$TMP/tone.wav" synth 1 sine 440 vol 0.9
sox -n -r 16000 -b 16 -c 1 "$TMP/noise.wav" synth 2 whitenoise vol 0.5
samples() { ffmpeg -v error -i "$1" -f f32le - | od -A n -v -t f4 -w4; }
"$BIN/iface-mixnoise" -n "$TMP/noise.wav" -s 0 --float --noise-out "$TMP/added.wav" "$TMP/tone.wav" -o "$TMP/mix.wav"
for f in mix added; do
	enc=$(soxi -e "$TMP/$f.wav" 2>/dev/null)
	[ "$enc" = "Floating Point PCM" ] || { echo "$f.wav is $enc, not float"; exit 1; }
done
paste <(samples "$TMP/mix.wav") <(samples "$TMP/tone.wav") <(samples "$TMP/added.wav") | awk '
	{ p = $1 < 0 ? -$1 : $1; if (p > peak) peak = p; r = $1 - $2 - $3; r = r < 0 ? -r : r; if (r > rest) rest = r; n++ }
	END { printf "float mix: %d samples, peak %.3f, mix - tone - noise at most %g\n", n, peak, rest
	      exit !(n == 16000 && peak > 1.0 && rest < 1e-4) }'
# without --float the 16-bit mix is scaled down, and the noise file with it
"$BIN/iface-mixnoise" -n "$TMP/noise.wav" -s 0 --noise-out "$TMP/added16.wav" "$TMP/tone.wav" -o "$TMP/mix16.wav"
[ "$(soxi -b "$TMP/added16.wav")" = 16 ] || { echo "the noise file is not 16-bit like the mix"; exit 1; }
paste <(samples "$TMP/mix16.wav") <(samples "$TMP/added16.wav") | awk '
	{ p = $1 < 0 ? -$1 : $1; if (p > peak) peak = p; q = $2 < 0 ? -$2 : $2; if (q > npeak) npeak = q }
	END { printf "16-bit mix peak %.3f, its noise peak %.3f\n", peak, npeak; exit !(peak <= 1.0 && peak > 0.99 && npeak < peak) }'
