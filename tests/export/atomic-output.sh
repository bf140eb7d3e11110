# -o writes atomically: a failing export leaves an existing file untouched and
# no temporary file behind; a good one replaces it.
set -e
cd "$TMP"
echo precious >out.glb
if "$BIN/iface-export" -f glb -c "$TESTS/fixtures/nosuch" -o out.glb "$TESTS/export/line.keys" 2>/dev/null; then exit 1; fi
if printf '# iface-keys 1\n# shapes A\n0.000 2 a\n' | "$BIN/iface-export" -f vmd -o out.glb 2>/dev/null; then exit 1; fi
[ "$(cat out.glb)" = precious ]
[ "$(ls | wc -l)" -eq 1 ]
"$BIN/iface-export" -f glb -c "$TESTS/fixtures/mouth" -o out.glb "$TESTS/export/line.keys"
[ "$(head -c 4 out.glb)" = glTF ]
[ "$(ls | wc -l)" -eq 1 ]
