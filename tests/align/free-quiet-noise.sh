# iface-align --free on quiet noise with no speech (white noise at -50 dBFS,
# above the silent-input threshold, so the decoder runs): only silences,
# with the monophone model and with the triphone one.
command -v sox >/dev/null || { echo "needs sox"; exit 77; }
set -e
sox -n -r 16000 -b 16 "$TMP/noise.wav" synth 1.5 whitenoise vol 0.003
"$BIN/iface-align" --free "$TMP/noise.wav" >"$TMP/out"
grep -v '^#' "$TMP/out" | awk '$3 != "silB" && $3 != "silE" && $3 != "sp" { print "not silence: " $0; bad = 1 } END { exit bad }'
ptm=${SHARED:+$SHARED/acoustic-models/julius-segkit/hmmdefs_ptm_gid.binhmm}
if [ -n "$ptm" ] && [ -f "$ptm" ]; then
	"$BIN/iface-align" --free -m "$ptm" "$TMP/noise.wav" >"$TMP/out3"
	grep -v '^#' "$TMP/out3" | awk '$3 != "silB" && $3 != "silE" && $3 != "sp" { print "not silence: " $0; bad = 1 } END { exit bad }'
fi
"$BIN/iface-align" --free "$TESTS/align/silence.wav" | grep -v '^#' >"$TMP/out2"
[ "$(awk '{ print $3 }' "$TMP/out2")" = silB ]
