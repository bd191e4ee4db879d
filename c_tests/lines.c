/* lines: GL_LINES of width 1 in 64 directions, both drawing directions,
 * fractional endpoints, lines along pixel edges and centres, very short lines,
 * smooth colour along each line. */
#include "common.h"

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(320, 240);
    int i;
    GLfloat width;

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ct_pixel_projection(0, 0, 320, 240);
    glGetFloatv(GL_LINE_WIDTH, &width);
    printf("line width %.1f\n", width);

    /* Star of 64 lines drawn outwards (left) and inwards (right). */
    glBegin(GL_LINES);
    for (i = 0; i < 64; i++) {
        double a = i * 3.14159265358979 * 2.0 / 64.0;
        float dx = (float)cos(a), dy = (float)sin(a);
        glColor3f(1.0f, 1.0f, 1.0f);
        glVertex2f(60.3f + 5.0f * dx, 70.7f + 5.0f * dy);
        glColor3f(i / 64.0f, 1.0f - i / 64.0f, 0.3f);
        glVertex2f(60.3f + 55.0f * dx, 70.7f + 55.0f * dy);

        glColor3f(i / 64.0f, 1.0f - i / 64.0f, 0.3f);
        glVertex2f(180.5f + 55.0f * dx, 70.5f + 55.0f * dy);
        glColor3f(1.0f, 1.0f, 1.0f);
        glVertex2f(180.5f + 5.0f * dx, 70.5f + 5.0f * dy);
    }
    glEnd();

    /* Horizontal and vertical lines on pixel centres, on pixel edges and in
     * between; each pair is drawn in both directions. */
    glBegin(GL_LINES);
    for (i = 0; i < 8; i++) {
        float off = i / 8.0f;
        glColor3f(1.0f, 0.0f, 0.0f);
        glVertex2f(245.0f, 10.0f + i * 6.0f + off);
        glVertex2f(275.0f, 10.0f + i * 6.0f + off);
        glColor3f(0.0f, 1.0f, 0.0f);
        glVertex2f(315.0f, 10.0f + i * 6.0f + off);
        glVertex2f(285.0f, 10.0f + i * 6.0f + off);
        glColor3f(0.0f, 0.5f, 1.0f);
        glVertex2f(245.0f + i * 8.0f + off, 70.0f);
        glVertex2f(245.0f + i * 8.0f + off, 100.0f);
        glColor3f(1.0f, 1.0f, 0.0f);
        glVertex2f(245.0f + i * 8.0f + off + 3.0f, 135.0f);
        glVertex2f(245.0f + i * 8.0f + off + 3.0f, 105.0f);
    }
    glEnd();

    /* Diagonals: exact 45 degrees through pixel corners and centres. */
    glBegin(GL_LINES);
    for (i = 0; i < 6; i++) {
        glColor3f(1.0f, 0.5f, 0.0f);
        glVertex2f(10.0f + i * 12.0f, 140.0f);
        glVertex2f(30.0f + i * 12.0f, 160.0f);
        glColor3f(0.5f, 0.0f, 1.0f);
        glVertex2f(10.5f + i * 12.0f, 185.5f);
        glVertex2f(30.5f + i * 12.0f, 165.5f);
    }
    glEnd();

    /* Short lines: lengths from 0 to 3 pixels at random sub-pixel spots. */
    {
        unsigned seed = 777u;
        glBegin(GL_LINES);
        for (i = 0; i < 200; i++) {
            float x = ct_rand_range(&seed, 90.0f, 230.0f);
            float y = ct_rand_range(&seed, 140.0f, 230.0f);
            float len = (i % 13) * 0.25f;
            double a = ct_randf(&seed) * 6.2831853;
            glColor3f(ct_randf(&seed), ct_randf(&seed), 1.0f);
            glVertex2f(x, y);
            glVertex2f(x + len * (float)cos(a), y + len * (float)sin(a));
        }
        glEnd();
    }

    /* Lines along the window border and leaving the window. */
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_LINES);
    glVertex2f(0.5f, 235.0f);
    glVertex2f(0.5f, 195.0f);
    glVertex2f(319.5f, 235.0f);
    glVertex2f(319.5f, 195.0f);
    glVertex2f(240.0f, 239.5f);
    glVertex2f(300.0f, 239.5f);
    glVertex2f(240.0f, 150.0f);
    glVertex2f(400.0f, 260.0f);
    glVertex2f(-20.0f, 150.0f);
    glVertex2f(40.0f, 250.0f);
    glEnd();

    /* An odd vertex count: the last vertex is ignored. */
    glColor3f(1.0f, 0.0f, 0.0f);
    glBegin(GL_LINES);
    glVertex2f(240.0f, 180.0f);
    glVertex2f(300.0f, 190.0f);
    glVertex2f(240.0f, 190.0f);
    glEnd();
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
