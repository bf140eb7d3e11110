# scripts/bench-lib.sh - what every scripts/bench-* shares: the set-up, the
# timing, the child-like voice and the noise mixing, each done one way.  A
# benchmark begins with
#     . "$(dirname "$0")/bench-lib.sh"
# (after its own `set -eu` or `set -u`).  Sourcing it changes to the
# repository root and sets, each taken from the environment where it is set:
#   BIN            the programs: $IFACE_BIN (default bin), as an absolute path
#   BUILD          the build folder: $IFACE_BUILD (default build/release)
#   TOOLS          the benchmarks' C helpers, built by `make bench-tools`:
#                  $BUILD/bench (segsnr, oracle-mask, tracking-error, espeak-ref)
#   SHARED         the shared test data (default ../shared)
#   IFACE_DATADIR  exported, default this tree: programs from elsewhere
#                  (IFACE_BIN) still find this tree's models and characters
#   LC_ALL         exported as C.UTF-8 (awk's numbers, the kana in sed)
#   BENCH_TMP      a new temporary folder, removed when the script exits (the
#                  EXIT trap is set here; a script that sets its own EXIT
#                  trap calls bench_cleanup from it)
# and defines these functions:
#   bench_best N CMD [ARG...]
#       Runs CMD N times, its standard output thrown away, and prints
#       "CPU WALL": the least CPU seconds (user + sys of CMD and its
#       children, which unlike wall time hardly depends on what else the
#       machine runs) and the least wall-clock seconds of the N runs.  A run
#       that fails prints its standard error and exits 1: call it as
#       t=$(bench_best ...) in a `set -e` script, which then stops too.
#   bench_child_voice IN OUT
#       The child-like voice of every benchmark: sox -D IN OUT pitch 400.
#       Every frequency up 400 cents (x1.26: F0 1.26 times higher, formants
#       as of a vocal tract ~0.8 times as long), the timing unchanged, no
#       dither (-D), so that every run makes the same bytes.  (Until this
#       file the benchmarks had three recipes: bench-free's, this one;
#       bench-align's dithered anew every run; bench-denoise's dithered
#       repeatably, sox -R.)
#   bench_mix CLEAN NOISE SNR OFFSET OUT [--float] [--noise-out FILE]
#       CLEAN with NOISE added at SNR dB (the ratio of mean powers over the
#       whole of CLEAN), the noise read from OFFSET seconds on and looped:
#       iface-mixnoise (man/iface-mixnoise.1), the one mixer.  OUT is a
#       16-bit WAV like a recording, scaled down as a whole where it would
#       clip; with --float a 32-bit float WAV that is never scaled, so that
#       CLEAN is its reference at the same scale (segmental SNR, the
#       denoiser's ceilings); --noise-out FILE also writes the noise as it
#       was added (OUT minus CLEAN).
#   bench_hall_noise
#       Prints the path of the hall noise of the single-noise benchmarks
#       (bench-align, bench-denoise, bench-free, bench-mouth), making it the
#       first time: 60 s, 16 kHz, of a busy hall from the noise corpus
#       (scripts/noise-corpus, built into $BENCH_CORPUS, default
#       build/noise-corpus, when absent): game music, game sound effects, a crowd and three talkers
#       (English, Italian, French) at once, each from its own offset, mixed
#       by sox at fixed levels and normalised, the same bytes on every
#       machine with the same packages.  It replaces
#       ../shared/data/noise/arcade-dev.wav, which was mixed partly from
#       chromium-bsu-data and pocketsphinx-testdata (material reserved for
#       an independent evaluation).  bench-noise is the benchmark that
#       predicts unseen noise; this one keeps the older benchmarks'
#       single-file design.
#   bench_tools NAME...
#       Stops the script, saying to run `make bench-tools`, unless every C
#       helper NAME is built; then run it as "$TOOLS/NAME".
#   bench_skip MESSAGE
#       Prints "BENCH: MESSAGE; skipped" and ends the script with status 0:
#       for a benchmark whose data (../shared, espeak-ng) is not there.
#   bench_cleanup
#       Removes BENCH_TMP (the EXIT trap does it).
cd "$(dirname "${BASH_SOURCE[0]}")/.."
BIN=${IFACE_BIN:-bin}
case $BIN in /*) ;; *) BIN=$PWD/$BIN ;; esac
BUILD=${IFACE_BUILD:-build/release}
TOOLS=$BUILD/bench
SHARED=${SHARED:-../shared}
export IFACE_DATADIR=${IFACE_DATADIR:-$PWD}
export LC_ALL=C.UTF-8
BENCH_NAME=$(basename "$0")
BENCH_TMP=$(mktemp -d "${TMPDIR:-/tmp}/$BENCH_NAME.XXXXXX")
bench_cleanup() { rm -rf "$BENCH_TMP"; }
trap bench_cleanup EXIT

bench_best() {
	local n=$1 i wall user sys cpu best_cpu="" best_wall="" TIMEFORMAT='%3R %3U %3S'
	shift
	for ((i = 0; i < n; i++)); do
		# (bash's time: milliseconds, children included; /usr/bin/time has 10 ms steps)
		if ! { time "$@" >/dev/null 2>"$BENCH_TMP/best.err"; } 2>"$BENCH_TMP/best.time"; then
			echo "$BENCH_NAME: failed: $*" >&2
			cat "$BENCH_TMP/best.err" >&2
			exit 1
		fi
		read -r wall user sys <"$BENCH_TMP/best.time"
		cpu=$(awk -v u="$user" -v s="$sys" 'BEGIN { print u + s }')
		best_cpu=$(awk -v a="$cpu" -v b="$best_cpu" 'BEGIN { print (b == "" || a < b) ? a : b }')
		best_wall=$(awk -v a="$wall" -v b="$best_wall" 'BEGIN { print (b == "" || a < b) ? a : b }')
	done
	printf '%.3f %.3f\n' "$best_cpu" "$best_wall"
}

bench_child_voice() {
	sox -D "$1" "$2" pitch 400
}

bench_mix() {
	local clean=$1 noise=$2 snr=$3 offset=$4 out=$5
	shift 5
	"$BIN/iface-mixnoise" -n "$noise" -s "$snr" --offset "$offset" "$@" -o "$out" "$clean"
}

bench_hall_noise() {
	local corpus=${BENCH_CORPUS:-build/noise-corpus} out f
	out=$corpus/hall-mix.wav
	if [ ! -s "$out" ]; then
		ls "$corpus"/talker-*.wav >/dev/null 2>&1 || scripts/noise-corpus "$corpus" >&2 || exit 1
		for f in music-lincity sfx-pingus crowd-etw talker-allison-en talker-carlo-it talker-june-fr; do
			[ -f "$corpus/$f.wav" ] || { echo "$BENCH_NAME: $corpus/$f.wav missing: rerun scripts/noise-corpus" >&2; exit 1; }
		done
		# each source from its own offset, 60 s; music and effects loudest, as in a game hall
		sox -R -m \
			-v 0.36 "|sox -R $corpus/music-lincity.wav -p trim 20 60" \
			-v 0.32 "|sox -R $corpus/sfx-pingus.wav -p trim 10 60" \
			-v 0.24 "|sox -R $corpus/crowd-etw.wav -p trim 30 60" \
			-v 0.2 "|sox -R $corpus/talker-allison-en.wav -p trim 5 60" \
			-v 0.2 "|sox -R $corpus/talker-carlo-it.wav -p trim 40 60" \
			-v 0.2 "|sox -R $corpus/talker-june-fr.wav -p trim 70 60" \
			-b 16 "$out.part.wav" norm -1 && mv "$out.part.wav" "$out" || { echo "$BENCH_NAME: cannot make $out" >&2; exit 1; }
	fi
	echo "$out"
}

bench_tools() {
	local t
	for t in "$@"; do
		[ -x "$TOOLS/$t" ] || { echo "$BENCH_NAME: no $TOOLS/$t: run 'make bench-tools' first" >&2; exit 1; }
	done
}

bench_skip() {
	echo "$BENCH_NAME: $*; skipped"
	exit 0
}
