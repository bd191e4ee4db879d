/* osmesa_api: the OSMesa entry points: OSMesaGetCurrentContext,
 * OSMesaGetIntegerv, OSMesaGetColorBuffer, OSMesaGetDepthBuffer,
 * OSMesaPixelStore(OSMESA_Y_UP, 0) and OSMESA_ROW_LENGTH, a second
 * OSMesaMakeCurrent with another buffer size, OSMesaGetProcAddress, invalid
 * OSMesaMakeCurrent arguments and releasing the context. The image is made
 * from the raw user buffers (not glReadPixels):
 * top row: Y_UP = 1 (default) | Y_UP = 0; bottom row: ROW_LENGTH 200 | 100x60. */
#include "common.h"

#define W 160
#define H 120
#define CANVAS_W 360
#define CANVAS_H 240

typedef void (*clear_color_fn)(GLclampf, GLclampf, GLclampf, GLclampf);

static void print_osmesa_state(const char *label)
{
    static const GLint names[] = { OSMESA_WIDTH, OSMESA_HEIGHT, OSMESA_FORMAT, OSMESA_TYPE,
                                   OSMESA_ROW_LENGTH, OSMESA_Y_UP };
    static const char *labels[] = { "width", "height", "format", "type", "row length", "y up" };
    int i;
    printf("%s:", label);
    for (i = 0; i < 6; i++) {
        GLint v = -1;
        OSMesaGetIntegerv(names[i], &v);
        printf(" %s 0x%x", labels[i], v);
    }
    printf("\n");
}

/* An asymmetric picture: which way is up shows. */
static void draw(int w, int h)
{
    glViewport(0, 0, w, h);
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    ct_pixel_projection(0, 0, w, h);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex2f(4.0f, 4.0f);
    glVertex2f(w * 0.6f, 4.0f);
    glVertex2f(4.0f, h * 0.7f);
    glEnd();
    glColor3f(1.0f, 1.0f, 0.0f);
    glRectf(w * 0.7f, h - 12.0f, w - 4.0f, h - 4.0f);
    glFinish();
}

/* Prints the pixel at x = 6 of buffer row 6 and at x = 0.85 w of buffer row
 * h - 8: red and yellow when row 0 is the bottom, yellow and red when it is
 * the top. */
