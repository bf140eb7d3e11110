/* render.c - OSMesa + OpenGL 3.3 core drawing of a character (see render.h). */
#include "render/render.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/glcorearb.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render/damage.h"
#include "render/imageio.h"
#include "util/datadir.h"
#include "util/die.h"

struct renderer {
	OSMesaContext ctx;
	int w, h;
	unsigned char *pixels;           /* the context's colour buffer */
	const struct model *m;
	const struct character *ch;
	GLuint blend, outline;           /* programs */
	GLuint toon[4];                  /* variants: 1 textured, 2 unlit */
	GLuint base_vbo, uv_vbo, blended_vbo, ibo, delta_buf, delta_tex;
	GLuint vao_blend, vao_draw;
	GLuint fbo, colour_rb, depth_rb;
	GLuint *textures;                /* per material, 0 none */
	float view_projection[16];
	float *last_w;
	bool have_blend;
	bool transparent;
	struct damage *damage;           /* what a change of weights redraws */
	GLuint cull_ibo;                 /* the triangles that reach into the redrawn rectangle */
	unsigned *cull;
	size_t *group_first, *group_count;
	size_t *full_first, *full_count; /* the model's groups */
	float *frame_w;                  /* the weights of the picture in the buffers */
	bool have_frame;
	bool full_redraw;                /* $IFACE_RENDER_FULL: redraw everything */
	long frames;                     /* render_frame calls */
	double redrawn;                  /* pixels drawn again, summed over them */
};

#ifdef __SANITIZE_ADDRESS__
/* make SAN=1: the textures come through the image plugin (imageio.h), whose
 * dlopen brings in some 270 libraries, several with dynamic TLS.  GCC 12's
 * LeakSanitizer tracks dynamic TLS by intercepting __tls_get_addr and, not
 * recognising this glibc ("Can't guess glibc version"), records some of
 * those blocks with bogus bounds (e.g. 0x2559-0x80000365b); its tracer then
 * crashes scanning them at exit, now and then (exit 1 instead of the
 * program's own status).  Without the interception it scans the threads'
 * static TLS only: a pointer kept in dynamic TLS alone would be reported as
 * a leak (a false alarm), never hidden. */
const char *__asan_default_options(void);
const char *__asan_default_options(void)
{
	return "intercept_tls_get_addr=0";
}
#endif

static char *read_text(const char *path)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		die_input(path, 0, "cannot read the shader");
	fseek(f, 0, SEEK_END);
	long n = ftell(f);
	fseek(f, 0, SEEK_SET);
	char *s = xmalloc((size_t)n + 1);
	if (n < 0 || fread(s, 1, (size_t)n, f) != (size_t)n)
		die_input(path, 0, "cannot read the shader");
	s[n] = '\0';
	fclose(f);
	return s;
}

/* Die with the first line of the compiler's or linker's log on failure. */
static void check_built(GLuint object, bool is_program, const char *what)
{
	GLint ok;
	char log[1024] = "";
	if (is_program)
		glGetProgramiv(object, GL_LINK_STATUS, &ok);
	else
		glGetShaderiv(object, GL_COMPILE_STATUS, &ok);
	if (ok)
		return;
	if (is_program)
		glGetProgramInfoLog(object, sizeof log, NULL, log);
	else
		glGetShaderInfoLog(object, sizeof log, NULL, log);
	log[strcspn(log, "\n")] = '\0';
	die_input(what, 0, "%s: %s", is_program ? "shaders do not link" : "shader does not compile", log);
}

/* Compile shaders/name; defines ("#define X 1\n" lines) go after its
 * #version line. */
