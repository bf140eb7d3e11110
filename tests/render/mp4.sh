# mp4.sh - an .mp4 made with --audio has a video and an audio stream and is
# exactly as long as the audio (ffprobe); no temporary file is left.
set -u
command -v ffmpeg >/dev/null && command -v ffprobe >/dev/null || { echo "ffmpeg/ffprobe not installed"; exit 77; }
command -v sox >/dev/null || { echo "sox not installed"; exit 77; }
sox -n -r 16000 -c 1 "$TMP/a.wav" synth 1.3 sine 440 vol 0.3 || exit 1
"$BIN/iface-render" -q -c "$TESTS/fixtures/face" --size 64x48 --audio "$TMP/a.wav" -o "$TMP/out.mp4" <"$TESTS/render/face.keys" || exit 1
streams=$(ffprobe -v error -show_entries stream=codec_type -of csv=p=0 "$TMP/out.mp4" | sort | tr '\n' ' ')
[ "$streams" = "audio video " ] || { echo "FAIL streams: $streams"; exit 1; }
dur=$(ffprobe -v error -show_entries format=duration -of csv=p=0 "$TMP/out.mp4")
vdur=$(ffprobe -v error -select_streams v -show_entries stream=duration -of csv=p=0 "$TMP/out.mp4")
echo "container $dur s, video $vdur s, audio 1.3 s"
awk -v d="$dur" -v v="$vdur" 'BEGIN { exit !(d > 1.27 && d < 1.34 && v > 1.25 && v < 1.34) }' || { echo "FAIL duration"; exit 1; }
ls "$TMP" | grep -q tmp && { echo "FAIL temporary file left: $(ls "$TMP")"; exit 1; }
exit 0
