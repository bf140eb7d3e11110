# A transcript that covers a sliver of a long take (a 2-second line in
# 15 s: the rest is aligned as silence) is said in one warning line; the
# take as recorded is aligned without it.
[ -n "$SHARED" ] || { echo "needs ../shared"; exit 77; }
command -v sox >/dev/null || { echo "needs sox"; exit 77; }
set -e
wav=$SHARED/data/speech/ja/segkit-sample.wav
sox "$wav" "$TMP/long.wav" pad 0 13
"$BIN/iface-align" -q -p 'ky o: w a | i i t e N k i d a' "$TMP/long.wav" >"$TMP/long" 2>"$TMP/long.err"
[ "$(grep -c 'transcript covers' "$TMP/long.err")" = 1 ] || { echo "no single warning for the long take:"; cat "$TMP/long.err"; exit 1; }
grep -q 'covers 1[0-9]\.[0-9][0-9] % of the audio ([0-9.]* to 1\.[0-9]* s of 15\.06[0-9] s)' "$TMP/long.err" ||
	{ echo "the warning does not say how much:"; cat "$TMP/long.err"; exit 1; }
[ "$(grep -vc '^#' "$TMP/long")" -gt 3 ]
"$BIN/iface-align" -q -p 'ky o: w a | i i t e N k i d a' "$wav" >/dev/null 2>"$TMP/short.err"
! grep -q 'transcript covers' "$TMP/short.err" || { echo "a warning for the take as recorded:"; cat "$TMP/short.err"; exit 1; }
echo ok
