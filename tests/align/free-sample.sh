# iface-align --free on the segmentation kit's sample, without its
# transcript: the recognised phones (silences and pauses left out) must be
# close to the transcript's "ky o: w a i i t e N k i d a".  Phone accuracy
# (N - S - D - I)/N by minimum edit distance, with the monophone model
# (-m; measured 76.9%: "ky o: w a r i q t e N ch i d a"; asserted >= 75%) and the
# triphone model (the default, and the shared copy named), contexts across
# morae exact (the default: 76.9%, "ky o: w a h i q k e N k i d a";
# asserted >= 75%) and by pseudo-phones (84.6%: "ky o: w a r i g e N k i
# d a"; asserted >= 84%), with --adapt, free mode's default, and its stay
# cap and vowel penalty (before them, chosen by the paper's measure on the
# tuning set, exact contexts gave 84.6%, "... w a i q t e ...": the vowel
# penalty turns the second i of "i i" into "h i"; the paper's measure on
# this sample, 6 of 7 vowels, is the same).  Decoded with both models at
# once, the triphone model wins, compared at its language-model weight.
[ -n "$SHARED" ] || { echo "needs ../shared"; exit 77; }
set -e
ptm=$SHARED/acoustic-models/julius-segkit/hmmdefs_ptm_gid.binhmm
check() {  # min-accuracy expected-meta args...
	local min=$1 meta=$2
	shift 2
	"$BIN/iface-align" --free "$@" "$SHARED/data/speech/ja/segkit-sample.wav" >"$TMP/out"
	grep -q "^# mode=free grammar=syllable .*$meta" "$TMP/out"
	grep -v '^#' "$TMP/out" | awk -v ref="ky o: w a i i t e N k i d a" -v min="$min" -v what="$*" '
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
		printf "%s: phone accuracy %.1f%% (%d phones recognised)\n", what, acc, m
		exit acc < min
	}'
}
mono=$SHARED/acoustic-models/julius-segkit/hmmdefs_monof_mix16_gid.binhmm
check 75 "lm_weight=4.00" -m "$mono"
grep -q '^# model=hmmdefs_monof_mix16_gid.binhmm warp=1.00 ' "$TMP/out"
check 75 "lm_weight=6.00 penalty=0.00 vowel_penalty=-24.00 stay_cap=6 contexts=exact beam=80"
grep -q '^# model=hmmdefs_ptm_gid.binhmm warp=1.00 ' "$TMP/out"
[ -f "$ptm" ] || exit 0
check 75 "lm_weight=6.00 penalty=0.00 vowel_penalty=-24.00 stay_cap=6 contexts=exact beam=80" -m "$ptm"
grep -q '^# model=hmmdefs_ptm_gid.binhmm warp=1.00 ' "$TMP/out"
check 84 "contexts=pseudo beam=150" -m "$ptm" --pseudo-contexts
check 75 "lm_weight=6.00" -m "$mono" -m "$ptm"
grep -q '^# model=hmmdefs_ptm_gid.binhmm warp=1.00 ' "$TMP/out"
grep -q '^# candidate=hmmdefs_monof_mix16_gid.binhmm .* compared=' "$TMP/out"
