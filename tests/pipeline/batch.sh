# iface batch renders every line of a list, goes on past a line that fails to
# align, reports it with its list position and reason, and exits 1.
[ -n "$SHARED" ] || { echo "needs ../shared"; exit 77; }
set -e
W=$SHARED/data/speech/ja
cd "$TMP"
printf '§§§\n' >bad.txt
sox -n -r 16000 silence.wav trim 0 1
cat >list <<LIST
# recording  transcript  output
$W/segkit-sample.wav $W/segkit-sample.txt one.mp4
$W/segkit-sample.wav bad.txt two.mp4
$W/cv-38852485.wav $W/cv-38852485.txt three.mp4
LIST
if "$BIN/iface" batch list -j 2 --size 160x90 --fps 10 -q 2>err; then echo "batch should fail"; exit 1; fi
cat err
[ -s one.mp4 ] && [ -s three.mp4 ] && [ ! -e two.mp4 ]
grep -q 'failed: list:3: .*bad.txt' err
grep -q 'batch: 2 of 3 lines rendered, 1 failed' err
ls | grep -v -q '\.tmp' || true
[ -z "$(ls -a | grep -i 'tmp')" ]