static GLuint compile(const char *name, GLenum type, const char *defines)
{
	char rel[64];
	snprintf(rel, sizeof rel, "shaders/%s", name);
	char *path = data_path_or_die(rel);
	char *src = read_text(path);
	char *body = strstr(src, "#version");
	body = body ? body + strcspn(body, "\n") + (body[strcspn(body, "\n")] != 0) : src;
	const char *parts[3] = { src, defines ? defines : "", body };
	GLint lengths[3] = { (GLint)(body - src), -1, -1 };
	GLuint s = glCreateShader(type);
	glShaderSource(s, 3, parts, lengths);
	glCompileShader(s);
	check_built(s, false, path);
	free(src);
	free(path);
	return s;
}

static GLuint program(const char *vs, const char *fs, const char *defines, const char *const *feedback, int nfeedback)
{
	GLuint p = glCreateProgram();
	GLuint v = compile(vs, GL_VERTEX_SHADER, NULL), f = fs ? compile(fs, GL_FRAGMENT_SHADER, defines) : 0;
	glAttachShader(p, v);
	if (f)
		glAttachShader(p, f);
	if (feedback)
		glTransformFeedbackVaryings(p, nfeedback, feedback, GL_INTERLEAVED_ATTRIBS);
	glLinkProgram(p);
	check_built(p, true, vs);
	glDeleteShader(v);
	if (f)
		glDeleteShader(f);
	return p;
}

static void normalize3(double *v)
{
	double l = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
	if (l > 0)
		for (int i = 0; i < 3; i++)
			v[i] /= l;
}

static void cross3(const double *a, const double *b, double *c)
{
	c[0] = a[1] * b[2] - a[2] * b[1];
	c[1] = a[2] * b[0] - a[0] * b[2];
	c[2] = a[0] * b[1] - a[1] * b[0];
}

/* Column-major projection * look-at, the camera of character.conf or one
 * that frames the neutral's bounding box from the front. */
static void camera_matrix(const struct character *ch, const struct model *m, double aspect, float *out)
{
	double eye[3], target[3], fovy;
	double c[3], half[3];
	for (int i = 0; i < 3; i++) {
		c[i] = 0.5 * ((double)m->lo[i] + m->hi[i]);
		half[i] = 0.5 * ((double)m->hi[i] - m->lo[i]);
	}
	if (ch->look.has_camera) {
		memcpy(eye, ch->look.eye, sizeof eye);
		memcpy(target, ch->look.target, sizeof target);
		fovy = ch->look.fovy;
	} else {
		fovy = 30;
		double t = tan(fovy * M_PI / 360);
		double fit = fmax(half[1], half[0] / aspect) * 1.15;
		if (fit <= 0)
			fit = 1;
		memcpy(target, c, sizeof target);
		eye[0] = c[0];
		eye[1] = c[1];
		eye[2] = c[2] + half[2] + fit / t;
	}
	double f[3] = { target[0] - eye[0], target[1] - eye[1], target[2] - eye[2] };
	normalize3(f);
	double up[3] = { 0, 1, 0 }, s[3], u[3];
	if (fabs(f[1]) > 0.999)
		up[1] = 0, up[2] = -1;
	cross3(f, up, s);
	normalize3(s);
	cross3(s, f, u);
	/* near and far planes around the bounding sphere */
	double r = sqrt(half[0] * half[0] + half[1] * half[1] + half[2] * half[2]);
	double d = (c[0] - eye[0]) * f[0] + (c[1] - eye[1]) * f[1] + (c[2] - eye[2]) * f[2];
	double zf = d + 1.5 * r + 1e-3, zn = fmax(d - 1.5 * r, zf * 1e-3);
	double t = 1 / tan(fovy * M_PI / 360);
	double P[16] = { 0 }, V[16] = { 0 };
	P[0] = t / aspect;
	P[5] = t;
	P[10] = (zf + zn) / (zn - zf);
	P[11] = -1;
	P[14] = 2 * zf * zn / (zn - zf);
	for (int i = 0; i < 3; i++) {
		V[4 * i + 0] = s[i];
		V[4 * i + 1] = u[i];
		V[4 * i + 2] = -f[i];
	}
	V[12] = -(s[0] * eye[0] + s[1] * eye[1] + s[2] * eye[2]);
	V[13] = -(u[0] * eye[0] + u[1] * eye[1] + u[2] * eye[2]);
	V[14] = f[0] * eye[0] + f[1] * eye[1] + f[2] * eye[2];
	V[15] = 1;
	for (int col = 0; col < 4; col++)
		for (int row = 0; row < 4; row++) {
			double sum = 0;
			for (int k = 0; k < 4; k++)
				sum += P[4 * k + row] * V[4 * col + k];
			out[4 * col + row] = (float)sum;
		}
}

