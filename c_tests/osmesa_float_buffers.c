/* osmesa_float_buffers: OSMesaMakeCurrent with GL_FLOAT and GL_UNSIGNED_SHORT buffers,
 * the types PyOpenGL's OSMesa platform (MuJoCo, dm_control) and 16-bit users pass:
 * OSMESA_RGBA, OSMESA_BGRA and OSMESA_ARGB (Mesa stores all three in R, G, B, A order
 * for these types), each drawing a smooth, blended picture. The image is the buffers
 * brought back to 8 bits a channel (rounded) side by side; the prints are those 8-bit
 * values of a cleared and a smooth pixel and glReadPixels. Both render into these
 * buffers at their precision; osmesa_types compares their values bit for bit.
 * OSMESA_RGB is left out: Mesa 22.3 renders
 * garbage into R16G16B16 buffers (its cleared pixels read 0, glReadPixels red). */
#include "common.h"

#define W 64
#define H 48
#define SLOTS 5
#define CANVAS_W (SLOTS * (W + 4))

static void draw(void)
{
    glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    ct_pixel_projection(0, 0, W, H);
    glBegin(GL_TRIANGLES);
    glColor4f(1, 0, 0, 1); glVertex2f(2, 2);
    glColor4f(0, 1, 0, 0.5f); glVertex2f(62, 6);
    glColor4f(0, 0, 1, 0.25f); glVertex2f(30, 46);
    glEnd();
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(1, 1, 0, 0.3f);
    glRectf(20, 10, 60, 40);
    glDisable(GL_BLEND);
    glFinish();
}

static unsigned char to8(double v)
{
    double r = v * 255.0 + 0.5;
    return (unsigned char)(r < 0 ? 0 : r > 255 ? 255 : r);
}

static void run(const char *name, GLenum format, GLenum type, unsigned char *canvas, int slot)
{
    int channels = format == OSMESA_RGB ? 3 : 4;
    int size = type == GL_FLOAT ? 4 : 2;
    unsigned char *buf = (unsigned char *)malloc((size_t)W * H * channels * size);
    unsigned char *rgba = (unsigned char *)malloc((size_t)W * H * 4);
    OSMesaContext ctx = OSMesaCreateContextExt(format, 24, 8, 0, NULL);
    GLint value = 0;
    unsigned char px[4];
    char label[80];
    int i, c;

    printf("%s: make current %d\n", name, OSMesaMakeCurrent(ctx, buf, type, W, H));
    OSMesaGetIntegerv(OSMESA_TYPE, &value);
    printf("%s: OSMESA_TYPE 0x%x\n", name, value);
    draw();
    for (i = 0; i < W * H; i++) {
        for (c = 0; c < 4; c++) {
            double v = 1.0;
            if (c < channels) {
                const unsigned char *p = buf + ((size_t)i * channels + c) * size;
                if (type == GL_FLOAT) {
                    float f;
                    memcpy(&f, p, 4);
                    v = f;
                } else {
                    unsigned short u;
                    memcpy(&u, p, 2);
                    v = u / 65535.0;
                }
            }
            rgba[i * 4 + c] = to8(v);
        }
    }
    sprintf(label, "%s: buffer at 0,%d (cleared), 8 bits", name, H - 1);
    ct_print_bytes(label, rgba + (size_t)(H - 1) * W * 4, 4);
    sprintf(label, "%s: buffer at 10,6 (smooth), 8 bits", name);
    ct_print_bytes(label, rgba + (size_t)(6 * W + 10) * 4, 4);
    glReadPixels(10, 6, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    sprintf(label, "%s: glReadPixels at 10,6", name);
    ct_print_bytes(label, px, 4);
    ct_check(name);
    ct_blit(canvas, CANVAS_W, slot * (W + 4), 0, rgba, W, H, W, OSMESA_RGBA, 1);
    OSMesaDestroyContext(ctx);
    free(rgba);
    free(buf);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    unsigned char *canvas = (unsigned char *)calloc((size_t)CANVAS_W * H, 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    static float small[4 * 4 * 4];

    run("RGBA float", OSMESA_RGBA, GL_FLOAT, canvas, 0);
    run("BGRA float", OSMESA_BGRA, GL_FLOAT, canvas, 1);
    run("ARGB float", OSMESA_ARGB, GL_FLOAT, canvas, 2);
    run("RGBA ushort", OSMESA_RGBA, GL_UNSIGNED_SHORT, canvas, 3);
    run("BGRA ushort", OSMESA_BGRA, GL_UNSIGNED_SHORT, canvas, 4);
    /* Types no format takes: OSMESA_RGB_565 only with GL_UNSIGNED_SHORT_5_6_5. */
    printf("RGBA with GL_SHORT: %d\n", OSMesaMakeCurrent(ctx, small, GL_SHORT, 4, 4));
    printf("RGBA with GL_UNSIGNED_INT: %d\n", OSMesaMakeCurrent(ctx, small, GL_UNSIGNED_INT, 4, 4));
    OSMesaDestroyContext(ctx);
    ctx = OSMesaCreateContextExt(OSMESA_RGB_565, 16, 0, 0, NULL);
    printf("565 with GL_FLOAT: %d\n", OSMesaMakeCurrent(ctx, small, GL_FLOAT, 4, 4));
    OSMesaDestroyContext(ctx);
    ct_write_pam(out, CANVAS_W, H, canvas, 0);
    free(canvas);
    return 0;
}
