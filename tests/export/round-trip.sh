# Phoneme exports that the stream readers read back (lab, htk) give the same
# keys as the original stream, and a phoneme stream with words survives
# phonemes_write (through iface-export's json, which prints the words).
set -eu
x=$BIN/iface-export p=$TESTS/export/words.phonemes
"$BIN/iface-visemes" "$p" | grep -v '^# model' >"$TMP/want.keys"
for f in lab htk; do
	"$x" -f $f -o "$TMP/p.$f" "$p"
	"$BIN/iface-visemes" "$TMP/p.$f" >"$TMP/$f.keys"
	diff -u "$TMP/want.keys" "$TMP/$f.keys"
done
# the phones of the json and the textgrid are those of the stream
"$x" -f json "$p" | grep -c '"phone":' | grep -qx 13
"$x" -f textgrid "$p" | grep -c 'text = ' | grep -qx 17     # 4 word intervals (2 words, 2 silences), 13 phones
