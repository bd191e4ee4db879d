/* points: GL_POINTS of size 1 at pixel centres, pixel corners (tie cases) and
 * every 1/16 sub-pixel offset, on window edges, plus incomplete-free counts. */
#include "common.h"

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(320, 240);
    int i, j;
    GLfloat size;

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ct_pixel_projection(0, 0, 320, 240);
    glGetFloatv(GL_POINT_SIZE, &size);
    printf("point size %.1f\n", size);

    /* 16 x 16 points, each with its own sub-pixel offset (i/16, j/16). */
    glBegin(GL_POINTS);
    for (j = 0; j < 16; j++) {
        for (i = 0; i < 16; i++) {
            glColor3f(0.2f + i / 20.0f, 0.2f + j / 20.0f, 1.0f);
            glVertex2f(10.0f + i * 6.0f + i / 16.0f, 10.0f + j * 6.0f + j / 16.0f);
        }
    }
    glEnd();

    /* Pixel centres, exact corners and edge midpoints. */
    glBegin(GL_POINTS);
    for (i = 0; i < 20; i++) {
        glColor3f(1.0f, 0.0f, 0.0f);
        glVertex2f(120.5f + i * 5.0f, 10.5f);
        glColor3f(0.0f, 1.0f, 0.0f);
        glVertex2f(120.0f + i * 5.0f, 20.0f);
        glColor3f(1.0f, 1.0f, 0.0f);
        glVertex2f(120.5f + i * 5.0f, 30.0f);
        glColor3f(0.0f, 1.0f, 1.0f);
        glVertex2f(120.0f + i * 5.0f, 40.5f);
        glColor3f(1.0f, 0.0f, 1.0f);
        glVertex2f(120.0f + i * 5.0f + 1.0f / 512.0f, 50.0f - 1.0f / 512.0f);
    }
    glEnd();

    /* Window edges and corners, just inside and just outside. */
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_POINTS);
    glVertex2f(0.5f, 0.5f);
    glVertex2f(319.5f, 0.5f);
    glVertex2f(0.5f, 239.5f);
    glVertex2f(319.5f, 239.5f);
    glVertex2f(0.0f, 120.0f);
    glVertex2f(320.0f, 121.0f);
    glVertex2f(160.0f, 0.0f);
    glVertex2f(161.0f, 240.0f);
    glVertex2f(-0.4f, 130.0f);
    glVertex2f(320.4f, 131.0f);
    glVertex2f(170.0f, -0.4f);
    glVertex2f(171.0f, 240.4f);
    glEnd();

    /* A dense random cloud with random colours (deterministic LCG). */
    {
        unsigned seed = 12345u;
        glBegin(GL_POINTS);
        for (i = 0; i < 3000; i++) {
            glColor3f(ct_randf(&seed), ct_randf(&seed), ct_randf(&seed));
            glVertex2f(ct_rand_range(&seed, 120.0f, 310.0f),
                       ct_rand_range(&seed, 60.0f, 230.0f));
        }
        glEnd();
    }

    /* glVertex3 / glVertex4 forms for points; w = 2 halves the position. */
    glColor3f(1.0f, 0.5f, 0.0f);
    glBegin(GL_POINTS);
    for (i = 0; i < 10; i++) {
        glVertex3f(10.5f + i * 3.0f, 120.5f, 0.0f);
        glVertex4f(2.0f * (10.5f + i * 3.0f), 2.0f * 125.5f, 0.0f, 2.0f);
    }
    glEnd();
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
