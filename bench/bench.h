/*
 * bench.h - what every softgl benchmark scene shares.
 *
 * Each bench/X.c is one scene, rendered off-screen through the OSMesa API and
 * built twice by `cargo xtask bench`: against softgl (include/, -lOSMesa from
 * target/softgl/lib) and against Mesa (system headers, -lOSMesa). Usage:
 *
 *     X WIDTH HEIGHT FRAMES OUTPUT.pam
 *
 * It renders FRAMES identical frames (each glClear .. draw .. glFinish). The
 * first one is a warm-up (llvmpipe compiles its shaders there); only the
 * others are timed, with CLOCK_MONOTONIC. Prints on stdout:
 *
 *     renderer=<GL_RENDERER>
 *     version=<GL_VERSION>
 *     first_frame_ms=<the warm-up frame>
 *     ms_per_frame=<mean of the timed frames>   (only when FRAMES >= 2)
 *     gl_error=0x....                           (only when glGetError is set)
 *
 * and writes the last frame (glReadPixels, GL_RGBA) to OUTPUT.pam: PAM, P7
 * RGB_ALPHA, top row first, so the two libraries' images can be compared.
 *
 * All functions are static inline so a scene using a few of them still
 * compiles with -Wall -Werror.
 */
#ifndef BENCH_H
#define BENCH_H

#define _POSIX_C_SOURCE 200809L /* clock_gettime under -std=c99 */

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define BENCH_PI 3.14159265358979323846

static inline void bench_die(const char *msg)
{
    fprintf(stderr, "bench: %s\n", msg);
    exit(1);
}

static inline void *bench_alloc(size_t bytes)
{
    void *p = malloc(bytes);
    if (!p)
        bench_die("out of memory");
    return p;
}

/* Milliseconds on the monotonic clock. */
static inline double bench_now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e3 + (double)t.tv_nsec * 1e-6;
}

/* Deterministic pseudo-random numbers (32-bit LCG, Numerical Recipes), so
 * both libraries draw the very same scene. */
static inline unsigned bench_rand(unsigned *state)
{
    *state = *state * 1664525u + 1013904223u;
    return *state >> 8;
}

/* Uniform in [lo, hi). */
static inline float bench_rand_range(unsigned *state, float lo, float hi)
{
    float unit = (float)(bench_rand(state) & 0xFFFFFF) / 16777216.0f;
    return lo + (hi - lo) * unit;
}

/* ---- OSMesa window -------------------------------------------------- */

typedef struct {
    OSMesaContext ctx;
    unsigned char *buf;
    int width, height;
} bench_window;

/* An RGBA context with 24-bit depth and 8-bit stencil, current on a malloc'd
 * buffer of width x height. */
static inline bench_window bench_open(int width, int height)
{
    bench_window win;
    win.width = width;
    win.height = height;
    win.ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!win.ctx)
        bench_die("OSMesaCreateContextExt failed");
    win.buf = (unsigned char *)bench_alloc((size_t)width * (size_t)height * 4);
    if (!OSMesaMakeCurrent(win.ctx, win.buf, GL_UNSIGNED_BYTE, width, height))
        bench_die("OSMesaMakeCurrent failed");
    return win;
}

static inline void bench_close(bench_window *win)
{
    OSMesaDestroyContext(win->ctx);
    free(win->buf);
    win->ctx = NULL;
    win->buf = NULL;
}

/* ---- output image --------------------------------------------------- */

/* Writes width x height RGBA pixels, bottom row first (GL order), as a PAM
 * file that starts with the top row. */
static inline void bench_write_pam(const char *path, int width, int height,
                                   const unsigned char *rgba)
{
    int y;
    FILE *f = fopen(path, "wb");
    if (!f)
        bench_die("cannot open the output image");
    fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\n"
               "TUPLTYPE RGB_ALPHA\nENDHDR\n", width, height);
    for (y = height - 1; y >= 0; y--)
        fwrite(rgba + (size_t)y * (size_t)width * 4, 4, (size_t)width, f);
    if (fclose(f) != 0)
        bench_die("cannot write the output image");
}

/* Reads the whole colour buffer back with glReadPixels and writes it. */
static inline void bench_save(const char *path, int width, int height)
{
    unsigned char *px = (unsigned char *)bench_alloc((size_t)width * (size_t)height * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, px);
    bench_write_pam(path, width, height, px);
    free(px);
}

/* ---- the driver every scene's main() calls -------------------------- */

/* setup runs once after the context is current; draw renders one frame
 * (bench_main clears before and calls glFinish after). */
/* How a frame ends in bench_main_ending: glFinish (as bench_main), nothing (frames
 * drawn back to back, as a program that never waits does; one glFinish after the
 * last), or a glReadPixels of the whole frame (as an off-screen renderer reads each). */
