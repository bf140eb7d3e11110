# smoke.sh - the fuzz harnesses in make check: each target replays its
# seeds and its regression corpus (tests/fuzz/regressions/TARGET: every
# input that once crashed it), then fuzzes FUZZ_SMOKE_RUNS (1000) inputs
# from a fixed seed, two targets at a time: a count, not a time, so that
# a faster machine does not search further than the tree was checked (the
# mutations follow the seed; the coverage of a few targets, gltf's, differs
# a little from run to run).  make fuzz is the search for new crashes.  Fails on any crash, leak, timeout
# or memory blow-up; the input is left in build/fuzz/crashes/TARGET/.
# make fuzz runs them for longer (tests/fuzz/run).
set -u
for t in "$TESTS"/fuzz/*.c; do
	n=${t##*/}; n=${n%.c}
	[ "$n" = fuzz ] && continue
	[ -x "$TESTS/../build/fuzz/$n" ] || { echo "skip: build/fuzz/$n is not built (clang missing? scripts/setup installs it)"; exit 77; }
done
FUZZ_SEED=1 "$TESTS/fuzz/run" --smoke --runs "${FUZZ_SMOKE_RUNS:-1000}" --seconds 60 --jobs 2