static GLuint load_texture(const struct material *mt)
{
	char err[512];
	int w, h;
	unsigned char *px;
	const char *what = mt->texture ? mt->texture : "embedded image";
	if (mt->texture_data)
		px = imageio_read_memory(mt->texture_data, mt->texture_size, mt->texture ? mt->texture : "image.png",
		                         &w, &h, err, sizeof err);
	else
		px = imageio_read(mt->texture, &w, &h, err, sizeof err);
	if (!px) {
		warn("material '%s': cannot read the texture %s (%s); using its colour", mt->name, what, err);
		return 0;
	}
	GLuint t;
	glGenTextures(1, &t);
	glBindTexture(GL_TEXTURE_2D, t);
	glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
	glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
	glGenerateMipmap(GL_TEXTURE_2D);
	glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
	glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
	glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
	glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
	free(px);
	return t;
}

/* Attributes 0 and 1 of the bound vertex array: position and normal,
 * interleaved 6 floats per vertex in vbo. */
static void bind_position_normal(GLuint vbo)
{
	glBindBuffer(GL_ARRAY_BUFFER, vbo);
	glEnableVertexAttribArray(0);
	glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 24, (void *)0);
	glEnableVertexAttribArray(1);
	glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 24, (void *)12);
}

static void upload(struct renderer *r)
{
	const struct model *m = r->m;
	size_t nv = m->nvertices;
	float *base = xmalloc(sizeof(float) * 6 * nv);
	for (size_t i = 0; i < nv; i++) {
		memcpy(base + 6 * i, m->position + 3 * i, 3 * sizeof(float));
		memcpy(base + 6 * i + 3, m->normal + 3 * i, 3 * sizeof(float));
	}
	glGenBuffers(1, &r->base_vbo);
	glBindBuffer(GL_ARRAY_BUFFER, r->base_vbo);
	glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(sizeof(float) * 6 * nv), base, GL_STATIC_DRAW);
	glGenBuffers(1, &r->blended_vbo);
	glBindBuffer(GL_ARRAY_BUFFER, r->blended_vbo);
	glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(sizeof(float) * 6 * nv), base, GL_DYNAMIC_COPY);
	free(base);
	glGenBuffers(1, &r->uv_vbo);
	glBindBuffer(GL_ARRAY_BUFFER, r->uv_vbo);
	glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(sizeof(float) * 2 * nv), m->uv, GL_STATIC_DRAW);

	/* differences interleaved: position, normal per vertex per shape */
	size_t ns = (size_t)(m->nshapes ? m->nshapes : 1);
	float *d = xcalloc(6 * nv * ns, sizeof(float));
	for (int s = 0; s < m->nshapes; s++)
		for (size_t i = 0; i < nv; i++) {
			memcpy(d + 6 * (s * nv + i), m->dposition + 3 * (s * nv + i), 3 * sizeof(float));
			memcpy(d + 6 * (s * nv + i) + 3, m->dnormal + 3 * (s * nv + i), 3 * sizeof(float));
		}
	glGenBuffers(1, &r->delta_buf);
	glBindBuffer(GL_TEXTURE_BUFFER, r->delta_buf);
	glBufferData(GL_TEXTURE_BUFFER, (GLsizeiptr)(sizeof(float) * 6 * nv * ns), d, GL_STATIC_DRAW);
	free(d);
	GLint max_texels;
	glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &max_texels);
	if ((double)2 * nv * ns > max_texels)
		die_input(r->ch->dir, 0, "too many vertices x shapes for this OpenGL (%zu x %zu)", nv, ns);
	glGenTextures(1, &r->delta_tex);
	glBindTexture(GL_TEXTURE_BUFFER, r->delta_tex);
	glTexBuffer(GL_TEXTURE_BUFFER, GL_RGB32F, r->delta_buf);

	glGenBuffers(1, &r->ibo);
	glGenVertexArrays(1, &r->vao_blend);
	glBindVertexArray(r->vao_blend);
	bind_position_normal(r->base_vbo);

	glGenVertexArrays(1, &r->vao_draw);
	glBindVertexArray(r->vao_draw);
	bind_position_normal(r->blended_vbo);
	glBindBuffer(GL_ARRAY_BUFFER, r->uv_vbo);
	glEnableVertexAttribArray(2);
	glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, 8, (void *)0);
	glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, r->ibo);
	glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)(sizeof(unsigned) * m->nindices), m->indices, GL_STATIC_DRAW);
	glBindVertexArray(0);

	r->textures = xcalloc(r->ch->materials.count + 1, sizeof(GLuint));
	for (size_t i = 0; i < r->ch->materials.count; i++) {
		const struct material *mt = &r->ch->materials.items[i];
		if (mt->texture || mt->texture_data)
			r->textures[i] = load_texture(mt);
	}
}

