# Golden files of the binary formats, compared as hex dumps (od): each case
# below writes a file that must equal tests/export/CASE.hex byte for byte.
# REGEN=1 bash tests/export/binary.sh rewrites the .hex files (review them).
set -eu
export LC_ALL=C
cases=(
	"vmd|-f vmd $TESTS/export/line.keys"
	"vmd-model|-f vmd -c $TESTS/fixtures/mouth $TESTS/export/line.keys"
	"glb|-f glb -c $TESTS/fixtures/mouth $TESTS/export/line.keys"
	"glb-audio|-f glb -c $TESTS/fixtures/mouth --audio $TESTS/fixtures/loudness.wav $TESTS/export/line.keys"
)
status=0
for c in "${cases[@]}"; do
	name=${c%%|*}
	# shellcheck disable=SC2086
	"$BIN/iface-export" ${c#*|} -o "$TMP/$name.bin"
	od -A x -t x1z -v "$TMP/$name.bin" >"$TMP/$name.hex"
	if [ "${REGEN:-0}" = 1 ]; then cp "$TMP/$name.hex" "$TESTS/export/$name.hex"; continue; fi
	if ! diff -u "$TESTS/export/$name.hex" "$TMP/$name.hex" | head -20; then :; fi
	cmp -s "$TESTS/export/$name.hex" "$TMP/$name.hex" || { echo "$name: differs from $name.hex"; status=1; }
done
exit $status
