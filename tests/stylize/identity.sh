# Cut 0, Power 0, Decay 0 gives back the keys unchanged (only a provenance
# line is added), with or without a character and audio, hold keys too.
set -e
in=$TESTS/stylize/keys-native.in
"$BIN/iface-stylize" --cut 0 --power 0 --decay 0 -c "$TESTS/fixtures/mouth" --wav "$TESTS/fixtures/loudness.wav" "$in" >"$TMP/out"
diff <(grep -v '^# cut=' "$TMP/out") "$in"
# the same on a stream with held silences (hold keys) on frames
in=$TESTS/stylize/held.in
"$BIN/iface-stylize" --cut 0 --power 0 --decay 0 -c "$TESTS/fixtures/mouth" --wav "$TESTS/fixtures/loudness.wav" "$in" >"$TMP/out"
diff <(grep -v '^# cut=' "$TMP/out") "$in"
