# tests/denoise/estimates.sh - iface-denoise --estimates and the tool that
# reads them, scripts/tracking-error.c.  The file has the documented header,
# one line per STFT frame with its start time and 3 x 24 numbers; asking for
# it does not change the audio; for noise alone the noise estimate follows
# the observation (mean difference under 1 nat) and the clean estimate
# stays well under it; with logmmse, or to a directory that does not exist,
# it is refused with one line and nothing on stdout, and so is '-E -' while
# the WAV goes to stdout too (with -o OUT the estimates go there).  tracking-error, given
# the same estimates as "with speech" and "alone", reports a leak of 0 in
# every bin, and refuses a truncated file with one line naming its line.
. "$TESTS/denoise/lib.bash"

speech clean.wav "きょうはいいてんきですね。"
len=$(soxi -D clean.wav)
sox -n -r 16000 -b 16 noise.wav synth "$len" pinknoise vol 0.05
sox -m clean.wav noise.wav -e floating-point -b 32 mix.wav
n=$(soxi -s mix.wav)
"$BIN/iface-denoise" mix.wav >plain.wav || fails=$((fails + 1))
"$BIN/iface-denoise" -E mix.est mix.wav >with.wav || fails=$((fails + 1))
check "--estimates leaves the audio as it was" "$(cmp -s plain.wav with.wav && echo 1 || echo 0)" '==' 1
check "first line" "$(head -1 mix.est)" '==' '# iface-denoise-estimates 1'
frames=$(sed -n 2p mix.est | sed 's/.*frames=\([0-9]*\).*/\1/')
check "one line per frame" "$(grep -vc '^#' mix.est)" '==' "$frames"
check "frames for $n samples (hop 160, 3 frames reach before sample 0)" "$frames" '==' $(((n + 159) / 160 + 2))
check "numbers per line" "$(grep -v '^#' mix.est | awk '{ print NF }' | sort -u | tr '\n' ' ')" '==' '73 '
check "first frame's start (s)" "$(grep -v '^#' mix.est | head -1 | cut -d' ' -f1)" '==' -0.020
"$BIN/iface-denoise" -E noise.est noise.wav >/dev/null || fails=$((fails + 1))
gap() {  # FILE FROM TO: mean over frames and bands of column block TO minus block FROM (1 observed, 2 noise, 3 clean)
	grep -v '^#' "$1" | awk -v a=$2 -v b=$3 '{ for (d = 0; d < 24; d++) { s += $(2 + 24 * (b - 1) + d) - $(2 + 24 * (a - 1) + d); n++ } } END { print s / n }'
}
g=$(gap noise.est 1 2)
check "noise alone: |noise estimate - observed| (nat)" "$(awk -v g=$g 'BEGIN { print g < 0 ? -g : g }')" '<' 1
check "noise alone: clean estimate - observed (nat)" "$(gap noise.est 1 3)" '<' -2
"$BIN/iface-denoise" -E - -o out.wav mix.wav >stdout.est || fails=$((fails + 1))
check "-E - with -o OUT: the estimates on stdout" "$(cmp -s stdout.est mix.est && echo 1 || echo 0)" '==' 1
for args in "-m logmmse -E x.est mix.wav" "-E no/such/dir/x.est mix.wav" "-E - mix.wav"; do
	"$BIN/iface-denoise" $args >out.wav 2>err.txt
	check "'$args': exit status" "$([ $? -ne 0 ] && echo nonzero)" '==' nonzero
	check "'$args': one line on stderr" "$(wc -l <err.txt)" '==' 1
	check "'$args': nothing on stdout" "$(wc -c <out.wav)" '==' 0
	echo "  $(cat err.txt)"
done

# the benchmarks' helper as make bench-tools built it (a prerequisite of
# make check), with the build's flags: the sanitizers' under make SAN=1
units=${IFACE_UNITS:-build/release/tests}
tool=$TESTS/../$units/../bench/tracking-error
[ -x "$tool" ] || { echo "FAIL no $tool (make bench-tools builds it)"; exit 1; }
ln -s "$tool" tracking-error
./tracking-error mix.est mix.est noise.wav clean.wav >table.txt || fails=$((fails + 1))
cat table.txt
check "same estimates twice: bins with a leak of 0" "$(awk 'NR > 2 && $NF == "+0.00"' table.txt | wc -l)" '==' 4
check "the cells' shares add up to 100 %" "$(awk 'NR > 2 { s += $2 } END { printf "%.0f", s }' table.txt)" '==' 100
head -100 mix.est >short.est
./tracking-error short.est mix.est noise.wav clean.wav >out.txt 2>err.txt
check "truncated estimates: exit status" $? '==' 2
check "truncated estimates: one line on stderr" "$(wc -l <err.txt)" '==' 1
echo "  $(cat err.txt)"
sed '50s/ [^ ]*$//' mix.est >cut.est
./tracking-error cut.est mix.est noise.wav clean.wav >out.txt 2>err.txt
check "a line one number short: one line naming line 50" "$(grep -c 'cut.est:50:' err.txt)" '==' 1
echo "  $(cat err.txt)"
finish
