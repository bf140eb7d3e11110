# y4m.sh - iface-render -o NAME.y4m writes the same Y4M stream as -o - into
# a file (through a temporary name: a failed render leaves nothing), and
# FFmpeg reads it with the expected frame count.
set -u
R="$BIN/iface-render -q -c $TESTS/fixtures/face --size 32x24 --end 1"
K=$TESTS/render/face.keys
status=0
$R -o "$TMP/take.y4m" <"$K" || { echo "FAIL render -o take.y4m"; exit 1; }
$R -o - <"$K" >"$TMP/stdout.y4m" || { echo "FAIL render -o -"; exit 1; }
cmp "$TMP/take.y4m" "$TMP/stdout.y4m" || { echo "FAIL take.y4m differs from the -o - stream"; status=1; }
head -c 10 "$TMP/take.y4m" | grep -q '^YUV4MPEG2' || { echo "FAIL no Y4M header"; status=1; }
if command -v ffprobe >/dev/null; then
	n=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$TMP/take.y4m")
	[ "$n" = 30 ] || { echo "FAIL ffprobe counts $n frames, not 30"; status=1; }
fi
# a key stream that fails half-way: no file, no temporary left
printf '# iface-keys 1\n# shapes A I U E O\n0.000 0 0 0 0 0 silB\n0.500 1 0 0 0 x a\n' >"$TMP/bad.keys"
$R -o "$TMP/bad.y4m" <"$TMP/bad.keys" 2>/dev/null && { echo "FAIL bad keys rendered"; status=1; }
ls "$TMP" | grep -q '^bad\.y4m' && { echo "FAIL a failed render left $(ls "$TMP" | grep bad.y4m)"; status=1; }
# an unwritable destination: exit 2 with one line
$R -o "$TMP/no/such/dir/take.y4m" <"$K" 2>"$TMP/err"
s=$?
[ $s = 2 ] && [ "$(wc -l <"$TMP/err")" = 1 ] || { echo "FAIL unwritable: exit $s, $(cat "$TMP/err")"; status=1; }
exit $status
