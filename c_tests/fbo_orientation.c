/* fbo_orientation: one scene drawn into the window and into a framebuffer object of odd
 * height, the object's pixels then copied beside it. llvmpipe rasterizes a window y down
 * and an object y up, so every place its arithmetic follows its own y shows here: line
 * ends and ties, point squares, sprites and their coordinate origin, textured triangles'
 * planes and the 2x2 quads of the level of detail, zoomed glDrawPixels and glCopyPixels,
 * glBitmap, and the attachment's depth and stencil seen through tests. */
#include "fbo_common.h"

#define W 200
#define H 130
#define FW 97
#define FH 61

static GLuint checker, mipmapped;

static GLuint make_texture(int size, int mipmaps)
{
    static GLubyte texels[64 * 64 * 4];
    GLuint tex;
    int i, j, level;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    for (level = 0; size >> level >= 1; level++) {
        int n = size >> level;
        for (j = 0; j < n; j++)
            for (i = 0; i < n; i++) {
                GLubyte *t = texels + 4 * (j * n + i);
                t[0] = (GLubyte)(i * 255 / (n > 1 ? n - 1 : 1));
                t[1] = (GLubyte)(j * 255 / (n > 1 ? n - 1 : 1));
                t[2] = (GLubyte)((((i / 2) + (j / 2)) & 1) ? 255 : 40 * level);
                t[3] = 255;
            }
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA8, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     texels);
        if (!mipmaps)
            break;
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                    mipmaps ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    return tex;
}

/* The scene, in a FW x FH region at the current viewport origin (pixel projection);
 * `pass` changes the stipple pattern (Mesa turns a pattern for the buffer current when
 * it changes: the same pattern in the next buffer would keep the window's). */
