# tests/denoise/tracking.sh - the noise estimate follows stationary noise and
# a noise that switches halfway from music to talk (babble of six voices):
# the speech pauses of each half are attenuated and the speech is kept.
# Signal: [0.5 s pause, speech, pause to 3 s] twice; noise switches at 3 s.
# The particle filter runs with --speech-floor -25 so that the pauses show
# how well the noise is tracked, not the -10 dB floor it keeps by default
# within 1.5 s of speech (checked once at the end).
. "$TESTS/denoise/lib.bash"

speech s.wav "きょうはいいてんきです"
silence lead.wav 0.5
len=$(soxi -D s.wav)
silence tail.wav "$(awk -v l=$len 'BEGIN { print 2.5 - l }')"
sox lead.wav s.wav tail.wav half.wav
sox half.wav half.wav target.wav
end1=$(awk -v l=$len 'BEGIN { print 0.5 + l }')
end2=$(awk -v l=$len 'BEGIN { print 3.5 + l }')

sox -R -D -n -r 16000 -b 16 pink.wav synth 6 pinknoise vol 0.08
sox -R -D -n -r 16000 music.wav synth 3 sine 220 sine 277 sine 330 sine 440 remix 1-4 tremolo 3 80 vol 0.3
i=0
for v in en-us en-gb+f3 de fr+m3 es it+f2; do
	i=$((i + 1))
	espeak-ng -v $v -s 170 -w v.wav "one two three four five six seven eight nine ten, the game is over, please insert a coin to continue"
	sox v.wav -r 16000 v$i.wav trim "$(awk -v i=$i 'BEGIN { print i * 0.3 }')" 3
done
sox -m v1.wav v2.wav v3.wav v4.wav v5.wav v6.wav -b 16 talk.wav
sox music.wav talk.wav switch.wav

# attenuation IN OUT FROM TO: dB removed over [FROM, TO)
attenuation() { awk -v a="$(rms_db $1 $3 $4)" -v b="$(rms_db $2 $3 $4)" 'BEGIN { print a - b }'; }
level_change() { awk -v a="$(rms_db target.wav $2 $3)" -v b="$(rms_db $1 $2 $3)" 'BEGIN { d = a - b; print d < 0 ? -d : d }'; }

sox -m -v 1 target.wav -v 1 pink.wav -b 16 stationary.wav
sox -m -v 1 target.wav -v 0.5 switch.wav -b 16 switching.wav
for m in pf logmmse; do
	# 15 dB for the particle filter; the baseline's figure is only recorded
	limit=15; [ $m = logmmse ] && limit=10
	"$BIN/iface-denoise" -m $m -F -25 stationary.wav >out.wav || fails=$((fails + 1))
	check "$m stationary: 1st pause attenuation dB" "$(attenuation stationary.wav out.wav $end1 3)" '>=' $limit
	check "$m stationary: 2nd pause attenuation dB" "$(attenuation stationary.wav out.wav $end2 6)" '>=' $limit
	check "$m stationary: speech level change dB" "$(level_change out.wav 3.5 $end2)" '<=' 2
done
"$BIN/iface-denoise" -F -25 switching.wav >out.wav || fails=$((fails + 1))
check "pf music half: pause attenuation dB" "$(attenuation switching.wav out.wav $end1 3)" '>=' 15
check "pf talk half: pause attenuation dB (2-3 s after the switch)" "$(attenuation switching.wav out.wav $end2 6)" '>=' 6
check "pf music half: speech level change dB" "$(level_change out.wav 0.5 $end1)" "<=" 3
check "pf talk half: speech level change dB" "$(level_change out.wav 3.5 $end2)" "<=" 3
"$BIN/iface-denoise" stationary.wav >out.wav || fails=$((fails + 1))
check "pf default floor: pause attenuation dB" "$(attenuation stationary.wav out.wav $end2 6)" '>=' 9.5
finish
