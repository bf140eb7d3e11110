/* fuzz.c - the harnesses' shared part (see fuzz.h): temporary input files,
 * and the wrappers (ld --wrap) that turn a reader's exit() into a return
 * and give back what it had taken. */
#include "fuzz.h"

#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <setjmp.h>
#include <sndfile.h>
#include <soxr.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

/* the real functions behind the wrappers */
void __real_exit(int status) __attribute__((noreturn));
void __real_quick_exit(int status) __attribute__((noreturn));
void *__real_malloc(size_t n);
void *__real_calloc(size_t count, size_t size);
void *__real_realloc(void *p, size_t n);
void __real_free(void *p);
ssize_t __real_getline(char **line, size_t *cap, FILE *f);
ssize_t __real___getdelim(char **line, size_t *cap, int delim, FILE *f);
FILE *__real_fopen(const char *path, const char *mode);
int __real_fclose(FILE *f);
int __real_fflush(FILE *f);
FILE *__real_open_memstream(char **buf, size_t *size);
char *__real_strdup(const char *s);
char *__real_strndup(const char *s, size_t n);
int __real_open(const char *path, int flags, ...);
int __real_close(int fd);
void *__real_mmap(void *addr, size_t len, int prot, int flags, int fd, off_t off);
int __real_munmap(void *addr, size_t len);
SNDFILE *__real_sf_open(const char *path, int mode, SF_INFO *info);
SNDFILE *__real_sf_open_virtual(SF_VIRTUAL_IO *io, int mode, SF_INFO *info, void *user);
int __real_sf_close(SNDFILE *sf);
soxr_t __real_soxr_create(double in_rate, double out_rate, unsigned channels, soxr_error_t *err,
                          const soxr_io_spec_t *io, const soxr_quality_spec_t *q, const soxr_runtime_spec_t *rt);
void __real_soxr_delete(soxr_t s);
int __real_pthread_create(pthread_t *t, const pthread_attr_t *attr, void *(*fn)(void *), void *arg);

/* the wrappers (ld --wrap=NAME sends every call of NAME here) */
void __wrap_exit(int status) __attribute__((noreturn));
void __wrap_quick_exit(int status) __attribute__((noreturn));
void *__wrap_malloc(size_t n);
void *__wrap_calloc(size_t count, size_t size);
void *__wrap_realloc(void *p, size_t n);
void __wrap_free(void *p);
ssize_t __wrap_getline(char **line, size_t *cap, FILE *f);
ssize_t __wrap___getdelim(char **line, size_t *cap, int delim, FILE *f);
FILE *__wrap_fopen(const char *path, const char *mode);
int __wrap_fclose(FILE *f);
int __wrap_fflush(FILE *f);
FILE *__wrap_open_memstream(char **buf, size_t *size);
char *__wrap_strdup(const char *s);
char *__wrap_strndup(const char *s, size_t n);
int __wrap_open(const char *path, int flags, ...);
int __wrap_close(int fd);
void *__wrap_mmap(void *addr, size_t len, int prot, int flags, int fd, off_t off);
int __wrap_munmap(void *addr, size_t len);
SNDFILE *__wrap_sf_open(const char *path, int mode, SF_INFO *info);
SNDFILE *__wrap_sf_open_virtual(SF_VIRTUAL_IO *io, int mode, SF_INFO *info, void *user);
int __wrap_sf_close(SNDFILE *sf);
soxr_t __wrap_soxr_create(double in_rate, double out_rate, unsigned channels, soxr_error_t *err,
                          const soxr_io_spec_t *io, const soxr_quality_spec_t *q, const soxr_runtime_spec_t *rt);
void __wrap_soxr_delete(soxr_t s);
int __wrap_pthread_create(pthread_t *t, const pthread_attr_t *attr, void *(*fn)(void *), void *arg);

/* ---- what a call has taken ------------------------------------------- */

