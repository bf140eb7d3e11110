# Conformance with Julius 4.6 (segmentation kit) on the kit's own sample,
# with both of the kit's models: every phone boundary on Julius' frame with
# Julius' algorithm (--no-noise-adapt), and within one frame of it with the
# defaults (the noise-adaptive second pass, noiseadapt.h, moves the
# triphone model's ky a frame later).
# The references are Julius' own forced alignments (-palign, first and last
# frame of each unit) in ../shared/data/speech/ja/segkit-sample.julius-
# {mono,tri}.txt; our boundary before frame b is written at b*10 + 7.5 ms
# (alignjob.h), so b = (start - 0.0075) / 0.010.  Julius' triphone names
# ("ky-o:+w[y-o:+w]") are compared by their centre phone.  Prints the
# boundaries per model.
[ -n "$SHARED" ] || { echo "needs ../shared"; exit 77; }
set -e
models=$TESTS/../acoustic-models/julius-segkit
for run in mono tri mono-default tri-default; do
	m=${run%-default}
	args=(--no-noise-adapt) slack=0
	[ "$m" != "$run" ] && args=() slack=1
	case $m in
	mono) model=$models/hmmdefs_monof_mix16_gid.binhmm ;;
	tri) model=$models/hmmdefs_ptm_gid.binhmm ;;
	esac
	ref=$SHARED/data/speech/ja/segkit-sample.julius-$m.txt
	"$BIN/iface-align" ${args[@]+"${args[@]}"} -m "$model" -p 'ky o: w a | i i t e N k i d a' "$SHARED/data/speech/ja/segkit-sample.wav" >"$TMP/out"
	grep -v '^#' "$ref" | awk '{ u = $4; sub(/\[.*/, "", u); sub(/.*-/, "", u); sub(/\+.*/, "", u); print $1, u }' >"$TMP/ref"
	grep -v '^#' "$TMP/out" | awk -v m=$run -v slack=$slack '
	FNR == NR { f[++k] = $1; name[k] = $2; next }
	{ j++; b = int(($1 - 0.0075) / 0.010 + 0.5); if (j == 1) b = 0
	  if ($3 != name[j]) { print m ": phone " j " is " $3 ", Julius has " name[j]; bad = 1 }
	  d = b - f[j]; if (d < 0) d = -d; off += d > 0
	  if (d > slack) { print m ": " $3 " starts at frame " b ", Julius " f[j]; bad = 1 }
	  got = got " " b }
	END { if (j != k) { print m ": " j " phones, Julius has " k; bad = 1 }
	      printf "%s: frames%s (%d boundaries, %d off Julius'"'"' frame, at most %d allowed)\n", m, got, k - 1, off, slack * (k - 1); exit bad }' "$TMP/ref" -
done
