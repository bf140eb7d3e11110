# tmux.bash - sourced by the booth's tests: run the booth in a real terminal
# (a detached tmux session) and wait for what it shows.
#   booth_start ARGS   iface-booth ARGS (shell words) with ffprobe as the
#                      player (it counts the packets it read), in $session;
#                      "BOOTH-EXITED status" when it ends
#   screen             what the terminal shows (200 lines of history)
#   wait_for TEXT SECONDS [N]  until TEXT (grep) is on it N times, else fail
# Sourcing it skips the test without ../shared or tmux, and leaves the test
# in $TMP with W the shared Japanese speech, errors fatal, stderr on stdout.
[ -n "$SHARED" ] || { echo "needs ../shared"; exit 77; }
command -v tmux >/dev/null || { echo "needs tmux"; exit 77; }
set -e
exec 2>&1
W=$SHARED/data/speech/ja
cd "$TMP"
booth_start() {
	session=iface-booth-test-$$
	export TMUX_TMPDIR=$TMP
	tmux -f /dev/null new-session -d -s "$session" -x 120 -y 40 \
		"$BIN/iface-booth $1 \
		  --player 'ffprobe -v error -count_packets -show_entries stream=codec_type,nb_read_packets -of csv=p=0'; echo BOOTH-EXITED \$?; sleep 30"
	trap 'tmux kill-session -t "$session" 2>/dev/null' EXIT
}
screen() { tmux capture-pane -p -S -200 -t "$session"; }
wait_for() {
	for _ in $(seq 1 $(( $2 * 10 ))); do [ "$(screen | grep -c -- "$1")" -ge "${3:-1}" ] && return 0; sleep 0.1; done
	echo "timed out waiting for: $1"; screen; exit 1
}