static bool armed;                  /* inside fuzz_call, on its thread */
static pthread_t armed_thread;
static jmp_buf back;

static bool tracking(void) { return armed && pthread_equal(pthread_self(), armed_thread); }

/* heap blocks: an open-addressing set of pointers (deletion by backward
 * shift), its own memory from the real allocator */
static void **blocks;
static size_t nblocks, blocks_cap;

static size_t slot_of(const void *p)
{
	uintptr_t h = (uintptr_t)p;
	h ^= h >> 17;
	h *= 0x9E3779B97F4A7C15ull;
	return (size_t)(h >> 20) & (blocks_cap - 1);
}

static void block_insert(void *p);

static void blocks_grow(void)
{
	void **old = blocks;
	size_t old_cap = blocks_cap;
	blocks_cap = blocks_cap ? 2 * blocks_cap : 4096;
	blocks = __real_calloc(blocks_cap, sizeof *blocks);
	if (!blocks) {
		fputs("fuzz: out of memory for the block set\n", stderr);
		abort();
	}
	nblocks = 0;
	for (size_t i = 0; i < old_cap; i++)
		if (old[i])
			block_insert(old[i]);
	__real_free(old);
}

static void block_insert(void *p)
{
	if (!p)
		return;
	if (2 * (nblocks + 1) > blocks_cap)
		blocks_grow();
	size_t i = slot_of(p);
	while (blocks[i]) {
		if (blocks[i] == p)
			return;
		i = (i + 1) & (blocks_cap - 1);
	}
	blocks[i] = p;
	nblocks++;
}

static void block_remove(void *p)
{
	if (!p || !nblocks)
		return;
	size_t i = slot_of(p);
	while (blocks[i] != p) {
		if (!blocks[i])
			return;
		i = (i + 1) & (blocks_cap - 1);
	}
	blocks[i] = NULL;
	nblocks--;
	/* shift back the entries after it that would no longer be found */
	for (size_t j = (i + 1) & (blocks_cap - 1); blocks[j]; j = (j + 1) & (blocks_cap - 1)) {
		size_t home = slot_of(blocks[j]);
		bool between = i <= j ? (home > i && home <= j) : (home > i || home <= j);
		if (!between) {
			blocks[i] = blocks[j];
			blocks[j] = NULL;
			i = j;
		}
	}
}

/* FILEs, descriptors, libsndfile handles, libsoxr converters: few at a time */
enum { MAX_HANDLES = 256 };
static FILE *files[MAX_HANDLES];
static int nfiles;
static int fds[MAX_HANDLES];
static int nfds;
static SNDFILE *sfs[MAX_HANDLES];
static int nsfs;
static soxr_t soxrs[MAX_HANDLES];   /* libsoxr's converters (audio streams) */
static int nsoxrs;

static void handle_add(void **list, int *n, void *h)
{
	if (*n == MAX_HANDLES) {
		fputs("fuzz: a reader holds too many open files at once\n", stderr);
		abort();
	}
	list[(*n)++] = h;
}

static bool handle_remove(void **list, int *n, const void *h)
{
	for (int i = *n - 1; i >= 0; i--)
		if (list[i] == h) {
			list[i] = list[--*n];
			return true;
		}
	return false;
}

static void fd_add(int fd)
{
	if (nfds == MAX_HANDLES) {
		fputs("fuzz: a reader holds too many descriptors at once\n", stderr);
		abort();
	}
	fds[nfds++] = fd;
}

static void fd_remove(int fd)
{
	for (int i = nfds - 1; i >= 0; i--)
		if (fds[i] == fd) {
			fds[i] = fds[--nfds];
			return;
		}
}

/* Mappings made inside a call are heap copies of the file instead, where
 * AddressSanitizer checks every access (a read past the end of a real
 * mapping goes unnoticed up to the end of its page); munmap frees them. */
struct map { void *addr; size_t len; bool in_call; };
static struct map maps[MAX_HANDLES];
static int nmaps;

