/* pixelmap_draw: glDrawPixels through the pixel transfer operations: RGBA scale and bias
 * (including values pushed out of [0, 1]), colour maps of sizes 1, 2, 7, 64 and 256
 * (also with scale and bias; Mesa 22.3 looks blue and alpha up in the image itself),
 * depth scale and bias tested against a depth ramp, stencil images (which Mesa draws
 * without index shift, offset or map; shown through the stencil test), in a display
 * list whose glPixelMap copied its table, under glPushAttrib(GL_PIXEL_MODE_BIT), and
 * colour-index images through the I->RGBA maps (which is all Mesa applies to them). */
#include "common.h"

#define W 160
#define H 120
#define IW 32
#define IH 16

static unsigned char img[IW * IH * 4];

static void make_image(void)
{
    int i, j;
    for (j = 0; j < IH; j++) {
        for (i = 0; i < IW; i++) {
            unsigned char *p = img + 4 * (j * IW + i);
            p[0] = (unsigned char)(i * 255 / (IW - 1));
            p[1] = (unsigned char)(j * 255 / (IH - 1));
            p[2] = (unsigned char)((i * 37 + j * 11) & 0xFF);
            p[3] = (unsigned char)(255 - i * 4);
        }
    }
}

static void draw_at(int x, int y)
{
    glRasterPos2i(x, y);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, img);
}

static void reset_transfer(void)
{
    glPixelTransferf(GL_RED_SCALE, 1); glPixelTransferf(GL_GREEN_SCALE, 1);
    glPixelTransferf(GL_BLUE_SCALE, 1); glPixelTransferf(GL_ALPHA_SCALE, 1);
    glPixelTransferf(GL_RED_BIAS, 0); glPixelTransferf(GL_GREEN_BIAS, 0);
    glPixelTransferf(GL_BLUE_BIAS, 0); glPixelTransferf(GL_ALPHA_BIAS, 0);
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
}

