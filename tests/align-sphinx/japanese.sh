# Japanese through the English CMU Sphinx model and the phone map, on the
# segmentation kit's sample: the output is in Julius phones, a warning says
# that it is less accurate, and the boundaries stay near those of the
# Japanese monophone model (mean within 40 ms, each within 150 ms).  And
# with no Julius model installed, the English model is the default.
# Skipped without pocketsphinx-en-us or ../shared.
set -u
model=/usr/share/pocketsphinx/model/en-us/en-us
[ -f "$model/mdef" ] && [ -n "$SHARED" ] || exit 77
wav=$SHARED/data/speech/ja/segkit-sample.wav
txt=$SHARED/data/speech/ja/segkit-sample.txt
status=0
"$BIN/iface-align" -m "$model" -t "$txt" "$wav" >"$TMP/en" 2>"$TMP/err" || { cat "$TMP/err"; exit 1; }
if grep -q 'warning: aligning Japanese with the English model' "$TMP/err"; then echo "ok warning: $(cat "$TMP/err")"
else echo "FAIL no warning about the phone map"; status=1; fi
"$BIN/iface-align" -t "$txt" "$wav" >"$TMP/ja" 2>/dev/null || exit 1
paste <(grep -v '^#' "$TMP/en") <(grep -v '^#' "$TMP/ja") | awk '
	{ n++; if ($3 != $7) { printf "FAIL phone %d: %s, the Japanese model has %s\n", n, $3, $7; bad = 1 }
	  d = $1 - $5; if (d < 0) d = -d; sum += d; if (d > max) max = d }
	END { if (n != 15) { print "FAIL " n " phones, not 15"; bad = 1 }
	      printf "%s boundaries: mean difference %.1f ms, largest %.1f ms\n", (sum / n < 0.04 && max < 0.15 && !bad) ? "ok" : "FAIL", 1000 * sum / n, 1000 * max
	      exit bad || sum / n >= 0.04 || max >= 0.15 }' || status=1
mkdir -p "$TMP/nodata"
IFACE_DATADIR=$TMP/nodata "$BIN/iface-align" -t "$txt" "$wav" >"$TMP/default" 2>"$TMP/err"
if grep -q '^# model=en-us' "$TMP/default" && grep -q 'English model' "$TMP/err"; then echo "ok without Julius models: the English model, with the warning"
else echo "FAIL without Julius models: $(head -2 "$TMP/default") $(cat "$TMP/err")"; status=1; fi
exit $status
