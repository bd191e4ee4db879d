/* osmesa_formats: OSMesa contexts of several kinds, each drawing the same
 * depth-tested picture into its own 96x72 buffer: OSMesaCreateContext(RGBA),
 * OSMESA_BGRA, OSMESA_ARGB (no stencil), RGBA with 16-bit depth, RGBA
 * without a depth buffer (the depth test then always passes), and
 * OSMesaCreateContextAttribs(BGRA, 16-bit depth). (OSMESA_RGB is left out:
 * Mesa 22.3 llvmpipe renders garbage stripes into 3-byte buffers.) Prints the bit depths, the
 * glReadPixels colour and the raw buffer bytes of one pixel per context; the
 * image is the raw buffers (converted to RGBA) side by side. */
#include "common.h"

#define W 96
#define H 72
#define CANVAS_W (3 * W + 8)
#define CANVAS_H (2 * H + 4)

static void draw(void)
{
    glClearColor(0.2f, 0.4f, 0.6f, 0.5f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    ct_pixel_projection(0, 0, W, H);
    /* Near triangle first, then a far quad over it: hidden where the
     * depth buffer exists. */
    glColor4f(1.0f, 0.0f, 0.0f, 0.75f);
    glBegin(GL_TRIANGLES);
    glVertex3f(8.0f, 8.0f, 0.5f);
    glVertex3f(88.0f, 8.0f, 0.5f);
    glVertex3f(48.0f, 66.0f, 0.5f);
    glEnd();
    /* A smooth strip along the bottom (not read back). */
    glBegin(GL_QUADS);
    glColor4f(0.0f, 1.0f, 0.0f, 1.0f);
    glVertex3f(0.0f, 0.0f, 0.0f);
    glColor4f(0.0f, 0.0f, 1.0f, 0.2f);
    glVertex3f(96.0f, 0.0f, 0.0f);
    glVertex3f(96.0f, 5.0f, 0.0f);
    glColor4f(0.0f, 1.0f, 0.0f, 1.0f);
    glVertex3f(0.0f, 5.0f, 0.0f);
    glEnd();
    glColor4f(1.0f, 1.0f, 0.0f, 0.6f);
    glBegin(GL_QUADS);
    glVertex3f(30.0f, 20.0f, -0.5f);
    glVertex3f(90.0f, 20.0f, -0.5f);
    glVertex3f(90.0f, 60.0f, -0.5f);
    glVertex3f(30.0f, 60.0f, -0.5f);
    glEnd();
    glFinish();
}

static void run(const char *name, OSMesaContext ctx, GLenum format, unsigned char *canvas, int slot)
{
    unsigned char *buf = (unsigned char *)malloc((size_t)W * H * 4);
    GLint bits[6], osmesa_format = -1;
    unsigned char px[4];
    int i, bpp = ct_format_bytes(format);
    static const GLenum bit_names[6] = { GL_RED_BITS, GL_GREEN_BITS, GL_BLUE_BITS,
                                         GL_ALPHA_BITS, GL_DEPTH_BITS, GL_STENCIL_BITS };
    char label[80];

    printf("%s: context %s\n", name, ctx ? "created" : "failed");
    if (!ctx) {
        free(buf);
        return;
    }
    memset(buf, 0x5A, (size_t)W * H * 4);
    printf("%s: make current %d\n", name, OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H));
    for (i = 0; i < 6; i++)
        glGetIntegerv(bit_names[i], &bits[i]);
    printf("%s: bits r %d g %d b %d a %d depth %d stencil %d\n", name, bits[0], bits[1],
           bits[2], bits[3], bits[4], bits[5]);
    OSMesaGetIntegerv(OSMESA_FORMAT, &osmesa_format);
    printf("%s: OSMESA_FORMAT 0x%x\n", name, osmesa_format);
    draw();
    /* Pixel (12, 10): inside the red corner of the triangle, not under the quad. */
    glReadPixels(12, 10, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    sprintf(label, "%s: glReadPixels at 12,10", name);
    ct_print_bytes(label, px, 4);
    /* Pixel (60, 40): triangle (near) vs quad (far). */
    glReadPixels(60, 40, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    sprintf(label, "%s: glReadPixels at 60,40", name);
    ct_print_bytes(label, px, 4);
    /* The clear colour in the raw buffer: pixel (0, H - 1), the first pixel
     * of the last buffer row. */
    sprintf(label, "%s: raw bytes of pixel 0,%d", name, H - 1);
    ct_print_bytes(label, buf + (size_t)(H - 1) * W * bpp, bpp);
    ct_check(name);
    ct_blit(canvas, CANVAS_W, (slot % 3) * (W + 4), (slot / 3) * (H + 4), buf, W, H, W, format, 1);
    OSMesaDestroyContext(ctx);
    free(buf);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    unsigned char *canvas = (unsigned char *)calloc((size_t)CANVAS_W * CANVAS_H, 4);
    static const int attribs[] = { OSMESA_FORMAT, OSMESA_BGRA, OSMESA_DEPTH_BITS, 16, 0 };

    run("CreateContext RGBA", OSMesaCreateContext(OSMESA_RGBA, NULL), OSMESA_RGBA, canvas, 0);
    run("BGRA", OSMesaCreateContextExt(OSMESA_BGRA, 24, 8, 0, NULL), OSMESA_BGRA, canvas, 1);
    run("ARGB", OSMesaCreateContextExt(OSMESA_ARGB, 24, 0, 0, NULL), OSMESA_ARGB, canvas, 2);
    run("RGBA depth 16", OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL), OSMESA_RGBA, canvas, 3);
    run("RGBA no depth", OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL), OSMESA_RGBA, canvas, 4);
    run("Attribs BGRA depth 16", OSMesaCreateContextAttribs(attribs, NULL), OSMESA_BGRA, canvas, 5);
    ct_write_pam(out, CANVAS_W, CANVAS_H, canvas, 0);
    free(canvas);
    return 0;
}