enum bench_frame_end { BENCH_FINISH, BENCH_BACK_TO_BACK, BENCH_READ_BACK };

static inline int bench_main_ending(int argc, char **argv,
                                    void (*setup)(int width, int height),
                                    void (*draw)(void), enum bench_frame_end end)
{
    GLubyte *frame = NULL;
    int width, height, frames, i;
    double start;
    const char *renderer, *version;
    GLenum error;
    bench_window win;

    if (argc != 5) {
        fprintf(stderr, "usage: %s WIDTH HEIGHT FRAMES OUTPUT.pam\n", argv[0]);
        return 2;
    }
    width = atoi(argv[1]);
    height = atoi(argv[2]);
    frames = atoi(argv[3]);
    if (width <= 0 || height <= 0 || frames <= 0)
        bench_die("WIDTH, HEIGHT and FRAMES must be positive");

    win = bench_open(width, height);
    if (end == BENCH_READ_BACK)
        frame = (GLubyte *)bench_alloc((size_t)width * (size_t)height * 4);
    renderer = (const char *)glGetString(GL_RENDERER);
    version = (const char *)glGetString(GL_VERSION);
    printf("renderer=%s\nversion=%s\n", renderer ? renderer : "?", version ? version : "?");
    setup(width, height);

    start = bench_now_ms();
    for (i = 0; i < frames; i++) {
        if (i == 1) {
            printf("first_frame_ms=%.3f\n", bench_now_ms() - start);
            start = bench_now_ms();
        }
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        draw();
        if (end == BENCH_FINISH)
            glFinish();
        else if (end == BENCH_READ_BACK)
            glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, frame);
    }
    if (end == BENCH_BACK_TO_BACK)
        glFinish();
    if (frames == 1)
        printf("first_frame_ms=%.3f\n", bench_now_ms() - start);
    else
        printf("ms_per_frame=%.3f\n", (bench_now_ms() - start) / (frames - 1));

    error = glGetError();
    if (error != GL_NO_ERROR)
        printf("gl_error=0x%04X\n", error);
    bench_save(argv[4], width, height);
    bench_close(&win);
    free(frame);
    return 0;
}

static inline int bench_main(int argc, char **argv, void (*setup)(int width, int height),
                             void (*draw)(void))
{
    return bench_main_ending(argc, argv, setup, draw, BENCH_FINISH);
}

/* ---- perspective, lights, materials ---------------------------------- */

/* Viewport over the window and a glFrustum perspective (near 1, far 40,
 * 53 degrees vertically); the modelview is left as identity. */
static inline void bench_perspective(int width, int height)
{
    double aspect = (double)width / (double)height;
    glViewport(0, 0, width, height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5 * aspect, 0.5 * aspect, -0.5, 0.5, 1.0, 40.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* Lighting for the sphere scenes, set with an identity modelview (so the
 * positions are in eye space): GL_LIGHT0 directional from the upper left,
 * GL_LIGHT1 a positional spotlight (cutoff 30, exponent 10) aimed at the
 * point (0, 0, -12); GL_NORMALIZE and the depth test on. */
static inline void bench_lights(void)
{
    static const GLfloat dir0[4] = { -0.4f, 0.6f, 0.7f, 0.0f };
    static const GLfloat diffuse0[4] = { 0.7f, 0.7f, 0.65f, 1.0f };
    static const GLfloat specular0[4] = { 0.6f, 0.6f, 0.6f, 1.0f };
    static const GLfloat pos1[4] = { 3.0f, 3.0f, -4.0f, 1.0f };
    static const GLfloat spot1[3] = { -3.0f, -3.0f, -8.0f };
    static const GLfloat diffuse1[4] = { 0.9f, 0.8f, 0.5f, 1.0f };
    static const GLfloat specular1[4] = { 1.0f, 1.0f, 0.8f, 1.0f };
    static const GLfloat ambient[4] = { 0.1f, 0.1f, 0.12f, 1.0f };

    glLightfv(GL_LIGHT0, GL_POSITION, dir0);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse0);
    glLightfv(GL_LIGHT0, GL_SPECULAR, specular0);
    glLightfv(GL_LIGHT1, GL_POSITION, pos1);
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, spot1);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 30.0f);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 10.0f);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, diffuse1);
    glLightfv(GL_LIGHT1, GL_SPECULAR, specular1);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_NORMALIZE);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
}

