# iface-booth --web: starts iface-boothd where --listen says, hands its URL
# to the browser (--browser CMD; here a script that reads the page and
# sends a take through it with curl, as a kiosk's page would), keeps the
# take under --out, and stops the server when the browser ends.  Options of
# the terminal booth are refused with --web, --listen without it.
. "$TESTS/boothd/boothd.bash"
make_take take.wav
cat >open.sh <<'SCRIPT'
#!/bin/sh
# the "browser": the page, then a take of line 3 from it
echo "$1" >opened
curl -sf "$1" | grep -q '<html' || { echo "no page at $1"; exit 1; }
curl -sf -o web.mp4 -X POST --data-binary @take.wav "$1api/take?line=3&character=0" || { echo "no video"; exit 1; }
SCRIPT
chmod +x open.sh
mkdir -p tmpdir
TMPDIR=$TMP/tmpdir "$BIN/iface-booth" --web --listen 127.0.0.1:0 --browser "$TMP/open.sh" --out "$TMP/out" -c "$TESTS/../characters/woman" >web.log 2>&1 ||
	{ echo "iface-booth --web failed:"; cat web.log; exit 1; }
url=$(cat opened)
case $url in http://127.0.0.1:[1-9]*/) ;; *) echo "the browser was given '$url'"; exit 1 ;; esac
[ "$(ffprobe -v error -show_entries stream=codec_type -of csv=p=0 web.mp4 | sort | tr '\n' ' ')" = 'audio video ' ]
[ -s out/take-0001/take.mp4 ] && [ -s out/take-0001/take.wav ]
# the server went with the browser, and left nothing behind
! curl -s -o /dev/null "$url" || { echo "iface-boothd still answers at $url"; exit 1; }
[ -z "$(ls tmpdir)" ]
# the terminal booth's options are not --web's, and --listen is only --web's
set +e
"$BIN/iface-booth" --web --input take.wav >bad.log 2>&1; status=$?
set -e
[ $status = 2 ] && grep -q '^iface-booth: --input, --player and --no-live are the terminal booth' bad.log
set +e
"$BIN/iface-booth" --listen 127.0.0.1:0 >bad.log 2>&1; status=$?
set -e
[ $status = 2 ] && grep -q '^iface-booth: --listen and --browser go with --web' bad.log
