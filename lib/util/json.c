/* json.c - JSON string escaping and number printing (see json.h). */
#include "util/json.h"

#include <math.h>
#include <stdlib.h>

#include "util/jsonparse.h"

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

void json_number(FILE *out, double v)
{
	if (v == 0)
		v = 0;          /* no "-0" */
	char buf[32];
	if (v == floor(v) && fabs(v) < 1e15) {
		fprintf(out, "%.0f", v);      /* 40, not 4e+01 */
		return;
	}
	for (int digits = 1; digits <= 17; digits++) {
		snprintf(buf, sizeof buf, "%.*g", digits, v);
		if (strtod(buf, NULL) == v)
			break;
	}
	fputs(buf, out);
}

void json_value(FILE *out, const struct jp_value *v)
{
	switch (v->type) {
	case JP_NULL: fputs("null", out); break;
	case JP_FALSE: fputs("false", out); break;
	case JP_TRUE: fputs("true", out); break;
	case JP_NUMBER: json_number(out, v->number); break;
	case JP_STRING: json_string(out, v->string); break;
	case JP_ARRAY:
	case JP_OBJECT:
		fputc(v->type == JP_ARRAY ? '[' : '{', out);
		for (size_t i = 0; i < v->count; i++) {
			fputs(i ? "," : "", out);
			if (v->type == JP_OBJECT) {
				json_string(out, v->keys[i]);
				fputc(':', out);
			}
			json_value(out, &v->items[i]);
		}
		fputc(v->type == JP_ARRAY ? ']' : '}', out);
		break;
	}
}
