# -o writes atomically: a failing run leaves an existing file untouched and
# no temporary file behind.
set -e
cd "$TMP"
echo precious >out.keys
if "$BIN/iface-stylize" --power 0 -o out.keys "$TESTS/stylize/weight-range.in" 2>/dev/null; then exit 1; fi
[ "$(cat out.keys)" = precious ]
[ "$(ls | wc -l)" -eq 1 ]
"$BIN/iface-stylize" --power 0 -o out.keys "$TESTS/stylize/keys-native.in"
head -1 out.keys | grep -qx '# iface-keys 1'
[ "$(ls | wc -l)" -eq 1 ]
