# tests/denoise/bench-noise-tables.sh - scripts/bench-noise's tables from a
# results file (--tables-from): the held-out choice of a denoise variant
# (leave-one-kind-out, by accuracy and by --choose-by deficit) and the
# table of where the gross errors are.  Three kinds, one SNR; "def" gains
# on average but loses 20 points on sfx, "soft" never loses:
#   accuracy: babble1 and sfx held out take def (best on the other kinds),
#             music takes soft;
#   deficit:  babble1 and music take soft (def loses on sfx, one of their
#             other kinds), sfx takes def (it loses on neither babble1 nor
#             music, and is the more accurate there).
set -u
fails=0
cd "$TMP"
cat >results <<'ROWS'
adult short babble1 0 none default 1 u 100 50 30 -400 400
adult short music 0 none default 1 u 100 60 0 0 0
adult short sfx 0 none default 1 u 100 80 0 0 0
adult short babble1 0 denoise def 1 u 100 70 10 0 -300
adult short music 0 denoise def 1 u 100 90 0 0 0
adult short sfx 0 denoise def 1 u 100 60 20 0 500
adult short babble1 0 denoise soft 1 u 100 55 0 0 0
adult short music 0 denoise soft 1 u 100 65 0 0 0
adult short sfx 0 denoise soft 1 u 100 82 0 0 0
ROWS
tables() {  # choose-by
	"$TESTS/../scripts/bench-noise" --tables-from "$TMP/results" --seeds 1 --snr 0 --kinds "babble1 music sfx" \
		--voices adult --lengths short --methods "none denoise" --choose-by "$1"
}
# the held-out row of a kind: "none denoise variants"
row() { awk -v k="$2" '/held out/ { on = 1; next } on && $1 == k { print $2, $3, $NF; exit }' "$1"; }
expect() {  # name got want
	if [ "$2" = "$3" ]; then echo "ok $1: $2"; else echo "FAIL $1: got '$2', want '$3'"; fails=$((fails + 1)); fi
}
tables accuracy >acc.txt || fails=$((fails + 1))
tables deficit >def.txt || fails=$((fails + 1))
expect "accuracy, babble1 held out" "$(row acc.txt babble1)" "50.0 70.0 default/def"
expect "accuracy, music held out" "$(row acc.txt music)" "60.0 65.0 default/soft"
expect "accuracy, sfx held out" "$(row acc.txt sfx)" "80.0 60.0 default/def"
expect "deficit, babble1 held out" "$(row def.txt babble1)" "50.0 55.0 default/soft"
expect "deficit, music held out" "$(row def.txt music)" "60.0 65.0 default/soft"
expect "deficit, sfx held out" "$(row def.txt sfx)" "80.0 60.0 default/def"
# where the gross errors are (accuracy's choice): babble1 raw spread over the
# take, denoised (def) its end cut; sfx denoised (def) ending in the tail
where() { awk -v k="$2" -v m="$3" '/where the gross/ { on = 1; next } on && $1 == k && $2 == m { $1 = $1; print; exit }' "$1"; }
expect "where, babble1 none" "$(where acc.txt babble1 none)" "babble1 none default 30.0 30.0 0.0 0.0 0.0 0.0 0.0"
expect "where, babble1 denoise" "$(where acc.txt babble1 denoise)" "babble1 denoise def 10.0 0.0 0.0 0.0 10.0 0.0 0.0"
expect "where, sfx denoise" "$(where acc.txt sfx denoise)" "sfx denoise def 20.0 0.0 0.0 20.0 0.0 0.0 0.0"
"$TESTS/../scripts/bench-noise" --tables-from "$TMP/results" --choose-by best >/dev/null 2>&1
expect "an unknown --choose-by is refused" "$?" 2
[ $fails -eq 0 ]
