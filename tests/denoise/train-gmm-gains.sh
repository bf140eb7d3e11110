# tests/denoise/train-gmm-gains.sh - iface-train-gmm --gains: every file's
# frames are used once per gain (two gains give twice the training vectors of
# one), the list is recorded in the provenance, the model reads back into
# iface-denoise, and a bad list is refused with one line and exit status 2.
. "$TESTS/denoise/lib.bash"

speech clean.wav "きょうはいいてんきですね。"
vectors() { sed -n 's/.* vectors=\([0-9]*\) .*/\1/p' "$1"; }
"$BIN/iface-train-gmm" -k 2 -i 3 -g 0 -o one.txt clean.wav || fails=$((fails + 1))
"$BIN/iface-train-gmm" -k 2 -i 3 -g -10,0 -o two.txt clean.wav || fails=$((fails + 1))
check "vectors with two gains / with one" "$(awk -v a="$(vectors two.txt)" -v b="$(vectors one.txt)" 'BEGIN { print b ? a / b : 0 }')" '==' 2
check "gains in the provenance" "$(grep -c ' gains_db=-10,0 ' two.txt)" '==' 1
"$BIN/iface-denoise" -g two.txt clean.wav >out.wav || fails=$((fails + 1))
check "the model denoises: output samples" "$(soxi -s out.wav)" '==' "$(soxi -s clean.wav)"
"$BIN/iface-train-gmm" -k 2 -o /dev/null clean.wav >/dev/null || fails=$((fails + 1))
for bad in "1,x" "," "-70" "0,25" "1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17"; do
	"$BIN/iface-train-gmm" -k 2 -g "$bad" -o bad.txt clean.wav 2>err.txt >/dev/null
	check "--gains '$bad': exit status" $? '==' 2
	check "--gains '$bad': one line on stderr" "$(wc -l <err.txt)" '==' 1
	check "--gains '$bad': no model written" "$([ -e bad.txt ] && echo 1 || echo 0)" '==' 0
	echo "  $(cat err.txt)"
done
finish
