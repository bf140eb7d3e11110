# Conformance with Julius 4.6 (segmentation kit, monophone model) on the
# kit's own sample: every phone boundary within one frame (10 ms) once both
# use the same time convention (Julius writes the centre of a phone's first
# frame, 5 ms after our boundary: add 0.005 to ours).  Prints the worst.
[ -n "$SHARED" ] || { echo "needs ../shared"; exit 77; }
set -e
julius="silB 0.000 ky 0.2425 o: 0.3325 w 0.5725 a 0.6925 i 0.7725 i 0.8925 t 0.9925 e 1.0825 N 1.1825 k 1.2825 i 1.4025 d 1.4525 a 1.5125 silE 1.6125"
"$BIN/iface-align" -p 'ky o: w a | i i t e N k i d a' "$SHARED/data/speech/ja/segkit-sample.wav" >"$TMP/out"
grep -v '^#' "$TMP/out" | awk -v ref="$julius" '
BEGIN { n = split(ref, r, " "); for (i = 1; i <= n; i += 2) { name[++k] = r[i]; t[k] = r[i + 1] } }
{ j++; if ($3 != name[j]) { print "phone " j " is " $3 ", Julius has " name[j]; bad = 1 }
  if (j > 1) { d = $1 + 0.005 - t[j]; if (d < 0) d = -d; if (d > worst) worst = d; if (d > 0.010 + 1e-9) { print $3 " at " $1 ": Julius " t[j]; bad = 1 } } }
END { if (j != k) { print j " phones, Julius has " k; bad = 1 }
      printf "worst boundary difference %.4f s over %d boundaries\n", worst, k - 1; exit bad }'
