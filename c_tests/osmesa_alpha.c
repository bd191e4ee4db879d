/* osmesa_alpha: which OSMesa formats have an alpha channel. For each format: GL_ALPHA_BITS,
 * the colour glReadPixels returns after a clear with alpha 0.5, and a GL_DST_ALPHA blend
 * (the destination alpha is 1 where the buffer has no alpha). The image is the RGBA
 * context's frame; the RGB_565 context's colours are not printed (Mesa stores 5/6/5 bits
 * there, softgl 8). */
#include "common.h"

static void probe(GLenum format, const char *name, GLenum type, void *buffer, int colors)
{
    OSMesaContext ctx = OSMesaCreateContextExt(format, 16, 0, 0, NULL);
    GLint alpha_bits = -1;
    float clear[4], blended[4];
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, type, 16, 16)) {
        printf("%s: no context\n", name);
        return;
    }
    glGetIntegerv(GL_ALPHA_BITS, &alpha_bits);
    glClearColor(0.2f, 0.4f, 0.6f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    glReadPixels(1, 1, 1, 1, GL_RGBA, GL_FLOAT, clear);
    glBlendFunc(GL_DST_ALPHA, GL_ZERO);
    glEnable(GL_BLEND);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glRectf(-1.0f, -1.0f, 1.0f, 1.0f);
    glDisable(GL_BLEND);
    glReadPixels(1, 1, 1, 1, GL_RGBA, GL_FLOAT, blended);
    printf("%s: GL_ALPHA_BITS %d, read alpha %.4f", name, alpha_bits, clear[3]);
    if (colors)
        printf(", colour %.4f %.4f %.4f, DST_ALPHA blend %.4f", clear[0], clear[1], clear[2],
               blended[0]);
    printf(", blended alpha %.4f\n", blended[3]);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
}

int main(int argc, char **argv)
{
    static unsigned char rgba[64 * 64 * 4], rgb[64 * 64 * 3];
    static unsigned short rgb565[64 * 64];
    const char *out = ct_path(argc, argv);
    ct_window win;
    probe(OSMESA_BGRA, "OSMESA_BGRA", GL_UNSIGNED_BYTE, rgba, 1);
    probe(OSMESA_ARGB, "OSMESA_ARGB", GL_UNSIGNED_BYTE, rgba, 1);
    probe(OSMESA_RGB, "OSMESA_RGB", GL_UNSIGNED_BYTE, rgb, 1);
    probe(OSMESA_RGB_565, "OSMESA_RGB_565", GL_UNSIGNED_SHORT_5_6_5, rgb565, 0);
    win = ct_open(32, 32);
    glClearColor(0.2f, 0.4f, 0.6f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBlendFunc(GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA);
    glEnable(GL_BLEND);
    glColor4f(1.0f, 0.0f, 0.0f, 1.0f);
    glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
    ct_finish(&win, out);
    return 0;
}
