# full-disk.sh - iface-render on a full file system: exit 1, one line that
# says so, and no file left (neither the output nor a temporary one), for
# an .mp4 and an .mkv (ffmpeg exited 0 after failing to write its trailer,
# and the half file was renamed into place), PNG frames (OpenImageIO's
# close said yes over empty PNGs), a .y4m file, and Y4M to /dev/full.
# The full disk is a tmpfs of 100 KB in a mount namespace of its own
# (unshare -m, as root); skipped where that is not allowed.
set -u
K=$TESTS/render/face.keys
F=$TESTS/fixtures/face
D=$TMP/small
mkdir -p "$D"
if ! unshare -m sh -c "mount -t tmpfs -o size=100k tmpfs '$D'" 2>/dev/null; then
	echo "skip: cannot mount a small tmpfs (needs root and unshare -m)"
	exit 77
fi
status=0
full() {  # what substring-of-the-message iface-render-arguments...
	local what=$1 want=$2; shift 2
	unshare -m sh -c 'mount -t tmpfs -o size=100k tmpfs "$0" && "$@" <"$K" >/dev/null 2>"$TMP/err"; echo $? >"$TMP/status"; ls -A "$0" >"$TMP/left"' \
		"$D" "$BIN/iface-render" -q --size 320x240 -c "$F" "$@"
	local st
	st=$(cat "$TMP/status")
	if [ "$st" != 1 ] || [ "$(wc -l <"$TMP/err")" != 1 ] || ! grep -q -- "$want" "$TMP/err"; then
		echo "FAIL $what: exit $st: $(head -c 400 "$TMP/err")"; status=1
	fi
	[ -s "$TMP/left" ] && { echo "FAIL $what: left $(tr '\n' ' ' <"$TMP/left")"; status=1; }
}
export K TMP
full mp4 "ffmpeg failed writing $D/x.mp4: Error writing trailer.*No space left on device" -o "$D/x.mp4" --end 20
full mkv "ffmpeg failed writing $D/x.mkv.*No space left on device" -o "$D/x.mkv" --end 20
full png "cannot write $D/f0[0-9][0-9].png: No space left on device" -o "$D/f%03d.png" --end 2
full y4m "cannot write $D/x.y4m: No space left on device" -o "$D/x.y4m" --end 2
"$BIN/iface-render" -q --size 320x240 -c "$F" -o - --end 1 <"$K" >/dev/full 2>"$TMP/err"
st=$?
[ $st = 1 ] && grep -q "cannot write to standard output: No space left on device" "$TMP/err" ||
	{ echo "FAIL /dev/full: exit $st: $(cat "$TMP/err")"; status=1; }
exit $status
