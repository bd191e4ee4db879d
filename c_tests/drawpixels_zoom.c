/* drawpixels_zoom: glPixelZoom with factors that put pixel centres exactly on texel
 * boundaries (0.5, 1.5, 2.5, 0.25, 1/3, negative ones), on a framebuffer whose size is
 * not a power of two, with images partly outside the window (clipped quads), for
 * colour, depth and stencil images. Every texel has its own colour, so a pixel showing
 * a neighbouring texel is off. */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#define W 150
#define H 113

static unsigned char img[24 * 24 * 4];

static void zoomed(int x, int y, float zx, float zy, int w, int h)
{
    glPixelZoom(zx, zy);
    glWindowPos2i(x, y);
    glDrawPixels(w, h, GL_RGBA, GL_UNSIGNED_BYTE, img);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);
    static const float zooms[] = {0.5f,  1.5f,  2.5f,  0.25f, 0.75f, 1.0f / 3.0f,
                                  -0.5f, -1.5f, -1.0f, 2.0f,  1.25f, -0.7f,
                                  0.3f,  3.0f,  -2.5f, 0.6f};
    unsigned state = 1;
    int i, j;

    for (j = 0; j < 24; j++) {
        for (i = 0; i < 24; i++) {
            unsigned char *p = img + 4 * (j * 24 + i);
            p[0] = (unsigned char)(i * 10 + 5);
            p[1] = (unsigned char)(j * 10 + 5);
            p[2] = (unsigned char)(((i ^ j) & 1) ? 255 : 60);
            p[3] = 255;
        }
    }
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 24);

    /* A grid of factor pairs, 6 x 4 cells of 25 x 28 pixels. */
    for (j = 0; j < 4; j++) {
        for (i = 0; i < 6; i++) {
            float zx = zooms[(i + 5 * j) % 16], zy = zooms[(3 * i + j + 2) % 16];
            int x = 25 * i + (zx < 0 ? 24 : 1), y = 28 * j + (zy < 0 ? 27 : 1);
            zoomed(x, y, zx, zy, 9, 11);
        }
    }

    /* Images crossing each edge of the window. */
    zoomed(-5, 40, 1.5f, 0.5f, 13, 17);
    zoomed(W - 9, 60, 2.5f, 0.75f, 9, 13);
    zoomed(40, -6, 0.5f, 1.5f, 17, 9);
    zoomed(70, H - 7, -1.5f, 2.5f, 11, 7);
    zoomed(W + 4, 20, -0.5f, 0.5f, 21, 19);
    zoomed(10, H + 3, 1.5f, -1.5f, 9, 9);

    /* Pseudo-random cases. */
    for (i = 0; i < 12; i++) {
        float zx = zooms[ct_rand(&state) % 16], zy = zooms[ct_rand(&state) % 16];
        int x = (int)(ct_rand(&state) % (W + 20)) - 10;
        int y = (int)(ct_rand(&state) % (H + 20)) - 10;
        zoomed(x, y, zx, zy, 1 + (int)(ct_rand(&state) % 23), 1 + (int)(ct_rand(&state) % 23));
    }
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);

    /* Zoomed depth and stencil images, shown by quads through the tests. */
    ct_pixel_projection(0, 0, W, H);
    {
        GLfloat d[10 * 6];
        GLubyte s[10 * 6];
        for (i = 0; i < 10 * 6; i++) {
            d[i] = (i % 2) ? 0.25f : 0.75f;
            s[i] = (GLubyte)((i % 3) + 1);
        }
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_ALWAYS);
        glColor3f(1.0f, 1.0f, 1.0f);
        glPixelZoom(1.5f, 0.5f);
        glWindowPos2i(101, 85);
        glDrawPixels(10, 6, GL_DEPTH_COMPONENT, GL_FLOAT, d);
        glPixelZoom(-0.5f, 2.5f);
        glWindowPos2i(148, 85);
        glDrawPixels(10, 6, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
        glPixelZoom(1.0f, 1.0f);
        glDepthFunc(GL_LESS);
        glColor3f(1.0f, 0.0f, 1.0f);
        glRectf(100.0f, 84.0f, 118.0f, 90.0f);
        glDisable(GL_DEPTH_TEST);
        glEnable(GL_STENCIL_TEST);
        for (i = 1; i <= 3; i++) {
            glStencilFunc(GL_EQUAL, i, 0xFF);
            glColor3f(i == 1 ? 1.0f : 0.0f, i == 2 ? 1.0f : 0.0f, i == 3 ? 1.0f : 0.0f);
            glRectf(140.0f, 84.0f, 150.0f, 100.0f);
        }
        glDisable(GL_STENCIL_TEST);
    }

    ct_finish(&win, out);
    return 0;
}
