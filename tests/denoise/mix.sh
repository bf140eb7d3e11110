# tests/denoise/mix.sh - iface-denoise --mix: the input passed on near
# speech in the share the option says, the noise alone still taken down.
#   --mix 1: within 1.5 s of speech the input passes unsuppressed (the
#     output equals it within 16-bit rounding), while a file of noise alone,
#     where the speech presence is 0, is still attenuated by 15 dB or more;
#   --mix 0.5: a noisy line's lead-in is attenuated less than without it,
#     and by no more than 6 dB (half the input kept).
. "$TESTS/denoise/lib.bash"

speech clean.wav "きょうはいいてんきですね。"
sox -R -D -n -r 16000 -b 16 white.wav synth 4 whitenoise vol 0.05
# a take: 1 s of noise, the line, 1 s of noise (noise 0.05 white under it)
silence lead.wav 1
sox lead.wav clean.wav lead.wav line.wav
sox -R -D -n -r 16000 -b 16 noise.wav synth "$(soxi -D line.wav)" whitenoise vol 0.02
sox -m line.wav noise.wav take.wav
# difference of two files in dB below the first file's level
diff_db() {
	sox -m -v 1 "$1" -v -1 "$2" diff.wav
	awk -v a="$(rms_db "$1")" -v d="$(rms_db diff.wav)" 'BEGIN { print a - d }'
}
"$BIN/iface-denoise" --mix 1 clean.wav >out.wav || fails=$((fails + 1))
check "--mix 1 clean speech passes (dB under the input)" "$(diff_db clean.wav out.wav)" '>=' 60
"$BIN/iface-denoise" --mix 1 white.wav >out.wav || fails=$((fails + 1))
check "--mix 1 noise alone attenuation dB" "$(awk -v a="$(rms_db white.wav)" -v b="$(rms_db out.wav)" 'BEGIN { print a - b }')" '>=' 15
"$BIN/iface-denoise" take.wav >plain.wav || fails=$((fails + 1))
"$BIN/iface-denoise" --mix 0.5 take.wav >half.wav || fails=$((fails + 1))
lead=$(rms_db take.wav 0.1 0.8) plain=$(rms_db plain.wav 0.1 0.8) half=$(rms_db half.wav 0.1 0.8)
check "--mix 0.5 lead-in attenuated less than without (dB)" "$(awk -v a="$lead" -v b="$half" -v c="$plain" 'BEGIN { print (a - c) - (a - b) }')" '>' 3
check "--mix 0.5 lead-in attenuation at most 6 dB" "$(awk -v a="$lead" -v b="$half" 'BEGIN { print a - b }')" '<=' 6.1
finish
