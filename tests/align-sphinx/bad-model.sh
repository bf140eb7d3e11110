# A CMU Sphinx model directory with one file corrupt, truncated or missing:
# one line on stderr naming the file, exit 2, nothing on stdout.  Skipped
# when pocketsphinx-en-us is not installed.
set -u
src=/usr/share/pocketsphinx/model/en-us/en-us
[ -f "$src/mdef" ] || exit 77
wav=$TESTS/align/short.wav
status=0
fresh() {  # a copy of the model in $TMP/m
	rm -rf "$TMP/m"
	mkdir -p "$TMP/m"
	for f in "$src"/*; do ln -s "$f" "$TMP/m/${f##*/}"; done
}
expect() {  # name pattern
	"$BIN/iface-align" --lang en -m "$TMP/m" -p 'AA' "$wav" >"$TMP/out" 2>"$TMP/err"
	local rc=$?
	if [ $rc -ne 2 ] || [ -s "$TMP/out" ] || [ "$(wc -l <"$TMP/err")" -ne 1 ] || ! grep -q -- "$2" "$TMP/err"; then
		echo "FAIL $1: exit $rc, stderr: $(cat "$TMP/err")"; status=1
	else
		echo "ok $1: $(cat "$TMP/err")"
	fi
}
replace() {  # file: the new content comes on stdin
	rm -f "$TMP/m/$1"
	cat >"$TMP/m/$1"
}
fresh; head -c 400000 "$src/means" | replace means
expect "truncated means" "means: truncated file"
fresh; { head -c 500000 "$src/variances"; printf '\377\377\377\177'; tail -c +500005 "$src/variances"; } | replace variances
expect "garbled variances (checksum)" "variances: .*checksum mismatch\|variances: value .* not a finite"
fresh; { head -c 300000 "$src/variances"; printf '\001\002\003\004'; tail -c +300005 "$src/variances"; } | replace variances
expect "variances changed in place (checksum)" "variances: checksum mismatch"
fresh; { cat "$src/means"; printf 'xx'; } | replace means
expect "means with trailing bytes" "means: 2 bytes of unexpected data"
fresh; sed 's/^s3$/s4/' "$src/transition_matrices" | head -c 40 | replace transition_matrices
expect "transition matrices without a header" "transition_matrices: not a Sphinx binary file"
fresh; head -c 1000000 "$src/mdef" | replace mdef
expect "truncated mdef" "mdef: truncated file"
fresh; { printf 'XMDF'; tail -c +5 "$src/mdef"; } | replace mdef
expect "mdef of another kind" "mdef: not a model definition"
fresh; head -c 1000000 "$src/sendump" | replace sendump
expect "truncated sendump" "sendump: truncated file"
fresh; rm "$TMP/m/sendump"
expect "no mixture weights" "no mixture_weights or sendump file"
fresh; printf -- '-feat 1s_c_d\n' | replace feat.params
expect "a feature type the front end cannot make" "only the 1s_c_d_dd feature type"
fresh; printf -- '-lowerf\n' | replace feat.params
expect "feat.params without a value" "feat.params:1: -lowerf has no value"
exit $status
