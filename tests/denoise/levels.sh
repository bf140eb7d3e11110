# tests/denoise/levels.sh - noise alone (white, pink, hum) is attenuated by
# at least 15 dB by the particle filter (8 dB by the log-MMSE baseline), and
# clean speech passes within 1 dB of its level, for both methods.
. "$TESTS/denoise/lib.bash"

sox -R -D -n -r 16000 -b 16 white.wav synth 4 whitenoise vol 0.05
sox -R -D -n -r 16000 -b 16 pink.wav synth 4 pinknoise vol 0.05
sox -R -D -n -r 16000 -b 16 hum.wav synth 4 sine 100 sine 300 sine 1000 remix 1-3 vol 0.1
speech clean.wav "きょうはいいてんきですね。あしたもはれるでしょう。"
for m in pf logmmse; do
	for n in white pink hum; do
		"$BIN/iface-denoise" -m $m $n.wav >out.wav || fails=$((fails + 1))
		# the particle filter must remove 15 dB; the baseline is only recorded
		# (minimum statistics underestimates a noise that is all there is)
		limit=15; [ $m = logmmse ] && limit=8
		check "$m $n attenuation dB" "$(awk -v a="$(rms_db $n.wav)" -v b="$(rms_db out.wav)" 'BEGIN { print a - b }')" '>=' $limit
	done
	"$BIN/iface-denoise" -m $m clean.wav >out.wav || fails=$((fails + 1))
	change=$(awk -v a="$(rms_db clean.wav)" -v b="$(rms_db out.wav)" 'BEGIN { d = a - b; print d < 0 ? -d : d }')
	check "$m clean speech level change dB" "$change" '<=' 1
done
finish
