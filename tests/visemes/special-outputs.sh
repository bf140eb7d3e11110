#!/usr/bin/env bash
# tests/visemes/special-outputs.sh - -o to something that is not a regular
# file: a named pipe and /dev/null are written in place (an atomic rename
# would have put a regular file where the pipe or the device was), and a
# symbolic link keeps pointing at the file it names, which gets the stream.
set -u
in=$TESTS/visemes/segkit-julius.in
"$BIN/iface-visemes" "$in" >"$TMP/want.keys" || { echo "plain run failed"; exit 1; }
fail=0

mkfifo "$TMP/pipe"
cat "$TMP/pipe" >"$TMP/from-pipe.keys" &
reader=$!
"$BIN/iface-visemes" -o "$TMP/pipe" "$in" || { echo "-o FIFO: exit $?"; fail=1; }
wait "$reader"
[ -p "$TMP/pipe" ] || { echo "the named pipe was replaced"; fail=1; }
cmp -s "$TMP/from-pipe.keys" "$TMP/want.keys" || { echo "the reader of the pipe got other bytes"; fail=1; }

echo old >"$TMP/real.keys"
ln -s real.keys "$TMP/link.keys"
"$BIN/iface-visemes" -o "$TMP/link.keys" "$in" || { echo "-o symlink: exit $?"; fail=1; }
[ -L "$TMP/link.keys" ] || { echo "the symbolic link was replaced by a file"; fail=1; }
cmp -s "$TMP/real.keys" "$TMP/want.keys" || { echo "the file the link names did not get the stream"; fail=1; }

"$BIN/iface-visemes" -o /dev/null "$in" || { echo "-o /dev/null: exit $?"; fail=1; }
if [ ! -c /dev/null ]; then
	echo "/dev/null is no longer a device"
	# put it back (as root, e.g. in CI) so that nothing after this breaks
	[ "$(id -u)" = 0 ] && rm -f /dev/null && mknod -m 666 /dev/null c 1 3
	fail=1
fi

mkdir "$TMP/dir"
if "$BIN/iface-visemes" -o "$TMP/dir" "$in" 2>"$TMP/err"; then
	echo "-o DIRECTORY succeeded"; fail=1
fi
grep -q "is a directory" "$TMP/err" || { echo "-o DIRECTORY: $(cat "$TMP/err")"; fail=1; }
exit $fail
