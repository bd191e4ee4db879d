/*
 * common.h - shared helpers for softgl's C test programs.
 *
 * Every program in c_tests/ renders off-screen through the OSMesa API and
 * writes one image (binary PAM, RGBA, top row first) to the path in argv[1].
 * What a program prints to stdout is compared byte for byte between softgl
 * and Mesa, so only print values the GL spec fixes (errors, exact state,
 * readback of solid colours) and format floats with ct_print_floats, which
 * never prints "-0.0000".
 *
 * All functions are static inline so that a program using only a few of them
 * still compiles with -Wall -Werror.
 */
#ifndef CT_COMMON_H
#define CT_COMMON_H

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* An OSMesa context bound to a malloc'd colour buffer of its own. */
typedef struct {
    OSMesaContext ctx;
    unsigned char *buf;
    int width, height;
    GLenum format;
} ct_window;

static inline void ct_die(const char *msg)
{
    fprintf(stderr, "c_test: %s\n", msg);
    exit(1);
}

/* Bytes per pixel of an OSMesa colour format with GL_UNSIGNED_BYTE. */
static inline int ct_format_bytes(GLenum format)
{
    switch (format) {
    case OSMESA_RGB:
    case OSMESA_BGR:
        return 3;
    case OSMESA_RGB_565:
        return 2;
    default:
        return 4;
    }
}

/* Makes ctx current on a new buffer (pre-filled with 0x5A) of w x h. */
static inline ct_window ct_bind(OSMesaContext ctx, GLenum format, int w, int h)
{
    ct_window win;
    size_t size = (size_t)w * (size_t)h * (size_t)ct_format_bytes(format);
    if (!ctx)
        ct_die("OSMesaCreateContext failed");
    win.ctx = ctx;
    win.format = format;
    win.width = w;
    win.height = h;
    win.buf = (unsigned char *)malloc(size);
    if (!win.buf)
        ct_die("out of memory");
    memset(win.buf, 0x5A, size);
    if (!OSMesaMakeCurrent(ctx, win.buf, GL_UNSIGNED_BYTE, w, h))
        ct_die("OSMesaMakeCurrent failed");
    return win;
}

static inline ct_window ct_open_ext(GLenum format, GLint depth_bits,
                                    GLint stencil_bits, int w, int h)
{
    OSMesaContext ctx =
        OSMesaCreateContextExt(format, depth_bits, stencil_bits, 0, NULL);
    return ct_bind(ctx, format, w, h);
}

/* The usual window: RGBA, 24-bit depth, 8-bit stencil. */
static inline ct_window ct_open(int w, int h)
{
    return ct_open_ext(OSMESA_RGBA, 24, 8, w, h);
}

static inline void ct_close(ct_window *win)
{
    OSMesaDestroyContext(win->ctx);
    free(win->buf);
    win->buf = NULL;
    win->ctx = NULL;
}

/* Copies an OSMesa colour buffer (w x h pixels, rows of row_length pixels,
 * in OSMesa format `format`; y_up: row 0 is the bottom row) into a top-first
 * RGBA canvas of canvas_w pixels a row, with its top-left corner at (x0, y0). */
static inline void ct_blit(unsigned char *canvas, int canvas_w, int x0, int y0,
                           const unsigned char *src, int w, int h, int row_length,
                           GLenum format, int y_up)
{
    int bpp = ct_format_bytes(format);
    int x, y;
    for (y = 0; y < h; y++) {
        const unsigned char *row = src + (size_t)(y_up ? h - 1 - y : y) * (size_t)row_length * bpp;
        unsigned char *dst = canvas + ((size_t)(y0 + y) * (size_t)canvas_w + (size_t)x0) * 4;
        for (x = 0; x < w; x++, dst += 4) {
            const unsigned char *p = row + x * bpp;
            switch (format) {
            case OSMESA_BGRA: dst[0] = p[2]; dst[1] = p[1]; dst[2] = p[0]; dst[3] = p[3]; break;
            case OSMESA_ARGB: dst[0] = p[1]; dst[1] = p[2]; dst[2] = p[3]; dst[3] = p[0]; break;
            case OSMESA_RGB: dst[0] = p[0]; dst[1] = p[1]; dst[2] = p[2]; dst[3] = 255; break;
            case OSMESA_BGR: dst[0] = p[2]; dst[1] = p[1]; dst[2] = p[0]; dst[3] = 255; break;
            default: memcpy(dst, p, 4); break;
            }
        }
    }
}

/* Writes w x h RGBA pixels as a PAM file. bottom_up: row 0 of rgba is the
 * bottom row (GL order); the file always starts with the top row. */
static inline void ct_write_pam(const char *path, int w, int h,
                                const unsigned char *rgba, int bottom_up)
{
    int y;
    FILE *f = fopen(path, "wb");
    if (!f)
        ct_die("cannot open output image");
    fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\n"
               "TUPLTYPE RGB_ALPHA\nENDHDR\n", w, h);
    for (y = 0; y < h; y++) {
        int row = bottom_up ? h - 1 - y : y;
        fwrite(rgba + (size_t)row * (size_t)w * 4, 4, (size_t)w, f);
    }
    if (fclose(f) != 0)
        ct_die("cannot write output image");
}

/* glFinish, then reads the whole w x h colour buffer with glReadPixels
 * (default pack state) and writes it to path. */
static inline void ct_save(const char *path, int w, int h)
{
    unsigned char *px = (unsigned char *)malloc((size_t)w * (size_t)h * 4);
    if (!px)
        ct_die("out of memory");
    glFinish();
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_FALSE);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px);
    ct_write_pam(path, w, h, px, 1);
    free(px);
}

