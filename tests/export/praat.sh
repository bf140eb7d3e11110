# The TextGrids that iface-export writes, read by Praat itself (Debian's
# praat, run headless with --run): both tiers, every interval contiguous, the
# labels in UTF-8.  Compared with tests/export/praat.golden.
set -eu
command -v praat >/dev/null || { echo "praat is not installed (scripts/setup)"; exit 77; }
: >"$TMP/praat.out"
for f in words line; do
	"$BIN/iface-export" -f textgrid -o "$TMP/$f.TextGrid" "$TESTS/export/$f.phonemes"
	echo "== $f" >>"$TMP/praat.out"
	if ! env -u DISPLAY praat --run "$TESTS/export/textgrid.praat" "$TMP/$f.TextGrid" >>"$TMP/praat.out" 2>&1; then
		cat "$TMP/praat.out"
		exit 1
	fi
done
if [ "${REGEN:-0}" = 1 ]; then cp "$TMP/praat.out" "$TESTS/export/praat.golden"; fi
diff -u "$TESTS/export/praat.golden" "$TMP/praat.out"
