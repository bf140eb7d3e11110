/* progress.c - a progress line on stderr (see progress.h). */
#include "util/progress.h"

#include <stdio.h>
#include <unistd.h>

#include "util/clock.h"
#include "util/die.h"

double progress_cpu_seconds(const struct progress *p)
{
	return cpu_seconds() - p->cpu_start;
}

void progress_start(struct progress *p, long total, bool show)
{
	p->cpu_start = cpu_seconds();
	p->total = total;
	p->done = 0;
	p->start = p->last_print = wall_seconds();
	p->show = show && isatty(STDERR_FILENO);
}

void progress_step(struct progress *p)
{
	p->done++;
	if (!p->show)
		return;
	double t = wall_seconds();
	if (t - p->last_print < 0.25 && p->done < p->total)
		return;
	p->last_print = t;
	double rate = p->done / (t - p->start + 1e-9);
	long eta = (long)((p->total - p->done) / (rate > 0 ? rate : 1) + 0.5);
	fprintf(stderr, "\r%s: frame %ld/%ld, %.1f fps, ETA %ld:%02ld ", progname(), p->done, p->total, rate,
	        eta / 60, eta % 60);
	fflush(stderr);
}

double progress_end(struct progress *p)
{
	if (p->show)
		fprintf(stderr, "\r\033[K");
	return wall_seconds() - p->start;
}
