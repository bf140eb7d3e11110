# boothd.bash - sourced by the iface-boothd tests: a server on a free port
# of 127.0.0.1 and a take to send it.
#   boothd_start ARGS...   iface-boothd ARGS with --listen 127.0.0.1:0; sets
#                          URL (http://127.0.0.1:PORT/) and PID; its log in
#                          $TMP/boothd.log; stopped when the test ends
#   boothd_stop            SIGTERM, and wait for it
#   work_takes             the take folders in the server's temporary folder
#                          (under $TMP/tmpdir)
#   make_take OUT.wav [RATE]   booth line 3 spoken by espeak-ng between 0.4 s
#                          and 1.6 s of quiet room noise (a booth take: noise
#                          before and after the line), 16-bit PCM
#   rss PID                its resident memory in kB
#   http METHOD PATH [curl args...]   status code on stdout, body in $TMP/body
# Sourcing it skips the test without espeak-ng, sox or curl, and leaves the
# test in $TMP with errors fatal and stderr on stdout.
for t in espeak-ng sox curl mecab; do
	command -v $t >/dev/null || { echo "needs $t"; exit 77; }
done
set -e
exec 2>&1
cd "$TMP"
LINE3=$(grep -v '^[[:space:]]*\(#\|$\)' "$TESTS/../scripts/booth-lines.ja.txt" | sed -n 3p)

boothd_start() {
	: >"$TMP/boothd.url"
	mkdir -p "$TMP/tmpdir"
	TMPDIR=$TMP/tmpdir "$BIN/iface-boothd" --listen 127.0.0.1:0 "$@" >"$TMP/boothd.url" 2>"$TMP/boothd.log" &
	PID=$!
	trap 'boothd_stop' EXIT
	for _ in $(seq 1 600); do
		[ -s "$TMP/boothd.url" ] && break
		kill -0 $PID 2>/dev/null || { echo "iface-boothd did not start:"; cat "$TMP/boothd.log"; exit 1; }
		sleep 0.1
	done
	URL=$(cat "$TMP/boothd.url")
	[ -n "$URL" ] || { echo "iface-boothd printed no URL"; cat "$TMP/boothd.log"; exit 1; }
}
boothd_stop() {
	[ -n "${PID:-}" ] || return 0
	kill -TERM $PID 2>/dev/null || true
	wait $PID 2>/dev/null || true
	PID=
}
make_take() {
	local out=$1 rate=${2:-16000}
	espeak-ng -v ja -s 175 -w "$TMP/speech.wav" "$(printf '%s\n' "$LINE3" | mecab -Oyomi)"
	sox "$TMP/speech.wav" -r "$rate" -c 1 -b 16 "$TMP/speech-trim.wav" silence 1 0.01 1% reverse silence 1 0.01 1% reverse
	local d
	d=$(soxi -D "$TMP/speech-trim.wav")
	sox -n -r "$rate" -c 1 -b 16 "$TMP/room.wav" synth "$(awk -v d="$d" 'BEGIN { print d + 2 }')" pinknoise vol 0.003
	sox "$TMP/speech-trim.wav" -p pad 0.4 1.6 | sox -m - "$TMP/room.wav" -b 16 "$out"
}
work_takes() { find "$TMP/tmpdir" -mindepth 2 -maxdepth 2 -name 'take-*' | wc -l; }
rss() { awk '/^VmRSS:/ { print $2 }' "/proc/$1/status"; }
http() {
	local method=$1 path=$2
	shift 2
	curl -s --path-as-is -o "$TMP/body" -w '%{http_code}' -X "$method" "$@" "$URL${path#/}"
}