static void scene(int pass)
{
    static GLubyte image[7 * 5 * 4];
    static const GLubyte glyph[8] = {0x18, 0x3c, 0x66, 0xc3, 0xff, 0xc3, 0xc3, 0x00};
    static GLubyte stipple[128];
    int i;
    for (i = 0; i < 7 * 5 * 4; i++)
        image[i] = (GLubyte)(i * 37 + 11);
    for (i = 0; i < 128; i++)
        stipple[i] = (GLubyte)(((i & 4) ? 0xcc : 0x33) ^ (i * 13 + pass * 7));

    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

    /* Textured triangles: nearest, then mipmapped and minified in perspective. */
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glBindTexture(GL_TEXTURE_2D, checker);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 1);
    glTexCoord2f(0, 0); glVertex2f(2.3f, 2.7f);
    glTexCoord2f(1, 0.1f); glVertex2f(40.6f, 5.1f);
    glTexCoord2f(0.3f, 1); glVertex2f(12.2f, 37.9f);
    glEnd();
    glBindTexture(GL_TEXTURE_2D, mipmapped);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex3f(0.0f, -1.0f, -1.2f);
    glTexCoord2f(4, 0); glVertex3f(1.0f, -1.0f, -1.2f);
    glTexCoord2f(4, 4); glVertex3f(1.0f, 0.9f, -6.0f);
    glTexCoord2f(0, 4); glVertex3f(0.0f, 0.9f, -6.0f);
    glEnd();
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glDisable(GL_TEXTURE_2D);

    /* Lines: ends on pixel-centre boundaries, horizontal and vertical ties, wide. */
    glBegin(GL_LINES);
    glColor3f(1, 0.3f, 0.2f); glVertex2f(2.5f, 45.0f);
    glColor3f(0.2f, 1, 0.3f); glVertex2f(30.0f, 52.5f);
    glColor3f(1, 1, 0); glVertex2f(5.0f, 58.0f); glVertex2f(30.0f, 58.0f);
    glColor3f(0, 1, 1); glVertex2f(33.0f, 40.5f); glVertex2f(33.0f, 59.5f);
    glColor3f(1, 0, 1); glVertex2f(36.25f, 41.75f); glVertex2f(44.5f, 59.0f);
    glEnd();
    glLineWidth(3.0f);
    glBegin(GL_LINE_STRIP);
    glColor3f(0.9f, 0.9f, 0.9f);
    glVertex2f(47.5f, 42.0f); glVertex2f(60.0f, 47.5f); glVertex2f(52.0f, 58.5f);
    glEnd();
    glLineWidth(1.0f);

    /* Points, legacy and sprites. */
    glBegin(GL_POINTS);
    glColor3f(1, 0.5f, 0); glVertex2f(66.0f, 44.0f);
    glEnd();
    glPointSize(2.0f);
    glBegin(GL_POINTS);
    glVertex2f(70.0f, 44.0f); glVertex2f(74.5f, 44.5f);
    glEnd();
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    glVertex2f(79.0f, 45.0f); glVertex2f(84.5f, 44.0f);
    glEnd();
    glPointSize(2.5f);
    glBegin(GL_POINTS);
    glVertex2f(89.0f, 44.25f);
    glEnd();
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, checker);
    glEnable(GL_POINT_SPRITE_ARB);
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_TRUE);
    glPointSize(9.0f);
    glBegin(GL_POINTS);
    glColor3f(1, 1, 1); glVertex2f(70.0f, 54.0f); glVertex2f(81.3f, 53.6f);
    glEnd();
    glPointSize(6.5f);
    glBegin(GL_POINTS);
    glVertex2f(91.5f, 54.5f);
    glEnd();
    glDisable(GL_POINT_SPRITE_ARB);
    glDisable(GL_TEXTURE_2D);
    glPointSize(1.0f);

    /* Zoomed glDrawPixels and glBitmap, a zoomed glCopyPixels of the first triangle. */
    glRasterPos2i(46, 4);
    glPixelZoom(1.5f, 2.5f);
    glDrawPixels(7, 5, GL_RGBA, GL_UNSIGNED_BYTE, image);
    glPixelZoom(1.0f, 1.0f);
    glColor3f(0.3f, 0.8f, 1.0f);
    glRasterPos2i(60, 4);
    glBitmap(8, 8, 0, 0, 9, 0, glyph);
    glBitmap(8, 8, 0, 0, 9, 0, glyph);
    glRasterPos2i(60, 16);
    glPixelZoom(0.75f, 1.25f);
    glCopyPixels(4, 4, 30, 16, GL_COLOR);
    glPixelZoom(1.0f, 1.0f);

    /* Stencil and depth: a stippled polygon writes stencil 1; depth-tested bars over it
     * show where it and the depth of a slanted quad are. */
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glEnable(GL_POLYGON_STIPPLE);
    glPolygonStipple(stipple);
    glColor3f(0.5f, 0.5f, 0.5f);
    glRectf(86.0f, 3.5f, 95.0f, 30.5f);
    glDisable(GL_POLYGON_STIPPLE);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glColor3f(1, 0.2f, 0.6f);
    glRectf(86.0f, 10.0f, 95.0f, 20.0f);
    glDisable(GL_STENCIL_TEST);
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_QUADS);
    glColor3f(0.2f, 0.2f, 0.8f);
    glVertex3f(76.0f, 24.0f, -0.9f); glVertex3f(84.0f, 24.0f, 0.9f);
    glVertex3f(84.0f, 38.0f, 0.9f); glVertex3f(76.0f, 38.0f, -0.9f);
    glColor3f(0.9f, 0.7f, 0.1f);
    glVertex3f(75.0f, 29.0f, 0.0f); glVertex3f(85.0f, 29.0f, 0.0f);
    glVertex3f(85.0f, 33.0f, 0.0f); glVertex3f(75.0f, 33.0f, 0.0f);
    glEnd();
    glDisable(GL_DEPTH_TEST);
}

int main(int argc, char **argv)
{
    static GLubyte pixels[FW * FH * 4];
    GLuint fbo;
    ct_window win = ct_open(W, H);
    checker = make_texture(8, 0);
    mipmapped = make_texture(64, 1);

    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    /* The window: a FW x FH scissored region at (2, 2). */
    glViewport(2, 2, FW, FH);
    glEnable(GL_SCISSOR_TEST);
    glScissor(2, 2, FW, FH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, FW, 0, FH, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    scene(0);
    glDisable(GL_SCISSOR_TEST);

    /* The object. */
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              ct_renderbuffer(GL_RGBA8, FW, FH));
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                              ct_renderbuffer(GL_DEPTH24_STENCIL8, FW, FH));
    printf("object: 0x%04X\n", glCheckFramebufferStatus(GL_FRAMEBUFFER));
    glViewport(0, 0, FW, FH);
    scene(1);
    glReadPixels(0, 0, FW, FH, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glRasterPos2i(FW + 4, 2);
    glDrawPixels(FW, FH, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    /* The object's pixels again, below, through a 1:1 blit. */
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
    glBlitFramebuffer(0, 0, FW, FH, 2, FH + 4, FW + 2, 2 * FH + 4, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);

    ct_check("end");
    ct_finish(&win, ct_path(argc, argv));
    return 0;
}
