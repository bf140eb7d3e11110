# Corrupt, truncated and unsupported model files: one line on stderr,
# exit 2, nothing on stdout.
set -u
model=$TESTS/../acoustic-models/julius-segkit/hmmdefs_monof_mix16_gid.binhmm
wav=$TESTS/align/short.wav
status=0
expect() {  # name file pattern
	"$BIN/iface-align" -m "$2" -p 'a' "$wav" >"$TMP/out" 2>"$TMP/err"
	local rc=$?
	if [ $rc -ne 2 ] || [ -s "$TMP/out" ] || [ "$(wc -l <"$TMP/err")" -ne 1 ] || ! grep -q -- "$3" "$TMP/err"; then
		echo "FAIL $1: exit $rc, stderr: $(cat "$TMP/err")"; status=1
	else
		echo "ok $1: $(cat "$TMP/err")"
	fi
}
head -c 100000 "$model" >"$TMP/truncated.binhmm"
expect truncated "$TMP/truncated.binhmm" "corrupt or truncated binhmm"
head -c 20 "$model" >"$TMP/short.binhmm"
expect "truncated header" "$TMP/short.binhmm" "corrupt or truncated binhmm"
: >"$TMP/empty.binhmm"
expect empty "$TMP/empty.binhmm" "not an acoustic model"
{ head -c 300000 "$model"; head -c 1000 /dev/zero | tr '\0' '\377'; tail -c +301001 "$model"; } >"$TMP/garbled.binhmm"
expect garbled "$TMP/garbled.binhmm" "corrupt or truncated binhmm"
printf 'JBINHMM\nxxxx' >"$TMP/header.binhmm"
expect "bad header" "$TMP/header.binhmm" "unknown header\|corrupt or truncated"
# the parameter kind (a big-endian short at byte 117): PLP_E_D_N_Z
{ head -c 117 "$model"; printf '\011\313'; tail -c +120 "$model"; } >"$TMP/plp.binhmm"
expect "unsupported feature type" "$TMP/plp.binhmm" "PLP_E_N_D_Z cannot be produced"
expect "missing file" "$TMP/nonexistent.binhmm" "cannot open"
exit $status
