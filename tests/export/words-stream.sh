# Word lines ("# word START END TEXT") in a phoneme stream: readers keep them
# out of the phones (iface-visemes gives the same keys with or without them),
# and reject malformed or misplaced ones with file:line.  HTK label files
# may carry a score as a fourth field.
set -eu
p=$TESTS/export/words.phonemes
"$BIN/iface-visemes" "$p" >"$TMP/with.keys"
grep -v '^# word' "$p" | "$BIN/iface-visemes" >"$TMP/without.keys"
diff -u "$TMP/without.keys" "$TMP/with.keys"
expect_error() {  # message, stream
	if printf "$2" | "$BIN/iface-visemes" >/dev/null 2>"$TMP/err"; then echo "accepted: $2"; exit 1; fi
	grep -qF "$1" "$TMP/err" || { echo "wanted '$1', got: $(cat "$TMP/err")"; exit 1; }
}
expect_error "stdin:2: expected '# word START END TEXT'" '# iface-phonemes 1\n# word 0.000 zero\n0.000 0.200 silB\n'
expect_error "stdin:3: word 'ka' ends at 0.500, after the last phone (0.400)" '# iface-phonemes 1\n0.000 0.200 silB\n# word 0.200 0.500 ka\n0.200 0.300 k\n0.300 0.400 a\n'
expect_error "stdin:3: word 'ki' starts at 0.200, before the previous word ends (0.300)" '# iface-phonemes 1\n# word 0.000 0.300 ka\n# word 0.200 0.400 ki\n0.000 0.400 a\n'
expect_error "stdin:2: word 'x' from 0.300 to 0.200" '# iface-phonemes 1\n# word 0.300 0.200 x\n0.000 0.400 a\n'
printf '0 2425000 silB -310.125\n2425000 3325000 a -40.5\n' | "$BIN/iface-visemes" --min-frames 0 | grep -q '^0.242 1.000 0.000 0.000 0.000 0.000 a$'
expect_error "stdin:1: too many fields" '0 2425000 silB x\n'
