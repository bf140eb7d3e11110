# iface-align --free on quiet noise with no speech (white noise at -50 dBFS,
# above the silent-input threshold, so the decoder runs): only silences.
command -v sox >/dev/null || { echo "needs sox"; exit 77; }
set -e
sox -n -r 16000 -b 16 "$TMP/noise.wav" synth 1.5 whitenoise vol 0.003
"$BIN/iface-align" --free "$TMP/noise.wav" >"$TMP/out"
grep -v '^#' "$TMP/out" | awk '$3 != "silB" && $3 != "silE" && $3 != "sp" { print "not silence: " $0; bad = 1 } END { exit bad }'
"$BIN/iface-align" --free "$TESTS/align/silence.wav" | grep -v '^#' >"$TMP/out2"
[ "$(awk '{ print $3 }' "$TMP/out2")" = silB ]