/* One of eight saturated colours. */
static inline const GLfloat *bench_palette(int i)
{
    static const GLfloat colors[8][4] = {
        { 0.9f, 0.2f, 0.2f, 1.0f }, { 0.2f, 0.8f, 0.3f, 1.0f },
        { 0.2f, 0.4f, 0.9f, 1.0f }, { 0.9f, 0.8f, 0.2f, 1.0f },
        { 0.8f, 0.3f, 0.8f, 1.0f }, { 0.2f, 0.8f, 0.8f, 1.0f },
        { 0.9f, 0.5f, 0.1f, 1.0f }, { 0.7f, 0.7f, 0.7f, 1.0f },
    };
    return colors[(unsigned)i % 8];
}

/* Front material number i: specular with shininess 10..90; ambient and
 * diffuse too unless colour material tracks them. */
static inline void bench_material(int i, int with_diffuse)
{
    static const GLfloat specular[4] = { 0.8f, 0.8f, 0.8f, 1.0f };
    if (with_diffuse) {
        glMaterialfv(GL_FRONT, GL_AMBIENT, bench_palette(i));
        glMaterialfv(GL_FRONT, GL_DIFFUSE, bench_palette(i));
    }
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0f + 20.0f * (float)(i % 5));
}

/* ---- spheres ------------------------------------------------------- */

/* A unit sphere as `stacks` triangle strips of 2 * (slices + 1) vertices
 * (2 * slices triangles each), counter-clockwise seen from outside. The
 * unit normal of each vertex is also its position. */
typedef struct {
    int slices, stacks;
    GLfloat *normals; /* (stacks + 1) rings of (slices + 1) xyz */
} bench_sphere;

static inline bench_sphere bench_sphere_make(int slices, int stacks)
{
    bench_sphere s;
    int i, j;
    s.slices = slices;
    s.stacks = stacks;
    s.normals = (GLfloat *)bench_alloc(sizeof(GLfloat) * 3 * (size_t)(stacks + 1) *
                                       (size_t)(slices + 1));
    for (i = 0; i <= stacks; i++) {
        double phi = BENCH_PI * i / stacks;
        for (j = 0; j <= slices; j++) {
            double theta = 2.0 * BENCH_PI * j / slices;
            GLfloat *n = s.normals + 3 * (i * (slices + 1) + j);
            n[0] = (GLfloat)(sin(phi) * sin(theta));
            n[1] = (GLfloat)cos(phi);
            n[2] = (GLfloat)(sin(phi) * cos(theta));
        }
    }
    return s;
}

static inline int bench_sphere_triangles(const bench_sphere *s)
{
    return 2 * s->slices * s->stacks;
}

/* Draws the sphere in immediate mode (glNormal3f/glVertex3f), each strip a glBegin of
 * `mode` (GL_TRIANGLE_STRIP, or GL_QUAD_STRIP: the same vertices, a quad per pair).
 * strip_rgb is NULL or holds one colour (3 floats) per strip, set with glColor3fv
 * before the strip's glBegin; with vertex_colors each vertex gets a glColor3f of its
 * own (from its normal). */
static inline void bench_sphere_draw_as(const bench_sphere *s, GLenum mode,
                                        const GLfloat *strip_rgb, int vertex_colors)
{
    int i, j, k, ring = s->slices + 1;
    for (i = 0; i < s->stacks; i++) {
        const GLfloat *top = s->normals + 3 * i * ring;
        const GLfloat *bottom = top + 3 * ring;
        if (strip_rgb)
            glColor3fv(strip_rgb + 3 * i);
        glBegin(mode);
        for (j = 0; j < ring; j++) {
            const GLfloat *v[2] = {top + 3 * j, bottom + 3 * j};
            for (k = 0; k < 2; k++) {
                const GLfloat *n = v[k];
                if (vertex_colors)
                    glColor3f(0.5f + 0.5f * n[0], 0.5f + 0.5f * n[1], 0.5f - 0.5f * n[2]);
                glNormal3f(n[0], n[1], n[2]);
                glVertex3f(n[0], n[1], n[2]);
            }
        }
        glEnd();
    }
}

static inline void bench_sphere_draw(const bench_sphere *s, const GLfloat *strip_rgb)
{
    bench_sphere_draw_as(s, GL_TRIANGLE_STRIP, strip_rgb, 0);
}

/* A grid of cols x rows spheres (radius 0.8 by glScalef, so GL_NORMALIZE
 * matters) 1.8 apart at z = -12, each with its own material. With
 * strip_colors, each strip of each sphere gets its own glColor instead (for
 * GL_COLOR_MATERIAL) and the material keeps only specular and shininess. */
typedef struct {
    bench_sphere sphere;
    int cols, rows;
    GLfloat *strip_rgb; /* NULL, or cols * rows * stacks colours */
} bench_grid;

