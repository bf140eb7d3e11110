# tests/align/refused.bash - sourced by the script tests of compiled images
# (model-image.sh, grammar-image.sh): refused PATTERN PROGRAM ARGS... runs
# the program and holds that it exited 2 with one line on stderr matching
# PATTERN and nothing on stdout (the project's rule for bad input).
refused() {  # pattern args...: exit 2, one line on stderr matching pattern, no stdout
	local pattern=$1 s
	shift
	set +e
	"$@" >"$TMP/out" 2>"$TMP/err"
	s=$?
	set -e
	[ $s = 2 ] || { echo "exit $s, not 2: $*"; cat "$TMP/err"; return 1; }
	[ ! -s "$TMP/out" ] || { echo "stdout written: $*"; return 1; }
	[ "$(wc -l <"$TMP/err")" = 1 ] || { echo "not one line: $*"; cat "$TMP/err"; return 1; }
	grep -q "$pattern" "$TMP/err" || { echo "message: $(cat "$TMP/err")"; return 1; }
}