/* Saves the window's image to argv[1] and closes it. */
static inline void ct_finish(ct_window *win, const char *path)
{
    ct_save(path, win->width, win->height);
    ct_close(win);
}

static inline const char *ct_path(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s OUTPUT.pam\n", argv[0]);
        exit(2);
    }
    return argv[1];
}

static inline const char *ct_error_name(GLenum e)
{
    switch (e) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return NULL;
    }
}

/* Prints "what: GL_..." for the pending error (and clears it). */
static inline void ct_check(const char *what)
{
    GLenum e = glGetError();
    const char *name = ct_error_name(e);
    if (name)
        printf("%s: %s\n", what, name);
    else
        printf("%s: unknown error 0x%04X\n", what, e);
}

/* A w x h viewport whose object coordinates are window pixels (glOrtho(0, w, 0, h,
 * -1, 1)), identity modelview, the matrix mode left at GL_MODELVIEW. */
static inline void ct_pixel_ortho(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* Prints every pending GL error as "what: NAME" in order, or "what: no error". */
static inline void ct_errors(const char *what)
{
    GLenum e;
    int any = 0;
    while ((e = glGetError()) != GL_NO_ERROR) {
        printf("%s: %s\n", what, ct_error_name(e) ? ct_error_name(e) : "unknown");
        any = 1;
    }
    if (!any)
        printf("%s: no error\n", what);
}

/* Formats v with `decimals` digits, printing 0 for anything that rounds to
 * zero so that -0.0 and tiny negative values print as "0.0000". */
static inline void ct_format_float(char *out, double v, int decimals)
{
    double scale = pow(10.0, decimals);
    if (fabs(v) * scale < 0.5)
        v = 0.0;
    sprintf(out, "%.*f", decimals, v);
}

static inline void ct_print_floats(const char *label, const float *v, int n)
{
    char tmp[64];
    int i;
    printf("%s:", label);
    for (i = 0; i < n; i++) {
        ct_format_float(tmp, v[i], 4);
        printf(" %s", tmp);
    }
    printf("\n");
}

static inline void ct_print_doubles(const char *label, const double *v, int n)
{
    char tmp[64];
    int i;
    printf("%s:", label);
    for (i = 0; i < n; i++) {
        ct_format_float(tmp, v[i], 4);
        printf(" %s", tmp);
    }
    printf("\n");
}

static inline void ct_print_ints(const char *label, const GLint *v, int n)
{
    int i;
    printf("%s:", label);
    for (i = 0; i < n; i++)
        printf(" %d", v[i]);
    printf("\n");
}

static inline void ct_print_bytes(const char *label, const void *p, int n)
{
    const unsigned char *b = (const unsigned char *)p;
    int i;
    printf("%s:", label);
    for (i = 0; i < n; i++)
        printf("%s%02x", (i % 4 == 0) ? " " : "", b[i]);
    printf("\n");
}

/* Deterministic pseudo-random numbers (32-bit LCG, Numerical Recipes). */
static inline unsigned ct_rand(unsigned *state)
{
    *state = *state * 1664525u + 1013904223u;
    return *state >> 8;
}

/* Uniform in [0, 1). */
static inline float ct_randf(unsigned *state)
{
    return (float)(ct_rand(state) & 0xFFFFFF) / 16777216.0f;
}

/* Uniform in [lo, hi). */
static inline float ct_rand_range(unsigned *state, float lo, float hi)
{
    return lo + (hi - lo) * ct_randf(state);
}

/* Raw values for tests/c_tests.rs to compare bit for bit (the image holds 8 bits a
 * channel): the harness runs every scene with CT_RAW set to a file path, and a scene
 * may write records there, each a name (32 bytes, NUL-padded), a u32 kind (CT_RAW_U8,
 * CT_RAW_U16, CT_RAW_F32, CT_RAW_565: u16 of packed 5-6-5), a u32 count, then the
 * count values in native byte order. ct_raw_open gives NULL without CT_RAW. */
enum { CT_RAW_U8 = 1, CT_RAW_U16 = 2, CT_RAW_F32 = 4, CT_RAW_565 = 5 };

static inline FILE *ct_raw_open(void)
{
    const char *path = getenv("CT_RAW");
    FILE *f = path ? fopen(path, "wb") : NULL;
    if (path && !f)
        ct_die("cannot open CT_RAW");
    return f;
}

static inline void ct_raw_write(FILE *f, const char *name, unsigned kind, const void *data,
                                unsigned count)
{
    char padded[32] = { 0 };
    unsigned size = kind == CT_RAW_U8 ? 1 : kind == CT_RAW_F32 ? 4 : 2;
    if (!f)
        return;
    strncpy(padded, name, sizeof(padded) - 1);
    if (fwrite(padded, 1, 32, f) != 32 || fwrite(&kind, 4, 1, f) != 1 ||
        fwrite(&count, 4, 1, f) != 1 || fwrite(data, size, count, f) != count)
        ct_die("cannot write CT_RAW");
}

/* The bound 2D texture, enabled for it, on a size x size square at (x, y), texture
 * coordinates 0 to 1. */
static inline void ct_textured_quad(int x, int y, int size)
{
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2i(x, y);
    glTexCoord2f(1, 0); glVertex2i(x + size, y);
    glTexCoord2f(1, 1); glVertex2i(x + size, y + size);
    glTexCoord2f(0, 1); glVertex2i(x, y + size);
    glEnd();
    glDisable(GL_TEXTURE_2D);
}

/* Sets up a pixel-exact 2D projection for a w x h viewport at (x, y):
 * object coordinates are window pixels relative to the viewport. */
static inline void ct_pixel_projection(int x, int y, int w, int h)
{
    glViewport(x, y, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, (double)w, 0.0, (double)h, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

#endif
