/* copypixels_color: glCopyPixels(GL_COLOR) without zoom (Mesa's blit), overlapping in
 * every direction, with pixel zoom (2, -1, 0.5, 1.5, -2 x 0.75), through blending, the
 * alpha test, a colour mask (which Mesa's blit ignores), no draw buffer, the scissor
 * box, the pixel transfer (scale, bias, maps),
 * from a partly off-screen source, in a display list, with an invalid raster position;
 * the errors are printed. */
#include "common.h"

#define W 192
#define H 128

static void source(int x, int y)
{
    static GLubyte img[24 * 24 * 4];
    int i, j;
    for (j = 0; j < 24; j++) {
        for (i = 0; i < 24; i++) {
            GLubyte *p = img + 4 * (j * 24 + i);
            p[0] = (GLubyte)(i * 11);
            p[1] = (GLubyte)(j * 11);
            p[2] = (GLubyte)(((i / 4 + j / 4) & 1) * 200 + 30);
            p[3] = (GLubyte)((i + j) * 5 + 10);
        }
    }
    glRasterPos2i(x, y);
    glDrawPixels(24, 24, GL_RGBA, GL_UNSIGNED_BYTE, img);
}

static void copy_to(int x, int y, int sx, int sy, int w, int h)
{
    glRasterPos2i(x, y);
    glCopyPixels(sx, sy, w, h, GL_COLOR);
}

int main(int argc, char **argv)
{
    GLfloat map[4] = {1.0f, 0.6f, 0.3f, 0.0f};
    GLuint list;
    ct_window win = ct_open(W, H);
    ct_pixel_projection(0, 0, W, H);
    glClearColor(0.1f, 0.15f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    source(2, 2);

    /* Plain copy (blit) and overlapping copies (textured-quad path in Mesa). */
    copy_to(30, 2, 2, 2, 24, 24);
    source(58, 2);
    copy_to(62, 5, 58, 2, 24, 24);
    source(90, 2);
    copy_to(87, 0, 90, 2, 24, 24);

    /* Zoom. */
    glPixelZoom(2.0f, 2.0f);
    copy_to(120, 2, 2, 2, 24, 24);
    glPixelZoom(-1.0f, 1.0f);
    copy_to(26, 30, 2, 2, 24, 24);
    glPixelZoom(0.5f, 0.5f);
    copy_to(30, 30, 2, 2, 24, 24);
    glPixelZoom(1.5f, 1.5f);
    copy_to(44, 30, 2, 2, 24, 24);
    glPixelZoom(-2.0f, 0.75f);
    copy_to(128, 56, 2, 2, 24, 24);
    glPixelZoom(1.0f, 1.0f);

    /* Fragment operations. */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    copy_to(80, 30, 2, 2, 24, 24);
    glDisable(GL_BLEND);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    copy_to(2, 60, 2, 2, 24, 24);
    glDisable(GL_ALPHA_TEST);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ZERO);
    copy_to(30, 60, 2, 2, 24, 24);
    glDisable(GL_BLEND);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glEnable(GL_SCISSOR_TEST);
    glScissor(60, 64, 14, 12);
    copy_to(58, 60, 2, 2, 24, 24);
    glDisable(GL_SCISSOR_TEST);

    /* Pixel transfer: scale and bias, then the colour maps. */
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_BLUE_BIAS, 0.3f);
    copy_to(86, 60, 2, 2, 24, 24);
    glPixelTransferf(GL_RED_SCALE, 1.0f);
    glPixelTransferf(GL_BLUE_BIAS, 0.0f);
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 4, map);
    glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 2, map);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    copy_to(2, 90, 2, 2, 24, 24);
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE);

    /* Source partly outside the window, without and with zoom. */
    copy_to(30, 90, -10, -6, 24, 24);
    glPixelZoom(1.0f, -1.0f);
    copy_to(58, 120, 180, 120, 24, 24);
    glPixelZoom(1.0f, 1.0f);

    /* Mesa's blit ignores the colour mask; with no draw buffer nothing is copied. */
    glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
    copy_to(120, 56, 2, 2, 6, 6);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDrawBuffer(GL_NONE);
    copy_to(120, 64, 2, 2, 6, 6);
    glDrawBuffer(GL_FRONT);

    /* A display list. */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glRasterPos2i(90, 96);
    glCopyPixels(10, 10, 16, 16, GL_COLOR);
    glEndList();
    glCallList(list);

    /* Invalid raster position: nothing. */
    glRasterPos4f(0, 0, 0, 0);
    glCopyPixels(2, 2, 24, 24, GL_COLOR);
    ct_check("copy with invalid raster position");

    glRasterPos2i(150, 100);
    glCopyPixels(0, 0, -1, 4, GL_COLOR);
    ct_check("negative width");
    glCopyPixels(0, 0, 4, 4, GL_RGBA);
    ct_check("type GL_RGBA");
    glBegin(GL_POINTS);
    glCopyPixels(0, 0, 4, 4, GL_COLOR);
    glEnd();
    ct_check("inside glBegin");
    ct_check("end");
    ct_finish(&win, ct_path(argc, argv));
    return 0;
}