/* Memory streams opened inside a call write to a buffer pointer of ours,
 * copied to the caller's at fflush and fclose (when glibc would update
 * it): on the way out of a rejected input the caller's pointers lie in
 * frames that are gone, and the stream is closed and its buffer freed
 * through ours. */
struct memstream { FILE *f; char **user_buf; size_t *user_size; char *buf; size_t size; bool in_call; };
static struct memstream *streams[MAX_HANDLES];
static int nstreams;

static struct memstream *memstream_of(const FILE *f)
{
	for (int i = 0; i < nstreams; i++)
		if (streams[i]->f == f)
			return streams[i];
	return NULL;
}

static void memstream_drop(struct memstream *m)
{
	for (int i = 0; i < nstreams; i++)
		if (streams[i] == m) {
			streams[i] = streams[--nstreams];
			break;
		}
	__real_free(m);
}

static void forget_all(void)
{
	if (blocks)
		memset(blocks, 0, blocks_cap * sizeof *blocks);
	nblocks = 0;
	nfiles = nfds = nsfs = nsoxrs = 0;
	for (int i = 0; i < nmaps; i++)
		maps[i].in_call = false;
	for (int i = 0; i < nstreams; i++)
		streams[i]->in_call = false;
}

static void release_all(void)
{
	while (nsfs)
		__real_sf_close(sfs[--nsfs]);
	while (nsoxrs)
		__real_soxr_delete(soxrs[--nsoxrs]);
	while (nfiles)
		__real_fclose(files[--nfiles]);
	for (int i = nstreams - 1; i >= 0; i--)
		if (streams[i]->in_call) {
			struct memstream *m = streams[i];
			__real_fclose(m->f);
			__real_free(m->buf);
			memstream_drop(m);
		}
	while (nfds)
		__real_close(fds[--nfds]);
	for (int i = nmaps - 1; i >= 0; i--)
		if (maps[i].in_call) {
			__real_free(maps[i].addr);
			maps[i] = maps[--nmaps];
		}
	for (size_t i = 0; i < blocks_cap; i++)
		if (blocks[i])
			__real_free(blocks[i]);
	forget_all();
}

bool fuzz_call(void (*fn)(void *), void *arg)
{
	forget_all();
	armed_thread = pthread_self();
	if (setjmp(back)) {
		armed = false;
		release_all();
		return false;
	}
	armed = true;
	fn(arg);
	armed = false;
	forget_all();
	return true;
}

void fuzz_round_trip(const uint8_t *data, size_t size, const char *in_name, const char *out_name,
                     void (*read_and_write)(void *), void (*read_again)(void *))
{
	struct fuzz_round_trip rt = { fuzz_file(data, size, in_name), fuzz_file(NULL, 0, out_name), 0 };
	if (fuzz_call(read_and_write, &rt))
		fuzz_require(fuzz_call(read_again, &rt), "the stream written back is rejected by the reader");
}

void fuzz_require(bool ok, const char *what)
{
	if (!ok) {
		fprintf(stderr, "fuzz: %s\n", what);
		abort();
	}
}

/* ---- the wrappers ---------------------------------------------------- */

void __wrap_exit(int status)
{
	if (tracking())
		longjmp(back, 1);
	__real_exit(status);
}

void __wrap_quick_exit(int status)
{
	if (tracking())
		longjmp(back, 1);
	__real_quick_exit(status);
}

void *__wrap_malloc(size_t n)
{
	void *p = __real_malloc(n);
	if (tracking())
		block_insert(p);
	return p;
}

void *__wrap_calloc(size_t count, size_t size)
{
	void *p = __real_calloc(count, size);
	if (tracking())
		block_insert(p);
	return p;
}

void *__wrap_realloc(void *old, size_t n)
{
	void *p = __real_realloc(old, n);
	if (tracking() && p) {
		block_remove(old);
		block_insert(p);
	}
	return p;
}

