/* json.c - JSON string escaping and number printing (see json.h). */
#include "util/json.h"

#include <math.h>

void json_string(FILE *out, const char *s)
{
	fputc('"', out);
	for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
		switch (*p) {
		case '"': fputs("\\\"", out); break;
		case '\\': fputs("\\\\", out); break;
		case '\n': fputs("\\n", out); break;
		case '\t': fputs("\\t", out); break;
		case '\r': fputs("\\r", out); break;
		default:
			if (*p < 0x20)
				fprintf(out, "\\u%04x", *p);
			else
				fputc(*p, out);
		}
	}
	fputc('"', out);
}

void json_fixed3(FILE *out, double v)
{
	if (fabs(v) < 0.0005)
		v = 0;
	fprintf(out, "%.3f", v);
}

void json_float(FILE *out, float v)
{
	if (v == 0)
		v = 0;          /* no "-0" */
	fprintf(out, "%.9g", (double)v);
}
