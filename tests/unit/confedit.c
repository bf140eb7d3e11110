/* tests/unit/confedit.c - conf_update (confedit.h): a key's line changed in
 * place, comments and order kept, a missing key added at the end, the old
 * file kept as the backup, refusals (a key of two words, a value of two
 * lines, a file that is not there) leave the file untouched. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "util/confedit.h"

static char *slurp(const char *path)
{
	static char buf[4096];
	FILE *f = fopen(path, "r");
	if (!f)
		return NULL;
	size_t n = fread(buf, 1, sizeof buf - 1, f);
	buf[n] = '\0';
	fclose(f);
	return buf;
}

int main(void)
{
	char dir[] = "/tmp/confedit.XXXXXX";
	if (!mkdtemp(dir))
		return 1;
	char path[256], backup[256], why[256];
	snprintf(path, sizeof path, "%s/character.conf", dir);
	snprintf(backup, sizeof backup, "%s/character.conf.bak", dir);
	const char *before = "# a character\nname woman\ncut 10\n  power   30\ndecay 30\n";
	FILE *f = fopen(path, "w");
	fputs(before, f);
	fclose(f);
	const char *keys[] = { "cut", "decay", "lead" }, *values[] = { "60", "5", "40" };
	CHECK("update", conf_update(path, backup, keys, values, 3, why, sizeof why));
	CHECK("values set in place, a new key at the end, the rest kept",
	      !strcmp(slurp(path), "# a character\nname woman\ncut 60\n  power   30\ndecay 5\nlead 40\n"));
	CHECK("the backup is the old file", !strcmp(slurp(backup), before));
	const char *bad_key[] = { "two words" }, *one[] = { "1" };
	CHECK("a key of two words is refused", !conf_update(path, NULL, bad_key, one, 1, why, sizeof why) && why[0]);
	const char *k[] = { "cut" }, *bad_value[] = { "1\ncut 2" };
	CHECK("a value of two lines is refused", !conf_update(path, NULL, k, bad_value, 1, why, sizeof why));
	CHECK("refusals leave the file", !strcmp(slurp(path), "# a character\nname woman\ncut 60\n  power   30\ndecay 5\nlead 40\n"));
	char missing[300];
	snprintf(missing, sizeof missing, "%s/none.conf", dir);
	CHECK("a missing file is an error", !conf_update(missing, NULL, k, one, 1, why, sizeof why) && strstr(why, "none.conf"));
	char probe[300];
	snprintf(probe, sizeof probe, "%s/character.conf.tmp.%ld", dir, (long)getpid());
	CHECK("no temporary file left", access(probe, F_OK) != 0);
	unlink(path);
	unlink(backup);
	rmdir(dir);
	return CHECK_DONE() || check_failures != 0;
}
