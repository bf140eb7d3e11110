# The booth with a microphone (tmux): a stand-in arecord on PATH streams a
# WAV to its standard output, with the header a recorder writes
# to a pipe (a data length of 2 GB: it cannot know the real one), until the
# booth stops it with SIGINT.  The take streams straight into iface run;
# take-1.mp4 must have video and sound as long as what was recorded.
# Needs ../shared and tmux.
. "$TESTS/pipeline/tmux.bash"
mkdir -p fakebin
sox "$W/segkit-sample.wav" -r 16000 -c 1 -b 16 -e signed -t raw take.raw
# (perl: a job started in the background by a script has SIGINT ignored, and
# a shell cannot trap a signal ignored on entry; arecord sets its handler)
cat >fakebin/arecord <<'EOS'
#!/usr/bin/perl
# arecord -q -f S16_LE -r 16000 -c 1 -t wav -: the header arecord writes to a
# pipe (it cannot know the length), the sample, then silence until SIGINT
$SIG{INT} = sub { exit 0 };
$| = 1;
binmode STDOUT;
my $n = 0x80000000;
print "RIFF", pack("V", $n + 36), "WAVEfmt ", pack("VvvVVvv", 16, 1, 1, 16000, 32000, 2, 16), "data", pack("V", $n);
open(my $f, "<", $ENV{TAKE_RAW}) or die "take.raw: $!";
binmode $f;
local $/;
print <$f>;
while (1) { print "\0" x 3200; select(undef, undef, undef, 0.1); }
EOS
chmod +x fakebin/arecord
{ echo "# test lines"; echo "一つ目の台詞"; cat "$W/segkit-sample.txt"; } >lines.txt
export TAKE_RAW=$TMP/take.raw PATH=$TMP/fakebin:$PATH
booth_start "--lines lines.txt --out '$TMP/out'"
wait_for '\[1-2\] pick a line' 20
tmux send-keys -t "$session" 2
wait_for "Line 2:" 10
tmux send-keys -t "$session" r
wait_for 'speak now, press any key to stop' 10
sleep 3                                          # the sample (2.06 s), then some silence
tmux send-keys -t "$session" x
wait_for "Playing $TMP/out/take-1.mp4" 30
wait_for '^video,[1-9]' 300                      # the player read the stream
wait_for '\[r\] retry' 30
tmux send-keys -t "$session" q
wait_for 'BOOTH-EXITED 0' 10
[ -s out/take-1.mp4 ]
v=$(ffprobe -v error -select_streams v -show_entries stream=duration -of csv=p=0 out/take-1.mp4)
a=$(ffprobe -v error -select_streams a -show_entries stream=duration -of csv=p=0 out/take-1.mp4)
awk -v v="$v" -v a="$a" 'BEGIN { exit !(v >= 2.06 && v < 10 && a >= 2.06 && a < 10 && v - a < 0.05 && a - v < 0.05) }' ||
	{ echo "take-1.mp4: video '$v' s, audio '$a' s (recorded 2.06 s and some silence)"; exit 1; }