void __wrap_free(void *p)
{
	if (tracking())
		block_remove(p);
	__real_free(p);
}

ssize_t __wrap_getline(char **line, size_t *cap, FILE *f)
{
	char *old = *line;
	ssize_t n = __real_getline(line, cap, f);
	if (tracking() && *line != old) {
		block_remove(old);
		block_insert(*line);
	}
	return n;
}

/* (glibc's inline getline, at -O1 and above) */
ssize_t __wrap___getdelim(char **line, size_t *cap, int delim, FILE *f)
{
	char *old = *line;
	ssize_t n = __real___getdelim(line, cap, delim, f);
	if (tracking() && *line != old) {
		block_remove(old);
		block_insert(*line);
	}
	return n;
}

FILE *__wrap_fopen(const char *path, const char *mode)
{
	FILE *f = __real_fopen(path, mode);
	if (f && tracking())
		handle_add((void **)files, &nfiles, f);
	return f;
}

int __wrap_fclose(FILE *f)
{
	if (tracking())
		handle_remove((void **)files, &nfiles, f);
	struct memstream *m = memstream_of(f);
	int status = __real_fclose(f);
	if (m) {
		*m->user_buf = m->buf;
		*m->user_size = m->size;
		if (tracking())
			block_insert(m->buf);   /* the caller's to free now */
		memstream_drop(m);
	}
	return status;
}

int __wrap_fflush(FILE *f)
{
	int status = __real_fflush(f);
	struct memstream *m = f ? memstream_of(f) : NULL;
	if (m) {
		*m->user_buf = m->buf;
		*m->user_size = m->size;
	}
	return status;
}

FILE *__wrap_open_memstream(char **buf, size_t *size)
{
	if (!tracking())
		return __real_open_memstream(buf, size);
	if (nstreams == MAX_HANDLES) {
		fputs("fuzz: a reader holds too many memory streams at once\n", stderr);
		abort();
	}
	struct memstream *m = __real_calloc(1, sizeof *m);
	if (!m)
		return NULL;
	m->f = __real_open_memstream(&m->buf, &m->size);
	if (!m->f) {
		__real_free(m);
		return NULL;
	}
	m->user_buf = buf;
	m->user_size = size;
	m->in_call = true;
	*buf = m->buf;
	*size = m->size;
	streams[nstreams++] = m;
	return m->f;
}

char *__wrap_strdup(const char *s)
{
	char *p = __real_strdup(s);
	if (tracking())
		block_insert(p);
	return p;
}

char *__wrap_strndup(const char *s, size_t n)
{
	char *p = __real_strndup(s, n);
	if (tracking())
		block_insert(p);
	return p;
}

int __wrap_open(const char *path, int flags, ...)
{
	mode_t mode = 0;
	if (flags & (O_CREAT | O_TMPFILE)) {
		va_list ap;
		va_start(ap, flags);
		mode = (mode_t)va_arg(ap, int);
		va_end(ap);
	}
	int fd = __real_open(path, flags, mode);
	if (fd >= 0 && tracking())
		fd_add(fd);
	return fd;
}

int __wrap_close(int fd)
{
	if (tracking())
		fd_remove(fd);
	return __real_close(fd);
}


void *__wrap_mmap(void *addr, size_t len, int prot, int flags, int fd, off_t off)
{
	if (!tracking() || fd < 0 || (prot & PROT_WRITE && flags & MAP_SHARED))
		return __real_mmap(addr, len, prot, flags, fd, off);
	if (nmaps == MAX_HANDLES) {
		fputs("fuzz: a reader holds too many mappings at once\n", stderr);
		abort();
	}
	unsigned char *p = __real_malloc(len ? len : 1);
	size_t got = 0;
	while (p && got < len) {
		ssize_t n = pread(fd, p + got, len - got, off + (off_t)got);
		if (n <= 0)
			break;
		got += (size_t)n;
	}
	if (!p || got < len) {
		__real_free(p);
		errno = ENOMEM;
		return MAP_FAILED;
	}
	maps[nmaps++] = (struct map){ p, len, true };
	return p;
}

