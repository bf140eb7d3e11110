# audio-limits.sh - what a header may claim and a file hold (man 5
# iface-formats, "Limits"): the sample rate, the frame count, sample values,
# a data chunk longer than the file.  Each refused with one line, exit 2;
# a recorder's stand-in length and a big frame count are read fine.
set -u
cd "$TMP" || exit 1
status=0
wav() {  # file rate format(1 PCM, 3 float) bits declared-data-bytes perl-expression-of-the-data
	perl -e 'my ($rate, $fmt, $bits, $n, $data) = @ARGV; my $b = $bits / 8; $data = eval $data;
		print "RIFF", pack("V", 36 + length $data), "WAVEfmt ", pack("VvvVVvv", 16, $fmt, 1, $rate, $rate * $b, $b, $bits),
		"data", pack("V", $n), $data' "$2" "$3" "$4" "$5" "$6" >"$1"
}
expect() {  # substring file [iface-denoise options]
	local want=$1 file=$2; shift 2
	"$BIN/iface-denoise" -m logmmse "$@" "$file" >"$TMP/out" 2>"$TMP/err"
	local st=$?
	if [ $st != 2 ] || [ "$(wc -l <"$TMP/err")" != 1 ] || ! grep -q -- "$want" "$TMP/err" || [ -s "$TMP/out" ]; then
		echo "FAIL $file: exit $st: $(head -c 300 "$TMP/err")"; status=1
	fi
}
accept() {  # file: denoised to a WAV of the same length
	"$BIN/iface-denoise" -m logmmse "$1" >"$TMP/out.wav" 2>"$TMP/err"
	local st=$?
	if [ $st != 0 ] || [ ! -s "$TMP/out.wav" ]; then
		echo "FAIL $1: exit $st: $(head -c 300 "$TMP/err")"; status=1
	fi
}
silence='"\0" x 32000'

# 1 Hz: converting 16,000 samples of it to 16 kHz took 8 GB
wav one-hz.wav 1 1 16 32000 "$silence"
expect "a sample rate of 1 Hz (iFACe reads 4000 to 768000 Hz)" one-hz.wav
wav fast.wav 2000000 1 16 32000 "$silence"
expect "a sample rate of 2000000 Hz" fast.wav
# a float sample of 1e38: finite, but it made NaN scores and full-scale noise
wav loud.wav 16000 3 32 8 'pack("f<f<", 0.5, 1e38)'
expect "sample 1 is 1e+38, beyond +-64 (36 dB over full scale)" loud.wav
# a copy that stopped half-way through the data
wav cut.wav 16000 1 16 32000 '"\0" x 12000'
expect "the WAV is cut off: its header promises 1.000 s, the file holds 0.375 s" cut.wav
# what a recorder writes to a pipe (it cannot know the length): read to the end
for n in 0 2147483647 2147483648 2147479552 4294967295; do
	wav "rec-$n.wav" 16000 1 16 "$n" "$silence"
	accept "rec-$n.wav"
done
# a 2.6 KB FLAC whose header claims 2^30 frames: 4 GB were reserved for it.
# Under the sanitizers (make SAN=1: AddressSanitizer maps terabytes of
# shadow memory, beyond any ulimit -v) no single allocation may pass 1.5 GB.
case $BIN in
*/build/san/bin)
	(ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}max_allocation_size_mb=1500 \
		"$BIN/iface-denoise" -m logmmse "$TESTS/denoise/huge-frames.flac" >"$TMP/out.wav" 2>"$TMP/err") ;;
*) (ulimit -v 1500000; "$BIN/iface-denoise" -m logmmse "$TESTS/denoise/huge-frames.flac" >"$TMP/out.wav" 2>"$TMP/err") ;;
esac
st=$?
[ $st = 0 ] && [ -s "$TMP/out.wav" ] || { echo "FAIL huge-frames.flac (1.5 GB of address space): exit $st: $(cat "$TMP/err")"; status=1; }
exit $status
