/* line_strip_loop: GL_LINE_STRIP and GL_LINE_LOOP with smooth colours,
 * including the closing segment of a loop, 1- and 2-vertex strips/loops and
 * a spiral with many short joined segments (no doubled end pixels). */
#include "common.h"

static void polyline(GLenum mode, float cx, float cy, float r, int n, float phase)
{
    int i;
    glBegin(mode);
    for (i = 0; i < n; i++) {
        double a = phase + i * 6.283185307179586 / n;
        glColor3f((i % 3) == 0 ? 1.0f : 0.2f, (i % 3) == 1 ? 1.0f : 0.2f,
                  (i % 3) == 2 ? 1.0f : 0.2f);
        glVertex2f(cx + r * (float)cos(a), cy + r * (float)sin(a));
    }
    glEnd();
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(320, 240);
    int i;

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ct_pixel_projection(0, 0, 320, 240);

    for (i = 3; i < 8; i++) {
        polyline(GL_LINE_STRIP, 30.0f + (i - 3) * 60.0f, 200.0f, 25.0f, i, 0.1f);
        polyline(GL_LINE_LOOP, 30.0f + (i - 3) * 60.0f, 140.0f, 25.0f, i, 0.1f);
    }

    /* Spiral: 400 short segments in one strip, and the same as a loop. */
    glBegin(GL_LINE_STRIP);
    for (i = 0; i < 400; i++) {
        double a = i * 0.08;
        float r = 2.0f + i * 0.1f;
        glColor3f(1.0f, i / 400.0f, 0.0f);
        glVertex2f(60.0f + r * (float)cos(a), 55.0f + r * (float)sin(a));
    }
    glEnd();
    glBegin(GL_LINE_LOOP);
    for (i = 0; i < 400; i++) {
        double a = i * 0.08;
        float r = 2.0f + i * 0.1f;
        glColor3f(0.0f, i / 400.0f, 1.0f);
        glVertex2f(170.0f + r * (float)cos(a), 55.0f + r * (float)sin(a));
    }
    glEnd();

    /* Degenerate counts: 1 vertex draws nothing; a 2-vertex loop draws the
     * segment twice (once each way). */
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_LINE_STRIP);
    glVertex2f(250.0f, 10.0f);
    glEnd();
    glBegin(GL_LINE_LOOP);
    glVertex2f(260.0f, 10.0f);
    glEnd();
    glBegin(GL_LINE_LOOP);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex2f(250.5f, 20.5f);
    glColor3f(0.0f, 0.0f, 1.0f);
    glVertex2f(310.5f, 50.5f);
    glEnd();

    /* Staircase strip with axis-aligned segments meeting at pixel centres. */
    glColor3f(0.0f, 1.0f, 0.0f);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i < 8; i++) {
        glVertex2f(250.5f + i * 7.0f, 60.5f + i * 6.0f);
        glVertex2f(257.5f + i * 7.0f, 60.5f + i * 6.0f);
    }
    glEnd();
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