int __wrap_munmap(void *addr, size_t len)
{
	for (int i = nmaps - 1; i >= 0; i--)
		if (maps[i].addr == addr) {
			__real_free(addr);
			maps[i] = maps[--nmaps];
			return 0;
		}
	return __real_munmap(addr, len);
}

SNDFILE *__wrap_sf_open(const char *path, int mode, SF_INFO *info)
{
	SNDFILE *sf = __real_sf_open(path, mode, info);
	if (sf && tracking())
		handle_add((void **)sfs, &nsfs, sf);
	return sf;
}

SNDFILE *__wrap_sf_open_virtual(SF_VIRTUAL_IO *io, int mode, SF_INFO *info, void *user)
{
	SNDFILE *sf = __real_sf_open_virtual(io, mode, info, user);
	if (sf && tracking())
		handle_add((void **)sfs, &nsfs, sf);
	return sf;
}

int __wrap_sf_close(SNDFILE *sf)
{
	if (tracking())
		handle_remove((void **)sfs, &nsfs, sf);
	return __real_sf_close(sf);
}

soxr_t __wrap_soxr_create(double in_rate, double out_rate, unsigned channels, soxr_error_t *err,
                          const soxr_io_spec_t *io, const soxr_quality_spec_t *q, const soxr_runtime_spec_t *rt)
{
	soxr_t s = __real_soxr_create(in_rate, out_rate, channels, err, io, q, rt);
	if (s && tracking())
		handle_add((void **)soxrs, &nsoxrs, s);
	return s;
}

void __wrap_soxr_delete(soxr_t s)
{
	if (tracking())
		handle_remove((void **)soxrs, &nsoxrs, s);
	__real_soxr_delete(s);
}

/* no threads inside a call: a reader's helper thread could not return to
 * the harness when it rejects the input (the loaders then work alone) */
int __wrap_pthread_create(pthread_t *t, const pthread_attr_t *attr, void *(*fn)(void *), void *arg)
{
	if (tracking())
		return EAGAIN;
	return __real_pthread_create(t, attr, fn, arg);
}

/* ---- input files ----------------------------------------------------- */

static char dir[256];
static char *made[64];
static int nmade;

static void remove_dir(void)
{
	for (int i = 0; i < nmade; i++)
		unlink(made[i]);
	if (dir[0])
		rmdir(dir);
}

const char *fuzz_dir(void)
{
	if (!dir[0]) {
		const char *base = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
		snprintf(dir, sizeof dir, "%s/iface-fuzz-XXXXXX", base);
		if (!mkdtemp(dir)) {
			perror("fuzz: cannot make a temporary folder");
			abort();
		}
		atexit(remove_dir);
	}
	return dir;
}

const char *fuzz_file(const uint8_t *data, size_t size, const char *name)
{
	static char path[64][512];
	int i;
	char want[512];
	snprintf(want, sizeof want, "%s/%s", fuzz_dir(), name);
	for (i = 0; i < nmade && strcmp(made[i], want); i++)
		;
	if (i == nmade) {
		if (nmade == 64) {
			fputs("fuzz: too many input file names\n", stderr);
			abort();
		}
		snprintf(path[i], sizeof path[i], "%s", want);
		made[nmade++] = path[i];
	}
	FILE *f = fopen(path[i], "wb");
	if (!f || (size && fwrite(data, 1, size, f) != size) || fclose(f) != 0) {
		perror(path[i]);
		abort();
	}
	return path[i];
}

const char *fuzz_image_file(const uint8_t *data, size_t size, const char *name, void (*seal)(unsigned char *, size_t))
{
	unsigned char *copy = malloc(size ? size : 1);
	memcpy(copy, data, size);
	seal(copy, size);
	const char *path = fuzz_file(copy, size, name);
	free(copy);
	return path;
}
