# The .glb files that iface-export writes, imported by Blender's own glTF
# importer (headless): shape keys named after the shapes, and at every frame
# the values of the key stream.  Blender is not in scripts/setup (it is
# large): the test skips where it, or numpy for its importer, is missing.
set -eu
command -v blender >/dev/null || { echo "blender is not installed (apt-get install blender python3-numpy)"; exit 77; }
k=$TESTS/export/line.keys
"$BIN/iface-export" -f glb -c "$TESTS/fixtures/mouth" -o "$TMP/mouth.glb" "$k"
"$BIN/iface-export" -f glb -c "$TESTS/../characters/woman" -o "$TMP/woman.glb" "$k"
for f in mouth woman; do
	status=0
	out=$(blender -b -noaudio --factory-startup --python-exit-code 1 --python "$TESTS/export/blender_check.py" -- "$TMP/$f.glb" "$k" 2>&1) || status=$?
	case $out in
	*"No module named 'numpy'"*) echo "numpy is missing for Blender's glTF importer"; exit 77 ;;
	esac
	[ $status -eq 0 ] && echo "$out" | grep '^blender ' || { echo "$out" | tail -20; exit 1; }
done
