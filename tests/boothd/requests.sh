# iface-boothd refuses every bad request with its status, the page's error
# code and one line of message (JSON), and goes on serving: bad and
# oversized bodies, non-WAV and odd WAVs, takes too long, too short,
# silent or too noisy, bad parameters, unknown pages, paths that try to
# leave its folder, wrong methods, a tuning request to a server without
# the tuning page.
. "$TESTS/boothd/boothd.bash"
make_take take.wav
boothd_start --size 160x90 --fps 10 --samples 1
fails=0
expect() {  # STATUS CODE METHOD PATH [curl args]: the answer's status and error code
	local want=$1 code=$2 got
	shift 2
	got=$(http "$@")
	if [ "$got" != "$want" ] || { [ "$code" != - ] && ! grep -q "\"error\":\"$code\",\"message\":\"[^\"]" body; }; then
		echo "FAIL: $*: got $got $(head -c 300 body), expected $want $code"
		fails=$((fails + 1))
	fi
	[ -z "${VERBOSE:-}" ] || echo "$got $* $(head -c 200 body | tr -d '\0')"
}
take="api/take?line=3&character=0"
# the pages, and nothing outside their folder
expect 200 - GET /
grep -q '<html' body
expect 200 - GET /booth.js
expect 404 not-found GET /../../../../etc/passwd
expect 404 not-found GET /%2e%2e/%2e%2e/etc/passwd
expect 404 not-found GET /..%2f..%2fetc%2fpasswd
expect 404 not-found GET /.hidden
expect 404 not-found GET /no-such-page.js
expect 404 not-found GET /booth.js.bak
expect 404 not-found GET /api/nothing
expect 405 method GET "/$take"
expect 405 method DELETE /api/config
# bodies that are not a take
expect 400 bad-wav POST "/$take"
printf 'hello, this is text' >text.txt
expect 415 not-wav POST "/$take" --data-binary @text.txt
head -c 30 take.wav >truncated.wav
expect 400 bad-wav POST "/$take" --data-binary @truncated.wav
sox take.wav -e floating-point -b 32 float.wav
expect 415 not-wav POST "/$take" --data-binary @float.wav
sox take.wav -b 8 eight.wav
expect 415 not-wav POST "/$take" --data-binary @eight.wav
sox -M take.wav take.wav take.wav three.wav
expect 415 not-wav POST "/$take" --data-binary @three.wav
sox -n -r 16000 -c 1 -b 16 long.wav synth 61 pinknoise vol 0.01
expect 413 too-long POST "/$take" --data-binary @long.wav
head -c 11000000 /dev/zero >big.bin
expect 413 too-big POST "/$take" --data-binary @big.bin
expect 413 too-big POST "/$take" -H 'Transfer-Encoding: chunked' --data-binary @big.bin
sox take.wav short.wav trim 0 0.3
expect 422 too-short POST "/$take" --data-binary @short.wav
sox -n -r 16000 -c 1 -b 16 silent.wav trim 0 2
expect 422 silent POST "/$take" --data-binary @silent.wav
# the line under white noise 10 dB above it
sox -n -r 16000 -c 1 -b 16 noise.wav synth "$(soxi -D take.wav)" whitenoise vol 0.7
sox -m take.wav noise.wav -b 16 noisy.wav
expect 422 too-noisy POST "/$take" --data-binary @noisy.wav
# parameters
expect 400 bad-request POST "/api/take?character=0" --data-binary @take.wav
expect 400 bad-request POST "/api/take?line=99" --data-binary @take.wav
expect 400 bad-request POST "/api/take?line=3x" --data-binary @take.wav
expect 400 bad-request POST "/api/take?line=3&character=7" --data-binary @take.wav
expect 400 bad-request POST "/api/take?line=3&expression=happy" --data-binary @take.wav
expect 400 bad-request POST "/api/prepare?line=0"
expect 400 bad-request POST "/api/prepare?line=3" --data-binary @take.wav
expect 404 not-found GET "/api/tune/plot?take=../take-0001"
expect 404 not-found POST "/api/tune/render?take=take-9999"
expect 400 bad-request POST "/api/tune/save?character=0&cut=150"
expect 400 bad-request POST "/api/tune/save?character=0&min-frames=2.5"
expect 400 bad-request POST "/api/tune/save?character=0"
expect 400 bad-request POST "/api/tune/upload?character=0" --data-binary @take.wav
# and a good take still works after all that, at 16 kHz mono, in stereo at
# 44.1 kHz, and at 192 kHz (more than AAC takes: resampled for the sound)
for rate in 16000 44100:2 192000; do
	sox take.wav -r "${rate%:*}" -c "$([ "${rate#*:}" = 2 ] && echo 2 || echo 1)" -b 16 good.wav
	expect 200 - POST "/$take" --data-binary @good.wav
	ffprobe -v error -show_entries stream=codec_type -of csv=p=0 body | sort | tr '\n' ' ' | grep -qx 'audio video ' ||
		{ echo "FAIL: the video of a take at $rate has not both streams"; fails=$((fails + 1)); }
done
# a server without the tuning page
boothd_stop
boothd_start --size 160x90 --fps 10 --samples 1 --no-tuning
expect 403 forbidden GET /tune
expect 403 forbidden GET /api/takes
expect 403 forbidden POST "/api/tune/save?character=0&cut=20"
kill -0 $PID
[ $fails = 0 ]
