# iface batch --sshloginfile: a list of 8 lines rendered through GNU Parallel
# on two "hosts" (two logins, 127.0.0.1 and 127.0.0.2, to an sshd this test
# starts: tests/pipeline/sshd.bash), each line's recording, transcript and
# character folder sent and its output fetched; one deliberately broken
# line (a recording that is not audio) is reported as list:line: reason;
# a second run with --resume renders nothing (every output is newer than
# its take) and leaves the outputs as they were.
set -u
command -v parallel >/dev/null || { echo "GNU parallel is not installed (scripts/setup)"; exit 77; }
command -v rsync >/dev/null || { echo "rsync is not installed (scripts/setup)"; exit 77; }
command -v espeak-ng >/dev/null || { echo "espeak-ng is not installed (scripts/setup)"; exit 77; }
. "$TESTS/pipeline/sshd.bash"
sshd_start
cd "$TMP" || exit 1
me=$(id -un)
printf '1/ssh %s %s@127.0.0.1\n1/ssh %s %s@127.0.0.2\n' "$SSH_OPTS" "$me" "$SSH_OPTS" "$me" >logins
mkdir -p takes out
texts=(あい あお いえ うえ おい あう えお)
: >list
for i in "${!texts[@]}"; do
	espeak-ng -v ja -s 150 -w "takes/t$i.wav" "${texts[$i]}" || exit 1
	echo "${texts[$i]}" >"takes/t$i.txt"
	echo "takes/t$i.wav takes/t$i.txt out/line$i.y4m $TESTS/fixtures/mouth" >>list
done
echo "not audio" >takes/broken.wav
echo あい >takes/broken.txt
echo "takes/broken.wav takes/broken.txt out/broken.y4m $TESTS/fixtures/mouth" >>list
# the hosts' iface: notes which address each job came in on, then runs ours
# (with the sanitizers' settings of make SAN=1 check, which ssh does not pass)
{
	echo '#!/bin/sh'
	for v in LSAN_OPTIONS ASAN_OPTIONS UBSAN_OPTIONS; do
		[ -n "${!v:-}" ] && printf 'export %s=%q\n' "$v" "${!v}"
	done
	printf 'echo "$SSH_CONNECTION" | cut -d" " -f3 >>%q/hosts.log\nexec %q "$@"\n' "$TMP" "$BIN/iface"
} >remote-iface
chmod +x remote-iface
opts=(--sshloginfile logins --remote-iface "$TMP/remote-iface" --no-denoise --size 32x24 --fps 10 --samples 1 -q)
status=0
"$BIN/iface" batch list "${opts[@]}" 2>err
s=$?
cat err
[ $s = 1 ] || { echo "FAIL batch exited $s, not 1 (one line fails)"; status=1; }
for i in "${!texts[@]}"; do
	head -c 9 "out/line$i.y4m" 2>/dev/null | grep -q YUV4MPEG || { echo "FAIL out/line$i.y4m did not come back"; status=1; }
done
[ ! -e out/broken.y4m ] || { echo "FAIL the broken line has an output"; status=1; }
grep -q '^iface: failed: list:8: iface-[a-z]*: ' err || { echo "FAIL the broken line is not reported as list:8: the stage's reason"; status=1; }
grep -q 'batch: 7 of 8 lines rendered, 1 failed$' err || { echo "FAIL the summary"; status=1; }
# both hosts took jobs
[ "$(sort -u hosts.log | tr '\n' ' ')" = "127.0.0.1 127.0.0.2 " ] || { echo "FAIL hosts used: $(sort hosts.log | uniq -c | tr '\n' ' ')"; status=1; }
ls -l --time-style=+%s.%N out >before
sleep 1
touch takes/broken.wav
"$BIN/iface" batch list --resume "${opts[@]}" 2>err2
s=$?
cat err2
[ $s = 1 ] || { echo "FAIL the --resume run exited $s, not 1 (the broken line fails again)"; status=1; }
grep -q 'batch: 0 of 8 lines rendered, 1 failed, 7 up to date (--resume)$' err2 || { echo "FAIL the --resume summary"; status=1; }
ls -l --time-style=+%s.%N out >after
cmp -s before after || { echo "FAIL --resume changed the outputs"; diff before after; status=1; }
exit $status
