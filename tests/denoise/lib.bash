# tests/denoise/lib.bash - helpers shared by the iface-denoise script tests
# (sourced, not run: the runner only runs *.sh).  Signals are made with sox
# and espeak-ng; a test skips (exit 77) when either is missing.
set -u
for tool in sox espeak-ng; do
	command -v $tool >/dev/null || { echo "skip: $tool is not installed"; exit 77; }
done
export IFACE_DATADIR=${IFACE_DATADIR:-$TESTS/..}
# every sox call repeatable and undithered: the signals, and so the figures
# checked, are the same on every run (dither made them move by ~1 dB)
export SOX_OPTS="-R -D"
cd "$TMP"
fails=0

# rms_db FILE [FROM TO]: RMS level in dBFS of the whole file or of [FROM, TO) s
rms_db() {
	if [ $# -ge 3 ]; then sox "$1" -n trim "$2" ="$3" stats 2>&1; else sox "$1" -n stats 2>&1; fi |
		awk '/RMS lev dB/ { print $4 }'
}
# check NAME VALUE OP LIMIT: one line of output, counts a failure
check() {
	if awk -v v="$2" -v l="$4" "BEGIN { exit !(v $3 l) }"; then
		echo "ok $1: $2 $3 $4"
	else
		echo "FAIL $1: $2 not $3 $4"
		fails=$((fails + 1))
	fi
}
# speech OUT TEXT [VOICE]: espeak-ng speech at 16 kHz, 16-bit, mono
speech() {
	espeak-ng -v "${3:-ja}" -w "$TMP/espeak.wav" "$2" && sox "$TMP/espeak.wav" -r 16000 -b 16 "$1"
}
# silence OUT SECONDS
silence() { sox -R -D -n -r 16000 -b 16 -c 1 "$1" trim 0 "$2"; }
finish() { [ $fails -eq 0 ]; exit $?; }