static void print_rows(const char *label, const unsigned char *buf, int w, int h, int row_length)
{
    char text[80];
    sprintf(text, "%s: buffer row 6 at x 6", label);
    ct_print_bytes(text, buf + ((size_t)6 * row_length + 6) * 4, 4);
    sprintf(text, "%s: buffer row h-8 at x 0.85w", label);
    ct_print_bytes(text, buf + ((size_t)(h - 8) * row_length + (int)(w * 0.85f)) * 4, 4);
    sprintf(text, "%s: buffer row 6 at x 0.85w", label);
    ct_print_bytes(text, buf + ((size_t)6 * row_length + (int)(w * 0.85f)) * 4, 4);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    unsigned char *canvas = (unsigned char *)calloc((size_t)CANVAS_W * CANVAS_H, 4);
    unsigned char *buf = (unsigned char *)malloc((size_t)200 * H * 4);
    unsigned char *small = (unsigned char *)malloc((size_t)100 * 60 * 4);
    OSMesaContext ctx;
    GLint w, h, format, bpv, v[4];
    void *p;
    OSMESAproc proc;
    int i;

    for (i = 0; i < CANVAS_W * CANVAS_H; i++)
        canvas[i * 4 + 3] = 255;
    printf("current context before any: %s\n", OSMesaGetCurrentContext() ? "set" : "NULL");
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    printf("context created: %s\n", ctx ? "yes" : "no");
    printf("current context after create: %s\n", OSMesaGetCurrentContext() ? "set" : "NULL");

    /* Invalid make-current calls fail and leave nothing current. */
    printf("make current with NULL buffer: %d\n", OSMesaMakeCurrent(ctx, NULL, GL_UNSIGNED_BYTE, W, H));
    printf("make current with width 0: %d\n", OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 0, H));
    printf("make current with height -1: %d\n", OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, -1));

    memset(buf, 0x5A, (size_t)200 * H * 4);
    printf("make current: %d\n", OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H));
    printf("current context is ours: %s\n", OSMesaGetCurrentContext() == ctx ? "yes" : "no");
    print_osmesa_state("state");
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &w);
    OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &h);
    printf("max size >= 2048x2048: %s\n", w >= 2048 && h >= 2048 ? "yes" : "no");
    glGetIntegerv(GL_VIEWPORT, v);
    ct_print_ints("initial viewport", v, 4);

    printf("get color buffer: %d", OSMesaGetColorBuffer(ctx, &w, &h, &format, &p));
    printf(" %dx%d format 0x%x ours %s\n", w, h, format, p == buf ? "yes" : "no");

    /* Depth buffer after clearing depth and stencil. */
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glFinish();
    printf("get depth buffer: %d", OSMesaGetDepthBuffer(ctx, &w, &h, &bpv, &p));
    printf(" %dx%d bytes per value %d non-NULL %s\n", w, h, bpv, p ? "yes" : "no");

    /* Y_UP = 1: row 0 of the user buffer is the bottom of the picture. */
    draw(W, H);
    print_rows("y up", buf, W, H, W);
    ct_blit(canvas, CANVAS_W, 0, 0, buf, W, H, W, OSMESA_RGBA, 1);

    /* Y_UP = 0: row 0 is the top. */
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    print_osmesa_state("after Y_UP 0");
    draw(W, H);
    print_rows("y down", buf, W, H, W);
    ct_blit(canvas, CANVAS_W, W + 20, 0, buf, W, H, W, OSMESA_RGBA, 0);

    /* ROW_LENGTH 200: the buffer is 200 pixels wide, only 160 are drawn. */
    memset(buf, 0x5A, (size_t)200 * H * 4);
    OSMesaPixelStore(OSMESA_Y_UP, 1);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 200);
    print_osmesa_state("after ROW_LENGTH 200");
    draw(W, H);
    print_rows("row length 200", buf, W, H, 200);
    ct_print_bytes("row length 200: buffer row 0 at x 170", buf + 170 * 4, 4);
    ct_blit(canvas, CANVAS_W, 0, H, buf, 200, H, 200, OSMESA_RGBA, 1);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 0);

    /* The same context on a smaller buffer. */
    memset(small, 0x5A, (size_t)100 * 60 * 4);
    printf("make current 100x60: %d\n", OSMesaMakeCurrent(ctx, small, GL_UNSIGNED_BYTE, 100, 60));
    print_osmesa_state("state 100x60");
    glGetIntegerv(GL_VIEWPORT, v);
    ct_print_ints("viewport after make current 100x60", v, 4);
    printf("get color buffer: %d", OSMesaGetColorBuffer(ctx, &w, &h, &format, &p));
    printf(" %dx%d ours %s\n", w, h, p == small ? "yes" : "no");
    printf("get depth buffer: %d", OSMesaGetDepthBuffer(ctx, &w, &h, &bpv, &p));
    printf(" %dx%d\n", w, h);
    draw(100, 60);
    ct_blit(canvas, CANVAS_W, 220, H + 30, small, 100, 60, 100, OSMESA_RGBA, 1);

    /* Procedure addresses. */
    proc = OSMesaGetProcAddress("glVertex3f");
    printf("glVertex3f: %s\n", proc ? "found" : "NULL");
    printf("glClearColor: %s\n", OSMesaGetProcAddress("glClearColor") ? "found" : "NULL");
    printf("OSMesaGetCurrentContext: %s\n", OSMesaGetProcAddress("OSMesaGetCurrentContext") ? "found" : "NULL");
    printf("OSMesaNotAFunction: %s\n", OSMesaGetProcAddress("OSMesaNotAFunction") ? "found" : "NULL");
    printf("notAFunction: %s\n", OSMesaGetProcAddress("notAFunction") ? "found" : "NULL");
    printf("empty name: %s\n", OSMesaGetProcAddress("") ? "found" : "NULL");
    proc = OSMesaGetProcAddress("glClearColor");
    if (proc) {
        unsigned char px[4];
        ((clear_color_fn)proc)(0.0f, 1.0f, 0.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        ct_print_bytes("cleared through the proc address", px, 4);
    }
    /* An extension's suffixed name: the core function. */
    proc = OSMesaGetProcAddress("glBlendColorEXT");
    printf("glBlendColorEXT: %s\n", proc ? "found" : "NULL");
    if (proc) {
        GLfloat color[4];
        ((clear_color_fn)proc)(0.25f, 0.5f, 0.75f, 1.0f);
        glGetFloatv(GL_BLEND_COLOR, color);
        printf("blend colour through it: %g %g %g %g\n", color[0], color[1], color[2],
               color[3]);
    }
    printf("glWindowPos2iARB: %s\n", OSMesaGetProcAddress("glWindowPos2iARB") ? "found" : "NULL");
    ct_check("errors");

    /* Release: nothing current. */
    printf("release: %d\n", OSMesaMakeCurrent(NULL, NULL, 0, 0, 0));
    printf("current context after release: %s\n", OSMesaGetCurrentContext() ? "set" : "NULL");
    printf("make current again: %d\n", OSMesaMakeCurrent(ctx, small, GL_UNSIGNED_BYTE, 100, 60));
    printf("current context is ours: %s\n", OSMesaGetCurrentContext() == ctx ? "yes" : "no");
    OSMesaDestroyContext(ctx);

    ct_write_pam(out, CANVAS_W, CANVAS_H, canvas, 0);
    free(canvas);
    free(buf);
    free(small);
    return 0;
}
