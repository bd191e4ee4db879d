/* deferred_order: filled triangle batches (which softgl queues and draws later, at its
 * flush points) interleaved with everything that must see them drawn first or must
 * draw in between: glBitmap, glDrawPixels, glCopyPixels, glReadPixels fed back with
 * glDrawPixels, glCopyTexImage2D and a textured quad, a scissored glClear, lines and
 * points, GL_LINE polygons, a state change between batches, glRenderMode(GL_SELECT)
 * around a batch, glDrawBuffer(GL_NONE), and a batch of more than 64K vertices. */
#include "common.h"

#define W 160
#define H 120

/* A lit strip of n quads across [x0, x1] at height y, depth z. */
static void strip(float x0, float x1, float y, float h, float z, int n)
{
    int i;
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= n; i++) {
        float x = x0 + (x1 - x0) * (float)i / (float)n;
        glNormal3f(0.3f * (float)(i % 3) - 0.3f, 0.2f, 1.0f);
        glVertex3f(x, y, z);
        glVertex3f(x, y + h, z + 0.1f * (float)(i % 2));
    }
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLubyte bits[8] = {0xFF, 0x81, 0xBD, 0xA5, 0xA5, 0xBD, 0x81, 0xFF};
    static const GLfloat diffuse[4] = {0.8f, 0.5f, 0.3f, 1.0f};
    static GLubyte readback[24 * 16 * 4];
    static GLubyte pixels[8 * 8 * 4];
    GLuint names[8], tex;
    int i;
    ct_window win = ct_open(W, H);

    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);

    /* Strips, then a bitmap and pixels over them (they must land on top). */
    strip(4, 76, 4, 10, 0, 12);
    strip(10, 70, 10, 12, 1, 9);
    glDisable(GL_LIGHTING);
    glColor3f(1, 1, 0);
    glRasterPos2i(20, 8);
    glBitmap(8, 8, 0, 0, 10, 0, bits);
    glBitmap(8, 8, 0, 0, 10, 0, bits);
    for (i = 0; i < 8 * 8 * 4; i++)
        pixels[i] = (GLubyte)(i * 7);
    glRasterPos2i(50, 12);
    glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    glEnable(GL_LIGHTING);

    /* A state change between batches: a new queue. */
    strip(4, 76, 26, 8, -1, 10);
    glDepthFunc(GL_LEQUAL);
    strip(8, 72, 30, 8, -1, 10);
    glDepthFunc(GL_LESS);

    /* glReadPixels (fed back with glDrawPixels) and glCopyPixels must see the strips. */
    glDisable(GL_LIGHTING);
    glReadPixels(40, 26, 24, 16, GL_RGBA, GL_UNSIGNED_BYTE, readback);
    glRasterPos2i(120, 4);
    glDrawPixels(24, 16, GL_RGBA, GL_UNSIGNED_BYTE, readback);
    glEnable(GL_LIGHTING);
    strip(4, 40, 18, 6, 2, 6);
    glDisable(GL_LIGHTING);
    glRasterPos2i(84, 4);
    glCopyPixels(4, 4, 30, 30, GL_COLOR);
    glEnable(GL_LIGHTING);

    /* Lines, points and an unfilled polygon between filled batches. */
    strip(4, 76, 44, 8, 0, 8);
    glDisable(GL_LIGHTING);
    glColor3f(0, 1, 1);
    glBegin(GL_LINES);
    glVertex3f(2, 46, 2);
    glVertex3f(78, 50, 2);
    glEnd();
    glPointSize(3);
    glBegin(GL_POINTS);
    glVertex3f(40, 48, 2);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glBegin(GL_TRIANGLES);
    glVertex3f(10, 54, 2);
    glVertex3f(30, 54, 2);
    glVertex3f(20, 62, 2);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glEnable(GL_LIGHTING);
    strip(40, 78, 54, 8, 1, 6);

    /* A scissored clear over queued strips, then more strips. */
    strip(84, 156, 40, 14, 0, 10);
    glEnable(GL_SCISSOR_TEST);
    glScissor(100, 44, 20, 6);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    strip(90, 150, 46, 4, 2, 6);

    /* Selection around a batch: nothing drawn. */
    glSelectBuffer(8, names);
    glRenderMode(GL_SELECT);
    strip(84, 156, 60, 10, 0, 4);
    glRenderMode(GL_RENDER);

    /* No draw buffer, then back. */
    glDrawBuffer(GL_NONE);
    strip(84, 156, 62, 6, 3, 4);
    glDrawBuffer(GL_FRONT);

    /* A texture copied from the framebuffer with strips queued, on a textured quad. */
    strip(4, 36, 66, 16, 0, 4);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 66, 32, 16, 0);
    glDisable(GL_LIGHTING);
    glEnable(GL_TEXTURE_2D);
    glColor3f(1, 1, 1);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0);
    glVertex3f(44, 66, 4);
    glTexCoord2f(1, 0);
    glVertex3f(76, 66, 4);
    glTexCoord2f(1, 1);
    glVertex3f(76, 82, 4);
    glTexCoord2f(0, 1);
    glVertex3f(44, 82, 4);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_LIGHTING);

    /* More than 64K vertices of small strips: the queue fills up several times. */
    for (i = 0; i < 3000; i++) {
        float x = 4.0f + (float)(i % 75) * 2.0f;
        float y = 88.0f + (float)(i / 75) * 0.75f;
        strip(x, x + 3.0f, y, 1.5f, (float)(i % 7) * 0.1f, 12);
    }

    ct_check("end");
    ct_finish(&win, ct_path(argc, argv));
    return 0;
}