static inline bench_grid bench_grid_make(int cols, int rows, int slices, int stacks,
                                         int strip_colors)
{
    bench_grid g;
    int k, i, spheres = cols * rows;
    g.sphere = bench_sphere_make(slices, stacks);
    g.cols = cols;
    g.rows = rows;
    g.strip_rgb = NULL;
    if (strip_colors) {
        g.strip_rgb = (GLfloat *)bench_alloc(sizeof(GLfloat) * 3 * (size_t)spheres *
                                             (size_t)stacks);
        for (k = 0; k < spheres; k++)
            for (i = 0; i < stacks; i++)
                memcpy(g.strip_rgb + 3 * (k * stacks + i), bench_palette(k + i / 4),
                       sizeof(GLfloat) * 3);
    }
    return g;
}

static inline int bench_grid_triangles(const bench_grid *g)
{
    return g->cols * g->rows * bench_sphere_triangles(&g->sphere);
}

/* Draws the grid, each sphere k by draw_sphere(g, k) under its material and
 * transform; expects an identity modelview (from bench_perspective). */
static inline void bench_grid_draw_each(const bench_grid *g,
                                        void (*draw_sphere)(const bench_grid *g, int k))
{
    int r, c;
    for (r = 0; r < g->rows; r++) {
        for (c = 0; c < g->cols; c++) {
            int k = r * g->cols + c;
            bench_material(k, g->strip_rgb == NULL);
            glPushMatrix();
            glTranslatef(1.8f * ((float)c - 0.5f * (float)(g->cols - 1)),
                         1.8f * ((float)r - 0.5f * (float)(g->rows - 1)), -12.0f);
            glRotatef(20.0f * (float)k, 0.3f, 1.0f, 0.1f);
            glScalef(0.8f, 0.8f, 0.8f);
            draw_sphere(g, k);
            glPopMatrix();
        }
    }
}

static inline void bench_grid_sphere_immediate(const bench_grid *g, int k)
{
    bench_sphere_draw(&g->sphere, g->strip_rgb ? g->strip_rgb + 3 * k * g->sphere.stacks : NULL);
}

/* Draws the grid in immediate mode. */
static inline void bench_grid_draw(const bench_grid *g)
{
    bench_grid_draw_each(g, bench_grid_sphere_immediate);
}

/* The sphere's strips laid out for glDrawArrays: stacks strips of 2 * (slices + 1)
 * xyz (a unit sphere: the normal is the position), into *bytes bytes. */
static inline GLfloat *bench_sphere_strips(const bench_sphere *s, size_t *bytes)
{
    int i, j, ring = s->slices + 1;
    GLfloat *strips;
    *bytes = sizeof(GLfloat) * 3 * 2 * (size_t)ring * (size_t)s->stacks;
    strips = (GLfloat *)bench_alloc(*bytes);
    for (i = 0; i < s->stacks; i++) {
        const GLfloat *top = s->normals + 3 * i * ring;
        const GLfloat *bottom = top + 3 * ring;
        for (j = 0; j < ring; j++) {
            memcpy(strips + 3 * (2 * ring * i + 2 * j), top + 3 * j, sizeof(GLfloat) * 3);
            memcpy(strips + 3 * (2 * ring * i + 2 * j + 1), bottom + 3 * j,
                   sizeof(GLfloat) * 3);
        }
    }
    return strips;
}

/* Draws sphere k from the bound arrays of bench_sphere_strips, a glDrawArrays per
 * strip (for bench_grid_draw_each). */
static inline void bench_grid_sphere_arrays(const bench_grid *g, int k)
{
    int i, ring = g->sphere.slices + 1;
    (void)k;
    for (i = 0; i < g->sphere.stacks; i++)
        glDrawArrays(GL_TRIANGLE_STRIP, 2 * ring * i, 2 * ring);
}

/* Loads the bound GL_TEXTURE_2D with the textured scenes' 64 x 64 RGB checker and
 * its mipmaps, filtered trilinear, its coordinates from GL_SPHERE_MAP texgen, and
 * enables it on the active unit. */
static inline void bench_sphere_mapped_checker(void)
{
    static GLubyte texels[64 * 64 * 3];
    int level, size, s, t;
    for (level = 0, size = 64; size >= 1; level++, size /= 2) {
        for (t = 0; t < size; t++) {
            for (s = 0; s < size; s++) {
                GLubyte *p = texels + 3 * (t * size + s);
                int check = ((s * 8 / size) ^ (t * 8 / size)) & 1;
                p[0] = (GLubyte)(check ? 250 : 60 + 2 * s);
                p[1] = (GLubyte)(check ? 230 : 90 + 2 * t);
                p[2] = (GLubyte)(check ? 200 : 160);
            }
        }
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGB, size, size, 0, GL_RGB, GL_UNSIGNED_BYTE,
                     texels);
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_2D);
}

#endif
