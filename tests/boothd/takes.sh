# 20 takes sent to iface-boothd back to back all come back complete (every
# frame, both streams, the take's length), prepared or not, and the
# server's memory does not grow across them (its RSS and its zygote's,
# before and after, are printed); a client that goes away in the middle of
# its video costs nothing (the next take is fine); while one video is
# being rendered another take waits a moment, then is told the booth is
# busy (503).
. "$TESTS/boothd/boothd.bash"
make_take take.wav
boothd_start --size 160x90 --fps 10 --samples 1
zygote=$(ps -o pid= --ppid $PID | head -n 1 | tr -d ' ')
[ -n "$zygote" ]
take="api/take?line=3&character=0"
send() {  # N: one take, checked
	local code frames
	if [ $(($1 % 2)) = 0 ]; then
		[ "$(http POST "/api/prepare?line=3&character=0")" = 200 ]
	fi
	code=$(curl -s -D "headers.$1" -o "take.$1.mp4" -w '%{http_code}' -X POST --data-binary @take.wav "$URL$take")
	[ "$code" = 200 ] || { echo "take $1: status $code"; cat "take.$1.mp4"; exit 1; }
	frames=$(tr -d '\r' <"headers.$1" | awk -F': ' '$1 == "X-Take-Frames" { print $2 }')
	n=$(ffprobe -v error -count_frames -select_streams v -show_entries stream=nb_read_frames -of csv=p=0 "take.$1.mp4")
	[ "$n" = "$frames" ] || { echo "take $1: $n frames of $frames"; exit 1; }
	ffprobe -v error -show_entries stream=codec_type,duration -of csv=p=0 "take.$1.mp4" >"streams.$1"
	awk -F, -v d="$(soxi -D take.wav)" '{ e = $2 - d; if (e < 0) e = -e; if (e > 0.15) bad = 1; n++ }
		END { exit bad || n != 2 }' "streams.$1" || { echo "take $1:"; cat "streams.$1"; exit 1; }
}
send 0   # the first take warms the caches; memory is measured from here
before=$(rss $PID) zbefore=$(rss $zygote)
for i in $(seq 1 20); do send $i; done
after=$(rss $PID) zafter=$(rss $zygote)
echo "RSS across 20 takes: server $before -> $after kB, zygote $zbefore -> $zafter kB"
[ $after -le $((before + 2048)) ]
[ $zafter -le $((zbefore + 2048)) ]
# a client that leaves after the first bytes, then a take as usual
curl -s -X POST --data-binary @take.wav "$URL$take" | head -c 2000 >/dev/null || true
send 21
# one video at a time: while a take's worker is held up (stopped), the next
# take waits a moment and is told the booth is busy; the first then ends well
curl -s -o first.mp4 -w '%{http_code}' -X POST --data-binary @take.wav "$URL$take" >first.code &
first=$!
for _ in $(seq 1 100); do
	worker=$(ps -o pid= --ppid "$zygote" | head -n 1 | tr -d ' ')
	[ -n "$worker" ] && break
	sleep 0.05
done
[ -n "$worker" ]
kill -STOP "$worker"
code=$(http POST "/$take" --data-binary @take.wav)
kill -CONT "$worker"
[ "$code" = 503 ] || { echo "a second take while one renders: $code"; exit 1; }
grep -q '"error":"busy"' body
wait $first
[ "$(cat first.code)" = 200 ]
send 22
kill -0 $PID
# the takes were not kept (no --out): only the latest is left for the tuning page
[ "$(work_takes)" -le 1 ]
boothd_stop
[ -z "$(ls "$TMP/tmpdir")" ]   # and nothing at all once it stopped