int main(int argc, char **argv)
{
    GLfloat map[256];
    /* Separate copies: Mesa's glDrawPixels cache would reuse the texture of an
     * earlier call with the same pointer and bytes, transfer applied. */
    static GLfloat depth[3][IW * IH];
    GLubyte sten[IW * IH];
    GLuint list;
    int i;
    ct_window win = ct_open(W, H);
    make_image();
    ct_pixel_projection(0, 0, W, H);
    glClearColor(0.2f, 0.2f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

    draw_at(2, 2);
    /* Scale and bias. */
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_GREEN_BIAS, 0.25f);
    glPixelTransferf(GL_BLUE_SCALE, -1.0f);
    glPixelTransferf(GL_BLUE_BIAS, 1.0f);
    glPixelTransferf(GL_ALPHA_SCALE, 3.3f);
    draw_at(38, 2);
    glPixelTransferf(GL_RED_SCALE, 1.7f);
    glPixelTransferf(GL_RED_BIAS, -0.3f);
    glPixelTransferf(GL_GREEN_SCALE, 0.33f);
    draw_at(74, 2);
    reset_transfer();

    /* Colour maps of several sizes. */
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    map[0] = 0.6f;
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 1, map);
    map[0] = 1.0f; map[1] = 0.0f;
    glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 2, map);
    for (i = 0; i < 7; i++)
        map[i] = (float)(i * i) / 36.0f;
    glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 7, map);
    for (i = 0; i < 64; i++)
        map[i] = 1.0f - (float)i / 63.0f;
    glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 64, map);
    draw_at(110, 2);
    for (i = 0; i < 256; i++)
        map[i] = (float)((i * 7) % 256) / 255.0f;
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 256, map);
    for (i = 0; i < 3; i++)
        map[i] = 0.5f * (float)i;
    glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 3, map);
    draw_at(2, 22);
    /* Maps after scale and bias; values outside [0, 1] hit the ends of the map. */
    glPixelTransferf(GL_RED_SCALE, 2.0f);
    glPixelTransferf(GL_RED_BIAS, -0.5f);
    glPixelTransferf(GL_GREEN_SCALE, 0.5f);
    draw_at(38, 22);
    reset_transfer();

    /* A display list: glPixelMap copies its table. */
    list = glGenLists(1);
    for (i = 0; i < 16; i++)
        map[i] = (float)(15 - i) / 15.0f;
    glNewList(list, GL_COMPILE);
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 16, map);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    glPixelTransferf(GL_BLUE_BIAS, -0.2f);
    glEndList();
    for (i = 0; i < 16; i++)
        map[i] = 1.0f;
    glPushAttrib(GL_PIXEL_MODE_BIT);
    glCallList(list);
    draw_at(74, 22);
    glPopAttrib();
    /* The pop restored MAP_COLOR and the bias, but not the map (not in the group). */
    draw_at(110, 22);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    draw_at(110, 42);
    reset_transfer();

    /* Depth scale and bias against a depth ramp drawn first. */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    for (i = 0; i < IW * IH; i++)
        depth[0][i] = depth[1][i] = depth[2][i] = (float)(i % IW) / (IW - 1);
    glColor3f(0.9f, 0.1f, 0.9f);
    glRasterPos2i(2, 45);
    glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.25f);
    glDrawPixels(IW, IH, GL_DEPTH_COMPONENT, GL_FLOAT, depth[0]);
    glPixelTransferf(GL_DEPTH_SCALE, 1.0f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.0f);
    glColor3f(0.1f, 0.9f, 0.3f);
    glRasterPos3f(2, 45, 0.2f);
    glDrawPixels(IW, IH, GL_DEPTH_COMPONENT, GL_FLOAT, depth[1]);
    glPixelTransferf(GL_DEPTH_SCALE, 3.0f);
    glPixelTransferf(GL_DEPTH_BIAS, -1.0f);
    glColor3f(1, 1, 0);
    glRasterPos2i(38, 45);
    glDrawPixels(IW, IH, GL_DEPTH_COMPONENT, GL_FLOAT, depth[2]);
    glPixelTransferf(GL_DEPTH_SCALE, 1.0f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.0f);
    glDisable(GL_DEPTH_TEST);

    /* Colour indices through the I->R/G/B/A maps; Mesa applies no index shift or
     * offset, scale or bias to them. */
    {
        static GLubyte ci[IW * IH];
        static GLushort ci16[IW * IH];
        for (i = 0; i < IW * IH; i++) {
            ci[i] = (GLubyte)(i * 3);
            ci16[i] = (GLushort)(i * 1001);
        }
        for (i = 0; i < 16; i++)
            map[i] = (float)i / 15.0f * 0.7f + 0.013f;
        glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 16, map);
        for (i = 0; i < 8; i++)
            map[i] = 1.0f - (float)i / 7.0f;
        glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 8, map);
        map[0] = 0.3f; map[1] = 0.9f;
        glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 2, map);
        glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 1, map + 1);
        glPixelTransferi(GL_INDEX_SHIFT, 1);
        glPixelTransferf(GL_RED_SCALE, 0.5f);
        glRasterPos2i(110, 62);
        glDrawPixels(IW, IH, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, ci);
        glPixelTransferi(GL_INDEX_SHIFT, 0);
        glPixelTransferf(GL_RED_SCALE, 1.0f);
        glRasterPos2i(110, 80);
        glPixelZoom(1.0f, 0.5f);
        glDrawPixels(IW, IH, GL_COLOR_INDEX, GL_UNSIGNED_SHORT, ci16);
        glPixelZoom(1.0f, 1.0f);
    }

    /* Stencil: shift, offset and the S->S map, then the stencil test shows bands. */
    for (i = 0; i < IW * IH; i++)
        sten[i] = (GLubyte)(i % IW);
    glRasterPos2i(2, 70);
    glPixelTransferi(GL_INDEX_SHIFT, 2);
    glPixelTransferi(GL_INDEX_OFFSET, 3);
    glDrawPixels(IW, IH, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, sten);
    glRasterPos2i(38, 70);
    glPixelTransferi(GL_INDEX_SHIFT, -1);
    glPixelTransferi(GL_INDEX_OFFSET, 200);
    glDrawPixels(IW, IH, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, sten);
    glPixelTransferi(GL_INDEX_SHIFT, 0);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    for (i = 0; i < 32; i++)
        map[i] = (float)((i * 5) % 32) * 8.0f;
    glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 32, map);
    glPixelTransferi(GL_MAP_STENCIL, GL_TRUE);
    glRasterPos2i(74, 70);
    glDrawPixels(IW, IH, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, sten);
    glPixelTransferi(GL_MAP_STENCIL, GL_FALSE);
    glEnable(GL_STENCIL_TEST);
    for (i = 0; i < 8; i++) {
        glStencilFunc(GL_LESS, i * 32, 0xFF);
        glColor3f((float)i / 7.0f, 1.0f - (float)i / 7.0f, 0.5f);
        glRecti(0, 68 + 2 * i, W, 70 + 2 * i);
        glRecti(0, 68 + 2 * i + 16, W, 70 + 2 * i + 16);
    }
    glDisable(GL_STENCIL_TEST);
    ct_check("end");
    ct_finish(&win, ct_path(argc, argv));
    return 0;
}
