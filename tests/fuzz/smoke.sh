# smoke.sh - the fuzz harnesses in make check: each target replays its
# seeds and its regression corpus (tests/fuzz/regressions/TARGET: every
# input that once crashed it), then fuzzes for FUZZ_SMOKE_SECONDS (2) from
# a fixed seed, two targets at a time.  Fails on any crash, leak, timeout
# or memory blow-up; the input is left in build/fuzz/crashes/TARGET/.
# make fuzz runs them for longer (tests/fuzz/run).
set -u
for t in "$TESTS"/fuzz/*.c; do
	n=${t##*/}; n=${n%.c}
	[ "$n" = fuzz ] && continue
	[ -x "$TESTS/../build/fuzz/$n" ] || { echo "skip: build/fuzz/$n is not built (clang missing? scripts/setup installs it)"; exit 77; }
done
FUZZ_SEED=1 "$TESTS/fuzz/run" --smoke --seconds "${FUZZ_SMOKE_SECONDS:-2}" --jobs 2
