/* clip_frustum: perspective clipping under glFrustum: a triangle with a
 * vertex behind the eye, lines crossing the near plane from behind, a quad
 * through the far plane, points behind the eye; then clip coordinates given
 * directly with glVertex4f: w tiny, w = 0, and negative w (invisible). */
#include "common.h"

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(320, 240);
    int i;

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    /* Left half: a perspective view. */
    glViewport(0, 0, 160, 240);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.75, 0.75, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* Triangle with its apex behind the eye (z = +4). */
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex3f(-3.0f, -2.0f, -6.0f);
    glColor3f(0.0f, 1.0f, 0.0f);
    glVertex3f(1.0f, -2.5f, -8.0f);
    glColor3f(0.0f, 0.0f, 1.0f);
    glVertex3f(0.5f, 1.0f, 4.0f);
    glEnd();
    /* Lines from behind the eye to the far distance. */
    glBegin(GL_LINES);
    for (i = 0; i < 8; i++) {
        glColor3f(1.0f, 1.0f, 1.0f);
        glVertex3f(-1.0f + i * 0.3f, 2.0f, 3.0f);
        glColor3f(1.0f, 0.5f, 0.0f);
        glVertex3f(-1.0f + i * 0.3f, 1.0f, -12.0f);
    }
    glEnd();
    /* Quad cut by the far plane (z = -30). */
    glBegin(GL_QUADS);
    glColor3f(0.0f, 1.0f, 1.0f);
    glVertex3f(-4.0f, -8.0f, -10.0f);
    glVertex3f(4.0f, -8.0f, -10.0f);
    glColor3f(1.0f, 0.0f, 1.0f);
    glVertex3f(14.0f, 22.0f, -60.0f);
    glVertex3f(-14.0f, 22.0f, -60.0f);
    glEnd();
    /* Points: in front, on the near plane region, behind the eye. */
    glBegin(GL_POINTS);
    glColor3f(1.0f, 1.0f, 0.0f);
    for (i = 0; i < 10; i++) {
        glVertex3f(-0.2f + i * 0.04f, 0.5f, -2.0f);
        glVertex3f(-0.2f + i * 0.04f, 0.6f, 2.0f);
        glVertex3f(-0.2f + i * 0.04f, 0.7f, -0.5f);
    }
    glEnd();

    /* Right half: clip coordinates directly. */
    glViewport(160, 0, 160, 240);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    glBegin(GL_TRIANGLES);
    /* Tiny positive w: the third vertex is far outside to the upper right. */
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex4f(-0.9f, 0.1f, 0.0f, 1.0f);
    glColor3f(0.0f, 1.0f, 0.0f);
    glVertex4f(-0.2f, 0.1f, 0.0f, 1.0f);
    glColor3f(0.0f, 0.0f, 1.0f);
    glVertex4f(0.001f, 0.002f, 0.0f, 1e-6f);
    /* w = 0 at the apex: a point at infinity straight up. */
    glColor3f(1.0f, 1.0f, 0.0f);
    glVertex4f(-0.8f, -0.9f, 0.0f, 1.0f);
    glColor3f(0.0f, 1.0f, 1.0f);
    glVertex4f(0.0f, -0.9f, 0.0f, 1.0f);
    glColor3f(1.0f, 0.0f, 1.0f);
    glVertex4f(0.1f, 1.0f, 0.0f, 0.0f);
    /* All w negative: the same points as a visible triangle, but outside
     * the clip volume -w <= x, y, z <= w, so nothing is drawn. */
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex4f(-0.1f, -0.1f, 0.0f, -1.0f);
    glVertex4f(-0.9f, -0.1f, 0.0f, -1.0f);
    glVertex4f(-0.5f, -0.8f, 0.0f, -1.0f);
    /* Mixed signs of w: positive w vertex, negative w others. */
    glColor3f(0.5f, 0.5f, 1.0f);
    glVertex4f(0.5f, -0.5f, 0.0f, 1.0f);
    glColor3f(1.0f, 0.5f, 0.5f);
    glVertex4f(-0.5f, -0.2f, 0.0f, -1.0f);
    glColor3f(0.5f, 1.0f, 0.5f);
    glVertex4f(-0.2f, 0.4f, 0.0f, -2.0f);
    glEnd();
    /* Homogeneous scaling: w = 4 with coordinates scaled by 4. */
    glBegin(GL_QUADS);
    glColor3f(0.6f, 0.6f, 0.6f);
    glVertex4f(2.0f, 2.4f, 0.0f, 4.0f);
    glVertex4f(3.6f, 2.4f, 0.0f, 4.0f);
    glVertex4f(3.6f, 3.6f, 0.0f, 4.0f);
    glVertex4f(2.0f, 3.6f, 0.0f, 4.0f);
    glEnd();
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
