# What people do to transcripts and recordings: the alignment stays
# contiguous and plausible, and stderr names what looks wrong.
#  - a word in the transcript that the speaker did not say (ねこ)
#  - a recording trimmed right at the speech: no silB/silE is forced
#  - a word said twice in the transcript
[ -n "$SHARED" ] || { echo "needs ../shared"; exit 77; }
set -e
wav=$SHARED/data/speech/ja/segkit-sample.wav
contiguous() {  # file: every start is the previous end, first is 0
	grep -v '^#' "$1" | awk 'NR == 1 && $1 != 0 { exit 1 } NR > 1 && $1 != end { exit 1 } { end = $2 }'
}
"$BIN/iface-align" --text "きょーわ、ねこ、いいてんきだ" "$wav" >"$TMP/extra" 2>"$TMP/extra.err"
contiguous "$TMP/extra"
grep -q "scored badly" "$TMP/extra.err" || { echo "no warning for the word not said"; exit 1; }
grep -q "phone [0-9]* '[neko]'" "$TMP/extra.err" || { echo "warning does not name the extra word"; cat "$TMP/extra.err"; exit 1; }
sox "$wav" "$TMP/trim.wav" trim 0.235 =1.62
"$BIN/iface-align" --text "きょーわいいてんきだ" "$TMP/trim.wav" >"$TMP/trim"
contiguous "$TMP/trim"
first=$(grep -v '^#' "$TMP/trim" | head -1 | cut -d' ' -f3)
last=$(grep -v '^#' "$TMP/trim" | tail -1 | cut -d' ' -f3)
[ "$first" = ky ] && [ "$last" = a ] || { echo "trimmed recording: first $first, last $last (expected ky ... a)"; exit 1; }
"$BIN/iface-align" --text "きょーわ いい いい てんきだ" "$wav" >"$TMP/twice"
contiguous "$TMP/twice"
echo "ok"
