# English through the CMU Sphinx model (-m its directory, -p ARPAbet): each
# word of a sentence spoken by espeak-ng on its own, the words joined, so
# that where every word lies is known.  The alignment must be contiguous,
# within the audio, put the middle of each aligned word inside that word's
# recording, and score better than the same phones in another order.
# Skipped without pocketsphinx-en-us, espeak-ng or sox.
set -u
model=/usr/share/pocketsphinx/model/en-us/en-us
[ -f "$model/mdef" ] && command -v espeak-ng >/dev/null && command -v sox >/dev/null || exit 77
words=(the quick brown fox jumps over the lazy dog)
prons=("DH AH" "K W IH K" "B R AW N" "F AA K S" "JH AH M P S" "OW V ER" "DH AH" "L EY Z IY" "D AO G")
parts=() spans=() start=0 phones=""
for i in "${!words[@]}"; do
	espeak-ng -v en-us -s 150 -w "$TMP/w$i.wav" "${words[$i]}" || exit 1
	d=$(soxi -D "$TMP/w$i.wav")
	spans+=("$start $(echo "$start + $d" | bc -l)")
	start=$(echo "$start + $d" | bc -l)
	parts+=("$TMP/w$i.wav")
	phones+="${phones:+ | }${prons[$i]}"
done
sox "${parts[@]}" "$TMP/sentence.wav" || exit 1
dur=$(soxi -D "$TMP/sentence.wav")
"$BIN/iface-align" --lang en -m "$model" -p "$phones" "$TMP/sentence.wav" >"$TMP/out" 2>"$TMP/err" || { cat "$TMP/err"; exit 1; }
status=0
# contiguous, inside the audio, the transcript's phones in order
awk -v dur="$dur" -v want="$(echo "$phones" | tr -d '|' | tr -s ' ')" '
	/^#/ { next }
	{ if (NR > 0 && n > 0 && $1 != prev) bad = bad " gap at " $1
	  if ($1 < 0 || $2 > dur + 0.001 || $2 <= $1) bad = bad " bad span " $1 "-" $2
	  prev = $2; n++; if ($3 != "SIL") got = got (got == "" ? "" : " ") $3 }
	END { if (got != want) bad = bad " phones [" got "]"
	      if (prev < dur - 0.02) bad = bad " ends at " prev
	      if (bad != "") { print "FAIL contiguity:" bad; exit 1 } print "ok contiguous, " n " segments in " dur " s" }' "$TMP/out" || status=1
# the middle of each aligned word inside its own recording
awk -v spans="$(printf '%s\n' "${spans[@]}")" -v prons="$(printf '%s\n' "${prons[@]}")" '
	BEGIN { nw = split(spans, s, "\n"); split(prons, p, "\n"); for (i = 1; i <= nw; i++) { split(p[i], ph, " "); len[i] = length(ph) } w = 1; k = 0 }
	/^#/ || $3 == "SIL" { next }
	{ if (k == 0) first = $1; k++
	  if (k == len[w]) { mid = (first + $2) / 2; split(s[w], b, " ")
	    if (mid < b[1] || mid > b[2]) { printf "FAIL word %d: middle %.3f outside %.3f-%.3f\n", w, mid, b[1], b[2]; bad = 1 }
	    else printf "ok word %d at %.3f-%.3f, recorded %.3f-%.3f\n", w, first, $2, b[1], b[2]
	    w++; k = 0 } }
	END { exit bad }' "$TMP/out" || status=1
# a wrong transcript (the words in reverse order) scores worse
rev=""
for ((i = ${#prons[@]} - 1; i >= 0; i--)); do rev+="${rev:+ | }${prons[$i]}"; done
"$BIN/iface-align" --lang en -m "$model" -p "$rev" "$TMP/sentence.wav" >"$TMP/rev" 2>"$TMP/err" || { cat "$TMP/err"; exit 1; }
good=$(sed -n 's/.*loglik=\([-0-9.]*\).*/\1/p' "$TMP/out" | head -1)
badl=$(sed -n 's/.*loglik=\([-0-9.]*\).*/\1/p' "$TMP/rev" | head -1)
if [ "$(echo "$good > $badl" | bc)" = 1 ]; then echo "ok loglik $good beats the reversed transcript's $badl"
else echo "FAIL loglik $good, reversed transcript $badl"; status=1; fi
exit $status
