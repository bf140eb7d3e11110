# iface-align --adapt (MLLR of the model's means from the utterance, then a
# second pass, lib/asr/mllr.h) on the segmentation kit's sample: the adaptation
# must be applied and must fit the audio better: its "# adapt=" line names a
# full transform for speech and a bias for silence (204 frames, 55 of them
# silence: fewer than the full transform's 100), the path's log-likelihood
# rises (measured -10603.3 -> -10147.4) and so does every phone's score;
# the same phones come out, contiguous, and every boundary stays within
# 30 ms of the unadapted one (the largest move: silE, +20 ms).  --no-adapt
# writes no adapt= line, nor does forced alignment by default; two
# iterations say rounds=2; with --child the winner alone is adapted and
# the candidate lines keep the first pass's log-likelihoods; free mode
# adapts by default, and not with --no-adapt; a model without Gaussians
# (CMU Sphinx) is named in a warning, not adapted.  The noise adaptation
# (on by default, tests/align/noise-adapt.sh) is turned off here, so that
# MLLR is compared with the model as trained.
[ -n "$SHARED" ] || { echo "needs ../shared"; exit 77; }
set -e
wav=$SHARED/data/speech/ja/segkit-sample.wav
ph='ky o: w a | i i t e N k i d a'
"$BIN/iface-align" --no-noise-adapt --no-adapt -p "$ph" "$wav" >"$TMP/plain"
"$BIN/iface-align" --no-noise-adapt --adapt -p "$ph" "$wav" >"$TMP/adapted"
! grep -q '^# adapt=' "$TMP/plain"
grep -q '^# adapt=mllr rounds=1 classes=fb frames=204$' "$TMP/adapted"
loglik() { sed -n 's/^# model=.* loglik=\([-0-9.]*\).*/\1/p' "$1"; }
awk -v a="$(loglik "$TMP/plain")" -v b="$(loglik "$TMP/adapted")" 'BEGIN {
	printf "log-likelihood %.1f unadapted, %.1f adapted\n", a, b; exit !(b > a + 100) }'
paste <(grep -v '^#' "$TMP/plain") <(grep -v '^#' "$TMP/adapted") | awk '
	{ if ($3 != $7) { print "phone " NR ": " $3 " became " $7; bad = 1 }
	  if ($8 <= $4) { print $3 " scored " $8 " adapted, " $4 " unadapted"; bad = 1 }
	  d = $5 - $1; if (d < 0) d = -d; if (d > worst) worst = d
	  if (NR > 1 && $5 != prev) { print "not contiguous at " $5; bad = 1 } prev = $6 }
	END { printf "largest boundary move %.3f s\n", worst; exit bad || worst > 0.030 }'
"$BIN/iface-align" --no-noise-adapt --adapt --adapt-iterations 2 -p "$ph" "$wav" | grep -q '^# adapt=mllr rounds=2 '
"$BIN/iface-align" --no-noise-adapt -p "$ph" "$wav" | cmp - "$TMP/plain"
! "$BIN/iface-align" -p "$ph" "$wav" | grep -q '^# adapt='
"$BIN/iface-align" --child --no-adapt -p "$ph" "$wav" | grep '^# candidate=' >"$TMP/cand"
"$BIN/iface-align" --child --adapt -p "$ph" "$wav" >"$TMP/child"
grep '^# candidate=' "$TMP/child" | cmp - "$TMP/cand"
[ "$(grep -c '^# adapt=mllr rounds=1 ' "$TMP/child")" = 1 ]
"$BIN/iface-align" --free "$wav" | grep -q '^# adapt=mllr rounds=1 classes=fb '
! "$BIN/iface-align" --free --no-adapt "$wav" | grep -q '^# adapt='
sphinx=/usr/share/pocketsphinx/model/en-us/en-us
if [ -f "$sphinx/mdef" ]; then
	"$BIN/iface-align" --adapt --lang en --text "hello world" "$wav" 2>"$TMP/err" >"$TMP/en"
	grep -q 'has no Gaussians of its own (CMU Sphinx): not adapted' "$TMP/err"
	! grep -q '^# adapt=' "$TMP/en"
fi