static void draw(struct renderer *r, const float *w, const int *rect, enum damage_kind kind);

void render_make_current(struct renderer *r)
{
	if (!OSMesaMakeCurrent(r->ctx, r->pixels, GL_UNSIGNED_BYTE, r->w, r->h))
		die("cannot make an OSMesa context of %dx%d current", r->w, r->h);
	OSMesaPixelStore(OSMESA_Y_UP, 0);   /* rows from the top, as images want */
}

struct renderer *render_open(const struct character *ch, const struct model *m, const struct render_options *opt)
{
	struct renderer *r = xcalloc(1, sizeof *r);
	r->ch = ch;
	r->m = m;
	r->w = opt->width;
	r->h = opt->height;
	r->transparent = opt->transparent;
	const int attribs[] = {
		OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
		OSMESA_PROFILE, OSMESA_CORE_PROFILE,
		OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0,
	};
	r->ctx = OSMesaCreateContextAttribs(attribs, NULL);
	if (!r->ctx)
		die("cannot create an OpenGL 3.3 core context through OSMesa (is Mesa's llvmpipe installed?)");
	r->pixels = xmalloc((size_t)r->w * r->h * 4);
	render_make_current(r);

	static const char *const feedback[] = { "blended_position", "blended_normal" };
	r->blend = program("blend.vert", NULL, NULL, feedback, 2);
	static const char *const variant[4] = {
		"", "#define TEXTURED 1\n", "#define UNLIT 1\n", "#define TEXTURED 1\n#define UNLIT 1\n",
	};
	for (int k = 0; k < 4; k++)
		r->toon[k] = program("toon.vert", "toon.frag", variant[k], NULL, 0);
	r->outline = program("outline.vert", "outline.frag", NULL, NULL, 0);
	upload(r);

