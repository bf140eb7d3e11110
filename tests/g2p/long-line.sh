# A transcript of one very long line (140 kB, no punctuation, digits and
# letters inside) is read in linear time: MeCab gets it a piece at a time
# (its search with forced token boundaries grows with the square of the
# sentence), and every piece reads as the short line does.
set -eu
unit='あい3うえお漢字Ａ'
want=$("$BIN/iface-g2p" --text "$unit")
awk -v u="$unit" 'BEGIN { for (i = 0; i < 10000; i++) printf "%s", u; print "" }' >"$TMP/long.txt"
timeout 20 "$BIN/iface-g2p" "$TMP/long.txt" >"$TMP/out"
got=$(sed "s/$want//g; s/ //g" "$TMP/out")
[ -z "$got" ] || { echo "pieces read differently: ${got:0:200}"; exit 1; }
[ "$(wc -w <"$TMP/out")" -eq $((10000 * $(echo "$want" | wc -w))) ]
