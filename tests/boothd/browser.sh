# The booth in a real browser (tests/boothd/browser.mjs: Debian's Chromium
# driven by puppeteer-core, the microphone a WAV of booth line 3): record,
# stop, the video plays as long as the take, the mouth moves, "joy" changes
# the face, retry; the delay from "stop" to the first frame moving is at
# most 500 ms for the 3-second line; the tuning page plays the new video
# within 1000 ms of the slider's release, and "Save" writes character.conf
# (after a backup) so that a later iface run uses the new Cut.  The two
# limits are wall-clock times of a machine of our own: where the load
# average exceeds the CPUs (a shared machine; not with CI=true) they are
# scaled by load/CPUs and the figures said so; $IFACE_BOOTH_LATENCY_MS and
# $IFACE_TUNE_RERENDER_MS set them.  The page's screenshot is
# left in $TMP/booth.png (and copied to $IFACE_BOOTH_SCREENSHOT if set:
# make booth-screenshot).  Skipped without Chromium or puppeteer-core.
command -v node >/dev/null || { echo "node is not installed (scripts/setup)"; exit 77; }
chromium=${CHROMIUM:-$(command -v chromium || true)}
[ -x "$chromium" ] || { echo "Chromium is not installed (scripts/setup installs Debian's chromium): no browser test"; exit 77; }
[ -d "$TESTS/node/node_modules/puppeteer-core" ] ||
	{ echo "puppeteer-core is not installed in tests/node (scripts/setup runs npm ci there)"; exit 77; }
. "$TESTS/boothd/boothd.bash"
make_take take.wav 48000
cp -R "$TESTS/../characters/woman" woman
cp woman/character.conf original.conf
boothd_start -c "$TMP/woman" -c "$TESTS/../characters/man" --out "$TMP/out" -v
export CHROMIUM=$chromium
node "$TESTS/boothd/browser.mjs" "$URL" "$TMP/take.wav" "$TMP/booth.png" >browser.log 2>&1 || { cat browser.log; cat boothd.log; exit 1; }
cat browser.log
grep ': take-[0-9]*: ' boothd.log || true   # where each take's time went (-v)
latency=$(awk '$1 == "latency-ms" && $2 > m { m = $2 } END { print m }' browser.log)
rerender=$(awk '$1 == "rerender-ms" { print $2; exit }' browser.log)
cut=$(awk '$1 == "saved-cut" { print $2 }' browser.log)
scale=$(awk -v l="$(cut -d' ' -f1 /proc/loadavg)" -v n="$(nproc)" -v ci="${CI:-}" \
	'BEGIN { s = l / n; if (ci == "true" || s < 1) s = 1; printf "%.2f", s }')
limit=${IFACE_BOOTH_LATENCY_MS:-$(awk -v s="$scale" 'BEGIN { printf "%d", 500 * s }')}
relimit=${IFACE_TUNE_RERENDER_MS:-$(awk -v s="$scale" 'BEGIN { printf "%d", 1000 * s }')}
echo "stop to the first frame moving: $latency ms (the slower take; limit $limit ms), slider release to the new video: $rerender ms (limit $relimit ms); load $(cut -d' ' -f1 /proc/loadavg) on $(nproc) CPUs"
[ "$latency" -le "$limit" ] || { echo "FAIL: stop to the first frame moving took $latency ms"; exit 1; }
[ "$rerender" -le "$relimit" ] || { echo "FAIL: slider release to the new video took $rerender ms"; exit 1; }
# Save: the new Cut in character.conf, the old file as the backup
grep -qx "cut $cut" woman/character.conf
cmp original.conf woman/character.conf.bak
# the takes were kept (--out): the recording, the streams, the video
[ -s out/take-0001/take.mp4 ] && [ -s out/take-0001/take.wav ] && [ -s out/take-0001/line.keys ]
boothd_stop
# ... and a later iface run uses it
"$BIN/iface" run out/take-0001/take.wav -t out/take-0001/line.txt -c "$TMP/woman" --size 64x36 --fps 5 \
	-o run.mp4 --keep keep -q
grep -q "^# cut=$cut power=" keep/line.keys
[ -z "${IFACE_BOOTH_SCREENSHOT:-}" ] || cp booth.png "$IFACE_BOOTH_SCREENSHOT"
