/* clip_planes: clipping against each of the 6 view-volume planes (one tile
 * each: -x, +x, -y, +y, near, far) for triangles with one and two vertices
 * outside, lines crossing the plane, a line wholly outside, and points on both
 * sides; colours interpolated to the clipped vertices. */
#include "common.h"

static int axis, sign;

/* (t, s): t runs across the plane under test, which is at t = 1. */
static void vert(float t, float s)
{
    switch (axis) {
    case 0:
        glVertex3f(sign * t, s, 0.0f);
        break;
    case 1:
        glVertex3f(s, sign * t, 0.0f);
        break;
    default:
        /* z planes: the screen x follows t so the cut shows at x = 0.5. */
        glVertex3f(0.5f * t, s, sign * t);
        break;
    }
}

static void contents(void)
{
    int k;
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f);
    vert(-0.8f, -0.8f);
    glColor3f(0.0f, 1.0f, 0.0f);
    vert(-0.8f, 0.0f);
    glColor3f(0.0f, 0.0f, 1.0f);
    vert(2.5f, -0.4f);
    glColor3f(1.0f, 0.0f, 0.0f);
    vert(0.6f, 0.1f);
    glColor3f(0.0f, 1.0f, 0.0f);
    vert(3.0f, 0.3f);
    glColor3f(0.0f, 0.0f, 1.0f);
    vert(1.5f, 0.6f);
    glEnd();
    glBegin(GL_LINES);
    for (k = 0; k < 5; k++) {
        glColor3f(1.0f, 1.0f, 1.0f);
        vert(-0.5f, 0.2f + 0.1f * k);
        glColor3f(1.0f, 1.0f, 0.0f);
        vert(1.2f + 0.6f * k, 0.25f + 0.12f * k);
    }
    glColor3f(1.0f, 0.0f, 0.0f);
    vert(1.2f, 0.9f);
    vert(2.0f, 0.95f);
    glEnd();
    glBegin(GL_POINTS);
    for (k = 0; k < 21; k++) {
        glColor3f(0.0f, 1.0f, 1.0f);
        vert(0.8f + 0.02f * k, 0.8f);
        vert(0.8f + 0.02f * k, 0.85f);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(320, 240);
    int tile;

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    for (tile = 0; tile < 6; tile++) {
        int x = 8 + (tile % 3) * 104, y = 126 - (tile / 3) * 118;
        axis = tile / 2;
        sign = (tile % 2) ? 1 : -1;
        /* Grey viewport background so the view-volume edge is visible. */
        glEnable(GL_SCISSOR_TEST);
        glScissor(x, y, 96, 106);
        glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glDisable(GL_SCISSOR_TEST);
        glViewport(x, y, 96, 106);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        contents();
    }
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
