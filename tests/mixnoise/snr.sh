# The mix has the SNR asked for: mixing a tone with noise at 10 dB and
# subtracting the tone leaves noise 10 dB below it (sox measures).
set -e
command -v sox >/dev/null || { echo "needs sox"; exit 77; }
sox -n -r 16000 -b 16 -c 1 "$TMP/tone.wav" synth 1 sine 440 vol 0.3
sox -n -r 16000 -b 16 -c 1 "$TMP/noise.wav" synth 2 whitenoise vol 0.5
"$BIN/iface-mixnoise" -n "$TMP/noise.wav" -s 10 "$TMP/tone.wav" -o "$TMP/mix.wav"
sox -m -v 1 "$TMP/mix.wav" -v -1 "$TMP/tone.wav" "$TMP/rest.wav"
ps=$(sox "$TMP/tone.wav" -n stat 2>&1 | awk '/RMS +amplitude/ {print $3}')
pn=$(sox "$TMP/rest.wav" -n stat 2>&1 | awk '/RMS +amplitude/ {print $3}')
awk -v s="$ps" -v n="$pn" 'BEGIN { snr = 20 * log(s / n) / log(10); printf "measured SNR %.2f dB\n", snr; exit !(snr > 9.8 && snr < 10.2) }'
