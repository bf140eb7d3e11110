/* fuzz.h - what the libFuzzer harnesses of tests/fuzz/ share.
 *
 * Each harness (tests/fuzz/NAME.c, built as build/fuzz/NAME by make fuzz)
 * hands libFuzzer's bytes to one of the project's readers the way the
 * programs do: written to a file, then read by the real reader.  A reader
 * rejects bad input by die_input(), which ends in quick_exit(); the harness
 * is linked with -Wl,--wrap (see FUZZ_WRAP in the Makefile) so that exit()
 * or quick_exit() inside fuzz_call() returns to the harness instead, and
 * everything the reader had taken in that call (malloc'd memory, FILEs and
 * memory streams, file descriptors, libsndfile handles, libsoxr
 * converters) is given back, so that millions of rejected inputs neither
 * leak nor run out of descriptors.  A file mapped inside fuzz_call is a heap copy instead, so
 * that AddressSanitizer sees every read past its end; threads are not
 * started (the loaders then work alone).
 *
 * A harness may also check what the reader accepted (a property the
 * format promises, such as finite numbers or times within the documented
 * limits): fuzz_require() aborts when it does not hold, which libFuzzer
 * reports as a crash like any other.
 */
#ifndef IFACE_FUZZ_H
#define IFACE_FUZZ_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* libFuzzer's entry points, as every harness defines them. */
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerInitialize(int *argc, char ***argv);

/* Write data to the harness' own temporary folder as name (a base name,
 * "input.obj"); returns the full path (valid until the next call with the
 * same name). */
const char *fuzz_file(const uint8_t *data, size_t size, const char *name);
/* The same for a compiled image: a copy of data with its hashes set again
 * by seal (hmmimage_seal, grammarimage_seal) first, so that the reader's
 * checks behind the hashes are reached. */
const char *fuzz_image_file(const uint8_t *data, size_t size, const char *name, void (*seal)(unsigned char *, size_t));
/* The temporary folder (made at the first fuzz_file call). */
const char *fuzz_dir(void);

/* Run fn(arg).  True when it returned, false when the reader rejected the
 * input (it called exit, through die_input or die); then every resource
 * fn had taken is released. */
bool fuzz_call(void (*fn)(void *), void *arg);

/* A stream's round trip: data written as in_name; read_and_write(&rt)
 * reads rt.in and writes what it read to rt.out (out_name), noting in
 * rt.count how many items it read; then read_again(&rt) reads rt.out.
 * What a reader accepts and our writer writes must read again. */
struct fuzz_round_trip { const char *in, *out; size_t count; };
void fuzz_round_trip(const uint8_t *data, size_t size, const char *in_name, const char *out_name,
                     void (*read_and_write)(void *), void (*read_again)(void *));

/* Abort with "fuzz: what" when ok is false: a property of accepted input
 * that does not hold. */
void fuzz_require(bool ok, const char *what);

#endif
