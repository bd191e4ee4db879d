/* tri_strip_fan: GL_TRIANGLE_STRIP and GL_TRIANGLE_FAN, smooth colours,
 * alternating strip winding, short strips/fans (<3 vertices draw nothing), a
 * full disc fan and a zig-zag strip ribbon. */
#include "common.h"

static void colour(int i)
{
    glColor3f((i % 3) == 0 ? 1.0f : 0.1f, (i % 3) == 1 ? 1.0f : 0.1f,
              (i % 5) < 2 ? 1.0f : 0.1f);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(320, 240);
    int i;

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ct_pixel_projection(0, 0, 320, 240);

    /* Ribbon strip along a sine wave. */
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i < 30; i++) {
        float x = 10.0f + i * 10.0f;
        float y = 40.0f + 20.0f * (float)sin(i * 0.4);
        colour(i * 2);
        glVertex2f(x, y);
        colour(i * 2 + 1);
        glVertex2f(x + 3.0f, y + 25.0f);
    }
    glEnd();

    /* Disc fan with 40 segments and an irregular fan. */
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f(60.0f, 160.0f);
    for (i = 0; i <= 40; i++) {
        double a = i * 6.283185307179586 / 40.0;
        colour(i);
        glVertex2f(60.0f + 50.0f * (float)cos(a), 160.0f + 50.0f * (float)sin(a));
    }
    glEnd();
    glBegin(GL_TRIANGLE_FAN);
    colour(0);
    glVertex2f(130.0f, 110.0f);
    for (i = 0; i < 9; i++) {
        double a = 0.1 + i * 0.19;
        float r = 40.0f + 50.0f * (i % 2);
        colour(i + 1);
        glVertex2f(130.0f + r * (float)cos(a), 110.0f + r * (float)sin(a));
    }
    glEnd();

    /* Strip bent into a ring (the winding alternates). */
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i <= 24; i++) {
        double a = i * 6.283185307179586 / 24.0;
        colour(i);
        glVertex2f(260.0f + 25.0f * (float)cos(a), 170.0f + 25.0f * (float)sin(a));
        colour(i + 7);
        glVertex2f(260.0f + 50.0f * (float)cos(a), 170.0f + 50.0f * (float)sin(a));
    }
    glEnd();

    /* Too few vertices: nothing drawn, no error. */
    glColor3f(1.0f, 0.0f, 0.0f);
    glBegin(GL_TRIANGLE_STRIP);
    glVertex2f(300.0f, 10.0f);
    glVertex2f(310.0f, 30.0f);
    glEnd();
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(300.0f, 10.0f);
    glEnd();
    glBegin(GL_TRIANGLE_FAN);
    glEnd();
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