	int samples = opt->samples ? opt->samples : RENDER_DEFAULT_SAMPLES;
	GLint max_samples;
	glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
	if (samples > max_samples)
		samples = max_samples;
	glGenRenderbuffers(1, &r->colour_rb);
	glBindRenderbuffer(GL_RENDERBUFFER, r->colour_rb);
	glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples > 1 ? samples : 0, GL_RGBA8, r->w, r->h);
	glGenRenderbuffers(1, &r->depth_rb);
	glBindRenderbuffer(GL_RENDERBUFFER, r->depth_rb);
	glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples > 1 ? samples : 0, GL_DEPTH_COMPONENT24, r->w, r->h);
	glGenFramebuffers(1, &r->fbo);
	glBindFramebuffer(GL_FRAMEBUFFER, r->fbo);
	glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, r->colour_rb);
	glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, r->depth_rb);
	if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
		die("cannot make a %dx%d framebuffer with %d samples", r->w, r->h, samples);

	camera_matrix(ch, m, (double)r->w / r->h, r->view_projection);
	double l[3];
	memcpy(l, ch->look.light, sizeof l);
	normalize3(l);
	for (int k = 0; k < 4; k++) {
		GLuint p = r->toon[k];
		glUseProgram(p);
		glUniformMatrix4fv(glGetUniformLocation(p, "view_projection"), 1, GL_FALSE, r->view_projection);
		glUniform3f(glGetUniformLocation(p, "light_direction"), (float)l[0], (float)l[1], (float)l[2]);
		glUniform2f(glGetUniformLocation(p, "thresholds"), (float)ch->look.toon[0], (float)ch->look.toon[1]);
		glUniform3f(glGetUniformLocation(p, "tones"), (float)ch->look.tones[0], (float)ch->look.tones[1],
		            (float)ch->look.tones[2]);
		glUniform1i(glGetUniformLocation(p, "map"), 0);
	}
	glUseProgram(r->outline);
	glUniformMatrix4fv(glGetUniformLocation(r->outline, "view_projection"), 1, GL_FALSE, r->view_projection);
	glUniform2f(glGetUniformLocation(r->outline, "viewport"), (float)r->w, (float)r->h);
	glUniform1f(glGetUniformLocation(r->outline, "width"), (float)(ch->look.outline_width * r->h / 720.0));
	glUniform3f(glGetUniformLocation(r->outline, "colour"), (float)ch->look.outline_rgb[0],
	            (float)ch->look.outline_rgb[1], (float)ch->look.outline_rgb[2]);
	glUseProgram(r->blend);
	glUniform1i(glGetUniformLocation(r->blend, "deltas"), 1);
	glUniform1i(glGetUniformLocation(r->blend, "vertex_count"), (GLint)m->nvertices);
	glActiveTexture(GL_TEXTURE1);
	glBindTexture(GL_TEXTURE_BUFFER, r->delta_tex);
	glActiveTexture(GL_TEXTURE0);
	r->last_w = xcalloc((size_t)m->nshapes + 1, sizeof(float));
	r->frame_w = xcalloc((size_t)m->nshapes + 1, sizeof(float));
	const char *full = getenv("IFACE_RENDER_FULL");
	r->full_redraw = full && *full && strcmp(full, "0");
	double margin = fmax(0, ch->look.outline_width * r->h / 720.0) + 2;
	r->damage = damage_new(m, r->view_projection, r->w, r->h, margin);
	glGenBuffers(1, &r->cull_ibo);
	r->cull = xmalloc((m->nindices + 1) * sizeof *r->cull);
	r->group_first = xcalloc(m->ngroups + 1, sizeof(size_t));
	r->group_count = xcalloc(m->ngroups + 1, sizeof(size_t));
	r->full_first = xcalloc(m->ngroups + 1, sizeof(size_t));
	r->full_count = xcalloc(m->ngroups + 1, sizeof(size_t));
	for (size_t g = 0; g < m->ngroups; g++) {
		r->full_first[g] = m->groups[g].first;
		r->full_count[g] = m->groups[g].count;
	}
	/* llvmpipe compiles the code for each drawing state at its first draw:
	 * draw everything once into one pixel, so that this happens here (before
	 * the caller reads its input) and not in the first frame */
	static const int pixel[4] = { 0, 0, 1, 1 };
	draw(r, r->frame_w, pixel, DAMAGE_ALL);
	if (glGetError() != GL_NO_ERROR)
		die("OpenGL failed while setting up the renderer");
	return r;
}

