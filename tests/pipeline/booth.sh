# The booth in a real terminal (tmux): pick line 3, record it from --input;
# the video plays while it is rendered (the player reads the stream: ffprobe
# as the player, counting its packets), take-1.mp4 is written, play again
# starts the player on that file, retry makes a second take, q quits.
# Needs ../shared and tmux.
. "$TESTS/pipeline/tmux.bash"
{ echo "# test lines"; echo "一つ目の台詞"; echo "二つ目の台詞"; cat "$W/segkit-sample.txt"; echo "四つ目"; } >lines.txt
booth_start "--lines lines.txt --input '$W/segkit-sample.wav' --out '$TMP/out'"
wait_for '\[1-4\] pick a line' 20
text=$(head -n 1 "$W/segkit-sample.txt")
screen | grep -qF "3  $text"
tmux send-keys -t "$session" 3
wait_for "Line 3: $text" 10
tmux send-keys -t "$session" r
wait_for 'press any key to stop' 10
tmux send-keys -t "$session" x
wait_for "Playing $TMP/out/take-1.mp4" 30
wait_for '^video,[1-9]' 300                      # the player read the stream
wait_for '\[r\] retry' 10
[ -s out/take-1.mp4 ]
d=$(ffprobe -v error -show_entries format=duration -of csv=p=0 out/take-1.mp4)
[[ $d == 2.* ]] || { echo "take-1.mp4 lasts '$d' s"; exit 1; }
tmux send-keys -t "$session" p                   # play again: the file
wait_for "Playing $TMP/out/take-1.mp4" 10 2
wait_for '^video,[1-9]' 30 2
tmux send-keys -t "$session" r
wait_for 'press any key to stop' 10 2
tmux send-keys -t "$session" x
wait_for "Playing $TMP/out/take-2.mp4" 30
wait_for '^video,[1-9]' 300 3
wait_for '\[r\] retry' 10 3
tmux send-keys -t "$session" q
wait_for 'BOOTH-EXITED 0' 10
[ -s out/take-2.mp4 ]
