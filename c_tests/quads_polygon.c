/* quads_polygon: GL_QUADS, GL_QUAD_STRIP and GL_POLYGON with smooth colours,
 * convex polygons with many vertices, quads with a trailing partial quad,
 * quad strip with an odd vertex count. */
#include "common.h"

static void colour(int i)
{
    glColor3f((i & 1) ? 1.0f : 0.2f, (i & 2) ? 1.0f : 0.2f, (i & 4) ? 1.0f : 0.2f);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(320, 240);
    int i;

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ct_pixel_projection(0, 0, 320, 240);

    /* Quads: a 4x3 grid of skewed quads and 3 trailing vertices (ignored). */
    glBegin(GL_QUADS);
    for (i = 0; i < 12; i++) {
        float x = 10.0f + (i % 4) * 25.0f, y = 10.0f + (i / 4) * 25.0f;
        colour(i + 1);
        glVertex2f(x, y);
        colour(i + 2);
        glVertex2f(x + 20.0f, y + 3.0f);
        colour(i + 3);
        glVertex2f(x + 22.0f, y + 22.0f);
        colour(i + 4);
        glVertex2f(x + 2.0f, y + 19.0f);
    }
    glVertex2f(110.0f, 10.0f);
    glVertex2f(150.0f, 10.0f);
    glVertex2f(150.0f, 50.0f);
    glEnd();

    /* Quad strip: a curved band, then one with an odd count (last ignored). */
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 12; i++) {
        double a = 3.14159265358979 * i / 12.0;
        colour(i);
        glVertex2f(200.0f + 30.0f * (float)cos(a), 20.0f + 30.0f * (float)sin(a));
        colour(i + 3);
        glVertex2f(200.0f + 60.0f * (float)cos(a), 20.0f + 60.0f * (float)sin(a));
    }
    glEnd();
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i < 7; i++) {
        colour(i);
        glVertex2f(280.0f + (i / 2) * 12.0f, (i % 2) ? 100.0f : 70.0f);
    }
    glEnd();

    /* Polygons: a regular 20-gon, a triangle, a quad and a pentagon. */
    glBegin(GL_POLYGON);
    for (i = 0; i < 20; i++) {
        double a = i * 6.283185307179586 / 20.0;
        colour(i);
        glVertex2f(60.0f + 50.0f * (float)cos(a), 170.0f + 50.0f * (float)sin(a));
    }
    glEnd();
    glBegin(GL_POLYGON);
    colour(1);
    glVertex2f(130.0f, 130.0f);
    colour(2);
    glVertex2f(180.0f, 125.0f);
    colour(4);
    glVertex2f(150.0f, 200.0f);
    glEnd();
    glBegin(GL_POLYGON);
    colour(3);
    glVertex2f(190.0f, 120.0f);
    colour(5);
    glVertex2f(240.0f, 130.0f);
    colour(6);
    glVertex2f(235.0f, 190.0f);
    colour(7);
    glVertex2f(185.0f, 200.0f);
    glEnd();
    glBegin(GL_POLYGON);
    for (i = 0; i < 5; i++) {
        double a = 0.3 + i * 6.283185307179586 / 5.0;
        colour(i + 1);
        glVertex2f(280.0f + 35.0f * (float)cos(a), 180.0f + 35.0f * (float)sin(a));
    }
    glEnd();

    /* Too few vertices: nothing drawn, no error. */
    glBegin(GL_POLYGON);
    glVertex2f(10.0f, 100.0f);
    glVertex2f(50.0f, 100.0f);
    glEnd();
    glBegin(GL_QUADS);
    glVertex2f(10.0f, 100.0f);
    glVertex2f(50.0f, 100.0f);
    glVertex2f(50.0f, 110.0f);
    glEnd();
    glBegin(GL_QUAD_STRIP);
    glVertex2f(10.0f, 100.0f);
    glVertex2f(50.0f, 100.0f);
    glVertex2f(50.0f, 110.0f);
    glEnd();
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
