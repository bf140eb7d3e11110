# A WAV written to a pipe claims ~2 GB in its header; iface-wavfix writes
# the real lengths in (soxi then reads the right duration, the samples are
# untouched), and leaves a right header, a file that is not a WAV and a
# WAV without its data chunk as they are.
set -e
command -v sox >/dev/null || { echo "needs sox"; exit 77; }
sox -n -r 16000 -b 16 -c 1 -t wav - synth 0.5 sine 440 2>/dev/null | cat >"$TMP/streamed.wav"
size=$(stat -c %s "$TMP/streamed.wav")
u32() { od -A n -t u4 -j "$2" -N 4 "$1" | tr -d ' '; }
data_at=$(grep -abo data "$TMP/streamed.wav" | head -n 1 | cut -d: -f1)
[ "$(u32 "$TMP/streamed.wav" $((data_at + 4)))" -gt "$size" ] || { echo "sox wrote a right header: nothing to test"; exit 77; }
cp "$TMP/streamed.wav" "$TMP/before.wav"
msg=$("$BIN/iface-wavfix" -v "$TMP/streamed.wav" 2>&1)
[ "$msg" = "iface-wavfix: $TMP/streamed.wav: lengths written into the header" ] || { echo "message: $msg"; exit 1; }
[ "$(u32 "$TMP/streamed.wav" 4)" = $((size - 8)) ] || { echo "RIFF size $(u32 "$TMP/streamed.wav" 4), expected $((size - 8))"; exit 1; }
[ "$(u32 "$TMP/streamed.wav" $((data_at + 4)))" = $((size - data_at - 8)) ] || { echo "data size wrong"; exit 1; }
[ "$(soxi -D "$TMP/streamed.wav")" = 0.500000 ] || { echo "soxi reads $(soxi -D "$TMP/streamed.wav") s"; exit 1; }
cmp <(tail -c +$((data_at + 9)) "$TMP/before.wav") <(tail -c +$((data_at + 9)) "$TMP/streamed.wav") || { echo "samples changed"; exit 1; }
# fixed once, a second run finds nothing to do
cp "$TMP/streamed.wav" "$TMP/fixed.wav"
msg=$("$BIN/iface-wavfix" -v "$TMP/streamed.wav" 2>&1)
[ -z "$msg" ] && cmp "$TMP/streamed.wav" "$TMP/fixed.wav" || { echo "a right header was changed"; exit 1; }
# not a WAV; a WAV cut before its data chunk
printf 'RIFF\377\377\377\177WAVEfmt ' >"$TMP/cut.wav"
printf 'just text, no RIFF header at all' >"$TMP/text.txt"
cp "$TMP/cut.wav" "$TMP/cut.before"; cp "$TMP/text.txt" "$TMP/text.before"
"$BIN/iface-wavfix" "$TMP/cut.wav" "$TMP/text.txt"
cmp "$TMP/cut.wav" "$TMP/cut.before" && cmp "$TMP/text.txt" "$TMP/text.before"
# a file that cannot be opened: exit 1 (a system failure)
set +e
"$BIN/iface-wavfix" "$TMP/no-such.wav" 2>"$TMP/err"
s=$?
set -e
[ $s = 1 ] || { echo "exit status $s for a missing file, expected 1"; exit 1; }
grep -q "no-such.wav: cannot open: No such file" "$TMP/err"
echo "streamed WAV fixed ($size bytes), others left alone"
