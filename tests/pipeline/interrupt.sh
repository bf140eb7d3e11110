# Ctrl-C during iface run leaves no partial output file behind.
[ -n "$SHARED" ] || { echo "needs ../shared"; exit 77; }
W=$SHARED/data/speech/ja
cd "$TMP"
# a background job of a script starts with SIGINT ignored: give it back its
# default, as a terminal's Ctrl-C finds it
setsid env --default-signal=INT "$BIN/iface" run "$W/cv-38852485.wav" -t "$W/cv-38852485.txt" -o out.mp4 -q --size 640x360 &
pid=$!
# wait until the encoder runs (writing out.mp4 under its temporary name),
# then interrupt the whole job
for _ in $(seq 1 600); do compgen -G 'out.mp4.tmp.*' >/dev/null && break; sleep 0.1; done
sleep 0.5
kill -INT -- -$pid
wait $pid
status=$?
[ $status -ne 0 ] || { echo "iface run was not interrupted"; exit 1; }
sleep 0.5
left=$(ls -A)
[ -z "$left" ] || { echo "left behind: $left"; exit 1; }