static void blend(struct renderer *r, const float *w)
{
	const struct model *m = r->m;
	if (r->have_blend && !memcmp(w, r->last_w, sizeof(float) * m->nshapes))
		return;   /* same weights as the last frame: the buffer is still right */
	GLint shape[16];
	GLfloat weight[16];
	int n = 0;
	for (int s = 0; s < m->nshapes && n < 16; s++)
		if (w[s] != 0) {
			shape[n] = s;
			weight[n++] = w[s];
		}
	glUseProgram(r->blend);
	glUniform1i(glGetUniformLocation(r->blend, "active_count"), n);
	if (n) {
		glUniform1iv(glGetUniformLocation(r->blend, "active_shape"), n, shape);
		glUniform1fv(glGetUniformLocation(r->blend, "active_weight"), n, weight);
	}
	glEnable(GL_RASTERIZER_DISCARD);
	glBindVertexArray(r->vao_blend);
	glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, r->blended_vbo);
	glBeginTransformFeedback(GL_POINTS);
	glDrawArrays(GL_POINTS, 0, (GLsizei)m->nvertices);
	glEndTransformFeedback();
	glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
	glDisable(GL_RASTERIZER_DISCARD);
	memcpy(r->last_w, w, sizeof(float) * m->nshapes);
	r->have_blend = true;
}

static void draw_range(size_t first, size_t count)
{
	if (count)
		glDrawElements(GL_TRIANGLES, (GLsizei)count, GL_UNSIGNED_INT, (void *)(first * sizeof(unsigned)));
}

/* The material groups whose indices lie in [from, to) of the model, each
 * drawn from first[g], count[g] of the bound index buffer. */
static void draw_groups(struct renderer *r, size_t from, size_t to, const size_t *first, const size_t *count)
{
	const struct model *m = r->m;
	for (size_t g = 0; g < m->ngroups; g++) {
		const struct model_group *gr = &m->groups[g];
		if (gr->first < from || gr->first >= to || !count[g])
			continue;
		const struct material *mt = gr->material >= 0 ? &r->ch->materials.items[gr->material] : NULL;
		GLuint tex = mt ? r->textures[gr->material] : 0;
		GLuint p = r->toon[(tex != 0) | (mt && mt->unlit) << 1];
		glUseProgram(p);
		GLint colour = glGetUniformLocation(p, "colour");
		if (mt)
			glUniform4f(colour, mt->kd[0], mt->kd[1], mt->kd[2], mt->d);
		else
			glUniform4f(colour, 0.8f, 0.8f, 0.8f, 1);
		glBindTexture(GL_TEXTURE_2D, tex);
		draw_range(first[g], count[g]);
	}
}

/* Draw with weights w inside rect (x0, y0, x1, y1); kind DAMAGE_RECT
 * sends only the triangles that reach into it. */
