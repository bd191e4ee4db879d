/* points_viewport: legacy (non-sprite) points straddling the edges of small viewports
 * inside a bigger buffer, with a fixed size and with sizes per vertex (distance
 * attenuation, GL 1.4): llvmpipe clips points with sizes per vertex to the viewport's
 * pixels, fixed-size ones only to the scissor rectangle and the buffer. Also under a
 * scissor rectangle and with odd and even sizes, smooth colours. */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#define W 160
#define H 120

static void points_around(void)
{
    int i;
    glBegin(GL_POINTS);
    for (i = 0; i < 12; i++) {
        float t = (float)i / 11.0f;
        glColor3f(t, 1.0f - t, 0.5f);
        glVertex2f(-1.0f + 0.02f * (float)i, -1.0f + 2.0f * t);   /* left edge */
        glVertex2f(1.0f - 0.015f * (float)i, 1.0f - 2.0f * t);    /* right edge */
        glVertex2f(-1.0f + 2.0f * t, 1.0f - 0.01f * (float)i);    /* top edge */
        glVertex2f(1.0f - 2.0f * t, -1.0f + 0.03f * (float)i);    /* bottom edge */
    }
    glEnd();
}

static void scene(int x, int y, int w, int h, float size, int attenuate)
{
    /* A non-default attenuation makes the size per vertex; at eye distance 0 (identity
     * matrices) it leaves the size as it is. */
    static const GLfloat slight[3] = {1.0f, 0.0f, 0.0001f};
    static const GLfloat none[3] = {1.0f, 0.0f, 0.0f};
    glViewport(x, y, w, h);
    glPointSize(size);
    glPointParameterf(GL_POINT_SIZE_MIN, 0.0f);
    glPointParameterf(GL_POINT_SIZE_MAX, 64.0f);
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, attenuate ? slight : none);
    points_around();
}

int main(int argc, char **argv)
{
    ct_window win = ct_open(W, H);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    scene(6, 6, 40, 30, 5.0f, 0);
    scene(56, 6, 41, 31, 5.0f, 1);
    scene(108, 8, 37, 29, 6.0f, 1);
    scene(6, 50, 45, 27, 9.0f, 1);
    scene(60, 52, 33, 35, 2.5f, 1);
    glEnable(GL_SCISSOR_TEST);
    glScissor(112, 52, 30, 25);
    scene(104, 48, 44, 36, 7.0f, 1);
    glDisable(GL_SCISSOR_TEST);
    scene(10, 92, 140, 20, 4.0f, 1);
    ct_check("end");
    ct_finish(&win, ct_path(argc, argv));
    return 0;
}
