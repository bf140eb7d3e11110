# iface run on a shared Japanese recording makes a playable .mp4: video and
# audio streams, equal durations; --keep leaves the intermediate streams.
# Needs ../shared.
[ -n "$SHARED" ] || { echo "needs ../shared"; exit 77; }
set -e
W=$SHARED/data/speech/ja
"$BIN/iface" run "$W/segkit-sample.wav" -t "$W/segkit-sample.txt" -c "$TESTS/../characters/woman" \
	-o "$TMP/line.mp4" --size 320x180 --fps 15 --keep "$TMP/keep" 2>"$TMP/err"
grep -Eq 'denoise [0-9.]+ s \([0-9.]+ CPU\), align [0-9.]+ s .*, visemes .*, stylize .*, render .*, encode [0-9.]+ s' "$TMP/err"
ffprobe -v error -show_entries stream=codec_type,duration -of csv=p=0 "$TMP/line.mp4" >"$TMP/streams"
grep -q '^video,' "$TMP/streams"
grep -q '^audio,' "$TMP/streams"
v=$(awk -F, '$1=="video"{print $2}' "$TMP/streams"); a=$(awk -F, '$1=="audio"{print $2}' "$TMP/streams")
awk -v v="$v" -v a="$a" 'BEGIN { d = v - a; if (d < 0) d = -d; exit !(d <= 1.0 / 15 + 0.001) }'
for f in clean.wav line.phonemes raw.keys line.keys; do [ -s "$TMP/keep/$f" ]; done
head -1 "$TMP/keep/line.phonemes" | grep -qx '# iface-phonemes 1'
