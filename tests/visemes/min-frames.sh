# The minimum hold (--min-frames) on every phoneme stream of the tests
# (the aligner's goldens of the segmentation kit's sample, the label files
# of tests/visemes and tests/export), at 30 and 24 frames a second, 1 to 3
# frames, against the same keys without it (--min-frames 0):
#  - no key moves by more than half a frame (plus the millisecond that
#    times are written to): every key is one of the unheld keys, in order,
#    with its phone and weights;
#  - every key is on a frame (a hold key within a millisecond of one);
#  - keys that are neither hold keys nor the first or the last are at least
#    N frames apart;
#  - no hold key is dropped: the silences are held as before.
set -u
streams=()
for f in "$TESTS"/align/sample.expected "$TESTS"/align/sample-ptm.expected "$TESTS"/align/sample-child.expected \
	"$TESTS"/visemes/segkit-julius.in "$TESTS"/visemes/audacity.in "$TESTS"/visemes/htk-konnichiwa.in \
	"$TESTS"/visemes/native-scores.in "$TESTS"/visemes/pauses.in "$TESTS"/visemes/late-start.in \
	"$TESTS"/export/line.phonemes "$TESTS"/export/words.phonemes; do
	[ -f "$f" ] && streams+=("$f")
done
[ ${#streams[@]} -ge 8 ] || { echo "only ${#streams[@]} phoneme streams found"; exit 1; }
fail=0
for f in "${streams[@]}"; do
	for fps in 30 24; do
		"$BIN/iface-visemes" --fps $fps --min-frames 0 "$f" >"$TMP/free.keys" || { echo "$f: failed"; exit 1; }
		for n in 1 2 3; do
			"$BIN/iface-visemes" --fps $fps --min-frames $n "$f" >"$TMP/held.keys" || { echo "$f: --min-frames $n failed"; exit 1; }
			awk -v fps=$fps -v n=$n -v name="${f##*/} at $fps fps, --min-frames $n" '
				/^#/ { next }
				FNR == NR { t[++nf] = $1; key[nf] = substr($0, index($0, " ") + 1); next }
				{ h[++nh] = $1; hk[nh] = substr($0, index($0, " ") + 1); hold[nh] = / hold$/ }
				END {
					bad = 0
					# in order, each key is an unheld key at most half a frame
					# (+ 1 ms) away; a hold key written twice matches one key
					j = 1
					for (i = 1; i <= nh; i++) {
						near = (h[i] - t[j])^2 <= (0.5 / fps + 0.0011)^2
						if (i > 1 && hold[i] && hold[i - 1] && hk[i] == hk[i - 1] && h[i] - h[i - 1] < 0.0015 && !(j <= nf && key[j] == hk[i] && near)) continue
						while (j <= nf && !(key[j] == hk[i] && (h[i] - t[j])^2 <= (0.5 / fps + 0.0011)^2)) j++
						if (j > nf) { printf "%s: key %s %s is no unheld key within half a frame\n", name, h[i], hk[i]; bad = 1; break }
						matched[j++] = 1
					}
					for (i = 1; i <= nh; i++) {
						f = h[i] * fps; r = int(f + 0.5)
						if ((f - r)^2 > (0.0011 * fps)^2) { printf "%s: key at %s is not on a frame\n", name, h[i]; bad = 1 }
						if (hold[i]) continue
						if (i == 1 || i == nh) continue
						if (seen && r - last < n) { printf "%s: keys at %s and %s are less than %d frames apart\n", name, lt, h[i], n; bad = 1 }
						seen = 1; last = r; lt = h[i]
					}
					for (j = 1; j <= nf; j++)
						if (key[j] ~ / hold$/ && !matched[j]) { printf "%s: the hold key at %s is gone\n", name, t[j]; bad = 1 }
					exit bad
				}' "$TMP/free.keys" "$TMP/held.keys" || fail=1
		done
	done
done
exit $fail