static void draw(struct renderer *r, const float *w, const int *rect, enum damage_kind kind)
{
	const struct model *m = r->m;
	const struct character_look *look = &r->ch->look;
	blend(r, w);

	glBindFramebuffer(GL_FRAMEBUFFER, r->fbo);
	glViewport(0, 0, r->w, r->h);
	glEnable(GL_SCISSOR_TEST);
	glScissor(rect[0], rect[1], rect[2] - rect[0], rect[3] - rect[1]);
	if (r->transparent)
		glClearColor(0, 0, 0, 0);
	else
		glClearColor((float)look->background[0], (float)look->background[1], (float)look->background[2], 1);
	glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
	glEnable(GL_DEPTH_TEST);
	glDepthFunc(GL_LEQUAL);
	glEnable(GL_MULTISAMPLE);
	glBindVertexArray(r->vao_draw);
	/* a part: only the triangles that reach into it */
	const size_t *first = r->full_first, *count = r->full_count;
	size_t outlined = m->outlined;
	if (kind == DAMAGE_RECT) {
		size_t n = damage_cull(r->damage, w, rect, r->cull, r->group_first, r->group_count, &outlined);
		glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, r->cull_ibo);
		glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)(n * sizeof *r->cull), r->cull, GL_STREAM_DRAW);
		first = r->group_first;
		count = r->group_count;
	} else
		glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, r->ibo);
	if (look->cull) {
		glEnable(GL_CULL_FACE);
		glCullFace(GL_BACK);
	} else
		glDisable(GL_CULL_FACE);

	/* the opaque surface, then the outlines (the hull's back faces, behind
	 * that surface), then what is see-through */
	draw_groups(r, 0, m->opaque, first, count);
	if (look->outline_width > 0 && outlined) {
		glUseProgram(r->outline);
		glEnable(GL_CULL_FACE);
		glCullFace(GL_FRONT);
		draw_range(0, outlined);
		if (look->cull)
			glCullFace(GL_BACK);
		else
			glDisable(GL_CULL_FACE);
	}
	glEnable(GL_BLEND);
	glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
	glDepthMask(GL_FALSE);
	draw_groups(r, m->opaque, m->nindices, first, count);
	glDisable(GL_BLEND);
	glDepthMask(GL_TRUE);

	glBindFramebuffer(GL_READ_FRAMEBUFFER, r->fbo);
	glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
	glBlitFramebuffer(rect[0], rect[1], rect[2], rect[3], rect[0], rect[1], rect[2], rect[3], GL_COLOR_BUFFER_BIT,
	                  GL_NEAREST);
	glDisable(GL_SCISSOR_TEST);
	glBindFramebuffer(GL_FRAMEBUFFER, 0);
	glFinish();
}

const unsigned char *render_frame(struct renderer *r, const float *w)
{
	/* only what the changed weights move is drawn again, inside a scissor
	 * rectangle; the rest of the buffers keeps the last picture */
	int rect[4] = { 0, 0, r->w, r->h };
	enum damage_kind kind = DAMAGE_ALL;
	if (r->have_frame && !r->full_redraw)
		kind = damage_rect(r->damage, r->frame_w, w, rect);
	r->frames++;
	if (kind == DAMAGE_NONE)
		return r->pixels;
	if (kind == DAMAGE_ALL)
		rect[0] = rect[1] = 0, rect[2] = r->w, rect[3] = r->h;
	memcpy(r->frame_w, w, sizeof(float) * r->m->nshapes);
	r->have_frame = true;
	r->redrawn += (double)(rect[2] - rect[0]) * (rect[3] - rect[1]);
	draw(r, w, rect, kind);
	return r->pixels;
}

double render_redrawn(const struct renderer *r, long *calls)
{
	*calls = r->frames;
	return r->redrawn / ((double)r->w * r->h);
}

void render_blend_readback(struct renderer *r, const float *w, float *position, float *normal)
{
	r->have_blend = false;
	blend(r, w);
	size_t nv = r->m->nvertices;
	float *buf = xmalloc(sizeof(float) * 6 * nv);
	glBindBuffer(GL_ARRAY_BUFFER, r->blended_vbo);
	glGetBufferSubData(GL_ARRAY_BUFFER, 0, (GLsizeiptr)(sizeof(float) * 6 * nv), buf);
	for (size_t i = 0; i < nv; i++) {
		memcpy(position + 3 * i, buf + 6 * i, 3 * sizeof(float));
		memcpy(normal + 3 * i, buf + 6 * i + 3, 3 * sizeof(float));
	}
	free(buf);
}

void render_close(struct renderer *r)
{
	if (!r)
		return;
	OSMesaDestroyContext(r->ctx);
	damage_free(r->damage);
	free(r->cull);
	free(r->group_first);
	free(r->group_count);
	free(r->full_first);
	free(r->full_count);
	free(r->frame_w);
	free(r->textures);
	free(r->last_w);
	free(r->pixels);
	free(r);
}
