# no-context.sh - when OSMesa gives no OpenGL 3.3 core context (here Mesa is
# told to offer 2.1 at most, MESA_GL_VERSION_OVERRIDE), iface-render fails
# as a system failure: exit 1, one line on stderr, and no output file (not
# even a temporary one) left.
set -u
mkdir -p "$TMP/out"
MESA_GL_VERSION_OVERRIDE=2.1 "$BIN/iface-render" -q --size 32x24 -c "$TESTS/fixtures/face" -o "$TMP/out/x.mp4" \
	<"$TESTS/render/face.keys" >"$TMP/stdout" 2>"$TMP/stderr"
st=$?
lines=$(wc -l <"$TMP/stderr")
if [ $st != 1 ] || [ "$lines" != 1 ] || ! grep -q "cannot create an OpenGL 3.3 core context through OSMesa" "$TMP/stderr"; then
	echo "exit $st, $lines lines: $(cat "$TMP/stderr")"; exit 1
fi
if [ -n "$(ls -A "$TMP/out")" ] || [ -s "$TMP/stdout" ]; then
	echo "output left: $(ls -A "$TMP/out")"; exit 1
fi
echo "exit 1: $(cat "$TMP/stderr")"
