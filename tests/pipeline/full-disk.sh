# full-disk.sh - iface run (here its demo: espeak-ng speaks the line) on a
# full file system: exit 1, the encoder's reason in one line, and no file
# left.  ffmpeg exited 0 after failing to write the end of the .mp4, and
# the half file was renamed into place.  The full disk is a tmpfs of 60 KB
# in a mount namespace of its own (unshare -m, as root); skipped where that
# is not allowed.  (iface-render's own cases: tests/render/full-disk.sh.)
set -u
D=$TMP/small
mkdir -p "$D"
unshare -m sh -c "mount -t tmpfs -o size=60k tmpfs '$D'" 2>/dev/null ||
	{ echo "skip: cannot mount a small tmpfs (needs root and unshare -m)"; exit 77; }
command -v espeak-ng >/dev/null || { echo "skip: no espeak-ng"; exit 77; }
unshare -m sh -c 'mount -t tmpfs -o size=60k tmpfs "$0" && "$1" demo -q -o "$0/demo.mp4" 2>"$2/err"; echo $? >"$2/status"; ls -A "$0" >"$2/left"' \
	"$D" "$BIN/iface" "$TMP"
st=$(cat "$TMP/status")
if [ "$st" != 1 ] || [ "$(wc -l <"$TMP/err")" != 1 ] ||
	! grep -q "iface: ffmpeg failed writing $D/demo.mp4: .*No space left on device" "$TMP/err"; then
	echo "FAIL: exit $st: $(cat "$TMP/err")"; exit 1
fi
[ -s "$TMP/left" ] && { echo "FAIL: left $(cat "$TMP/left")"; exit 1; }
exit 0
