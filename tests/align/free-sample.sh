# iface-align --free on the segmentation kit's sample, without its
# transcript: the recognised phones (silences and pauses left out) must be
# close to the transcript's "ky o: w a i i t e N k i d a".  Phone accuracy
# (N - S - D - I)/N by minimum edit distance; measured 84.6% (11 of 13:
# "ky o: w a r i t e N ch i d a"), asserted >= 75%.
[ -n "$SHARED" ] || { echo "needs ../shared"; exit 77; }
set -e
"$BIN/iface-align" --free "$SHARED/data/speech/ja/segkit-sample.wav" >"$TMP/out"
grep -q '^# mode=free grammar=syllable' "$TMP/out"
grep -q '^# model=hmmdefs_monof_mix16_gid.binhmm warp=1.00 ' "$TMP/out"
grep -v '^#' "$TMP/out" | awk -v ref="ky o: w a i i t e N k i d a" '
{ if (NR > 1 && $1 != prev) { print "not contiguous at " $1; exit 1 } prev = $2
  if ($3 != "silB" && $3 != "silE" && $3 != "sp") h[++m] = $3 }
END {
	n = split(ref, r, " ")
	for (i = 0; i <= n; i++) d[i, 0] = i
	for (j = 0; j <= m; j++) d[0, j] = j
	for (i = 1; i <= n; i++) for (j = 1; j <= m; j++) {
		s = d[i-1, j-1] + (r[i] != h[j])
		if (d[i-1, j] + 1 < s) s = d[i-1, j] + 1
		if (d[i, j-1] + 1 < s) s = d[i, j-1] + 1
		d[i, j] = s
	}
	acc = 100 * (n - d[n, m]) / n
	printf "phone accuracy %.1f%% (%d phones recognised)\n", acc, m
	exit acc < 75
}'
