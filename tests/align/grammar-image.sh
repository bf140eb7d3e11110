# Compiled grammars (iface-mkmodel MORA-BIGRAM, lib/asr/grammarimage.h):
# iface-align --free with the image beside the n-gram file, or the image
# named by --bigram, prints byte for byte what it prints with the file
# parsed (no image), for the shipped n-gram (bigram and trigram lines) and
# for a bigram without trigram lines; --check passes on a fresh image; and
# bad images are refused with one line and exit 2, nothing on stdout:
# truncated, a byte changed in the header and in the sections, an image
# of another n-gram beside the one named, a source changed since it was
# compiled (a touched but unchanged one is still accepted).  Uses the
# tree's n-gram.
set -e
. "$TESTS/align/refused.bash"
wav=$TESTS/align/short.wav
g=$TMP/g
mkdir -p "$g"
cp "$TESTS/../acoustic-models/mora-bigram.txt" "$g/full.txt"
# a bigram alone: the shipped file's bigram lines (three fields)
awk '/^#/ || NF == 3' "$g/full.txt" >"$g/bigram.txt"
for x in full bigram; do
	"$BIN/iface-mkmodel" "$g/$x.txt"
	[ -s "$g/$x.ifgram" ]
	"$BIN/iface-align" --free -q -m mono --bigram "$g/$x.txt" "$wav" >"$TMP/image-$x"
	"$BIN/iface-align" --free -q -m mono --bigram "$g/$x.ifgram" "$wav" >"$TMP/named-$x"
	mv "$g/$x.ifgram" "$g/$x.saved"
	"$BIN/iface-align" --free -q -m mono --bigram "$g/$x.txt" "$wav" >"$TMP/parsed-$x"
	mv "$g/$x.saved" "$g/$x.ifgram"
	cmp "$TMP/image-$x" "$TMP/parsed-$x"
	cmp "$TMP/named-$x" "$TMP/parsed-$x"
	grep -q '^# mode=free' "$TMP/parsed-$x"
done
"$BIN/iface-mkmodel" --check "$g/full.ifgram" "$g/bigram.ifgram"
# the installed grammar's image (make) gives what the default prints
[ -f "$TESTS/../acoustic-models/mora-bigram.ifgram" ] && "$BIN/iface-mkmodel" --check "$TESTS/../acoustic-models/mora-bigram.ifgram"

img=$g/full.ifgram
size=$(stat -c %s "$img")
for n in $((size - 100)) $((size / 2)) 5000 100 7; do
	head -c $n "$img" >"$TMP/bad.ifgram"
	refused 'corrupt or truncated grammar image\|not a mora bigram' "$BIN/iface-align" --free --bigram "$TMP/bad.ifgram" "$wav"
done
# one byte changed: in the header, the first section and the last
for at in 20 5000 $((size - 3000)); do
	cp "$img" "$TMP/bad.ifgram"
	printf '\x5a' | dd of="$TMP/bad.ifgram" bs=1 seek=$at conv=notrunc status=none
	refused 'corrupt or truncated grammar image' "$BIN/iface-align" --free --bigram "$TMP/bad.ifgram" "$wav"
	refused 'corrupt or truncated grammar image' "$BIN/iface-mkmodel" --check "$TMP/bad.ifgram"
done
# another n-gram's image beside the one named
cp "$img" "$g/full.saved"
cp "$g/bigram.ifgram" "$img"
refused 'compiled from another file (bigram.txt), not' "$BIN/iface-align" --free --bigram "$g/full.txt" "$wav"
cp "$g/full.saved" "$img"
# the source changed after compiling (and --check says so too)
cp -p "$g/full.txt" "$g/full.txt.saved"
echo "a a 1" >>"$g/full.txt"
refused 'compiled from another file than' "$BIN/iface-align" --free --bigram "$g/full.txt" "$wav"
refused 'compiled from another file than' "$BIN/iface-align" --free --bigram "$img" "$wav"
refused 'compiled from another file than' "$BIN/iface-mkmodel" --check "$img"
cp -p "$g/full.txt.saved" "$g/full.txt"
# touched, not changed: accepted (hashed)
touch "$g/full.txt"
"$BIN/iface-align" --free -q -m mono --bigram "$g/full.txt" "$wav" | cmp - "$TMP/parsed-full"
"$BIN/iface-mkmodel" --check "$img"
# the source gone: the image alone (an installed copy)
mv "$g/full.txt" "$g/gone.txt"
"$BIN/iface-align" --free -q -m mono --bigram "$img" "$wav" | cmp - "$TMP/parsed-full"
refused 'cannot be read' "$BIN/iface-mkmodel" --check "$img"
mv "$g/gone.txt" "$g/full.txt"
# usage
refused 'is a grammar image already' "$BIN/iface-mkmodel" "$img"
refused 'hmmlist is for an acoustic model' "$BIN/iface-mkmodel" --hmmlist "$g/full.txt" "$g/full.txt"
refused 'not an acoustic model' "$BIN/iface-mkmodel" "$TESTS/align/sample.args"
