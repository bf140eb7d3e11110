# The issue's pipeline on the shared Julius sample: .lab -> iface-visemes ->
# iface-stylize with the recording and a character gives a valid key stream
# (read back by iface-plot, which validates it), with the silences' hold keys.
# Needs ../shared.
[ -n "$SHARED" ] || { echo "needs ../shared"; exit 77; }
set -e
wav=$SHARED/data/speech/ja/segkit-sample.wav
"$BIN/iface-visemes" "$TESTS/visemes/segkit-julius.in" |
	"$BIN/iface-stylize" --cut 10 --power 30 --decay 30 --wav "$wav" -c "$TESTS/fixtures/mouth" >"$TMP/keys"
head -1 "$TMP/keys" | grep -qx '# iface-keys 1'
# 17 keys (on frames, two apart), of which the first, the last and two
# hold keys (silB's second, silE's) are not Cut's: less round(10% of 13) =
# 1; the holds are kept
[ "$(grep -vc '^#' "$TMP/keys")" -eq 16 ]
[ "$(grep -c ' hold$' "$TMP/keys")" -eq 3 ]
"$BIN/iface-plot" -o "$TMP/plot.png" "$TMP/keys"
[ "$(head -c 8 "$TMP/plot.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ]
