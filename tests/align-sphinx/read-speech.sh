# Real read English (pocketsphinx-testdata's goforward.raw, "go forward ten
# meters") aligned with --lang en by two different Sphinx models: en-us
# (PTM, sendump, binary mdef, DCT front end) and an4_ci_cont (continuous,
# mixture_weights, text mdef, legacy front end).  Their phone boundaries
# must agree (mean within 30 ms, each within 100 ms) and the speech must
# start where the recording's does (after 0.35 s of silence).  Skipped
# without pocketsphinx-en-us, pocketsphinx-testdata or sox.
set -u
data=/usr/share/pocketsphinx/test/data
en=/usr/share/pocketsphinx/model/en-us/en-us
[ -f "$en/mdef" ] && [ -f "$data/goforward.raw" ] && [ -f "$data/an4_ci_cont/mdef" ] && command -v sox >/dev/null || exit 77
sox -t raw -r 16000 -e signed -b 16 -c 1 "$data/goforward.raw" "$TMP/gf.wav" || exit 1
for m in en-us:$en an4:$data/an4_ci_cont; do
	"$BIN/iface-align" -q --lang en -m "${m#*:}" --text "Go forward ten meters." "$TMP/gf.wav" >"$TMP/${m%%:*}" 2>"$TMP/err" ||
		{ cat "$TMP/err"; exit 1; }
done
paste <(grep -v '^#' "$TMP/en-us") <(grep -v '^#' "$TMP/an4") | awk '
	{ n++; if ($3 != $7) { print "FAIL phone " n ": " $3 " and " $7; bad = 1 }
	  d = $1 - $5; if (d < 0) d = -d; sum += d; if (d > max) max = d
	  if (n == 2 && $1 < 0.35) { print "FAIL speech starts at " $1; bad = 1 } }
	END { ok = !bad && n == 18 && sum / n < 0.03 && max < 0.1
	      printf "%s %d phones, boundaries of the two models: mean difference %.1f ms, largest %.1f ms\n", ok ? "ok" : "FAIL", n, 1000 * sum / n, 1000 * max
	      exit !ok }'
