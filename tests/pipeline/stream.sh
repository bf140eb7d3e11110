# iface run with the recording on standard input (REC "-", as the booth hands
# a take over when it stops): the .mp4 has both streams with equal durations,
# --play streams the video and sound to a command meanwhile, -o - writes Y4M
# to standard output, and --play without a video file is refused.
# Needs ../shared.
[ -n "$SHARED" ] || { echo "needs ../shared"; exit 77; }
set -e
W=$SHARED/data/speech/ja
cd "$TMP"
opts=(-t "$W/segkit-sample.txt" --size 160x90 --fps 10 -q)
"$BIN/iface" run - "${opts[@]}" -o line.mp4 --play "cat >played.nut" <"$W/segkit-sample.wav"
ffprobe -v error -show_entries stream=codec_type,duration -of csv=p=0 line.mp4 >streams
v=$(awk -F, '$1=="video"{print $2}' streams); a=$(awk -F, '$1=="audio"{print $2}' streams)
awk -v v="$v" -v a="$a" 'BEGIN { d = v - a; if (d < 0) d = -d; exit !(a > 1 && d <= 1.0 / 10 + 0.001) }'
ffprobe -v error -count_packets -show_entries stream=codec_type,nb_read_packets -of csv=p=0 played.nut >played
grep -q '^video,[1-9]' played
grep -q '^audio,[1-9]' played
"$BIN/iface" run - "${opts[@]}" -o - <"$W/segkit-sample.wav" 2>/dev/null | head -c 9 | grep -q YUV4MPEG2
if "$BIN/iface" run - "${opts[@]}" -o frames.png --play cat <"$W/segkit-sample.wav" 2>err; then exit 1; fi
grep -q -- '--play needs a video file' err
[ -z "$(ls | grep tmp)" ]
